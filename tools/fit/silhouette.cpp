// Silhouette masks for `sylva fit`: alpha, or background colours clustered from the image border and a
// distance threshold by Otsu's method (N. Otsu, A threshold selection method from gray-level
// histograms, IEEE SMC 1979).
#include "fit/silhouette.h"

#include "growth/scene/bounded_read.h"

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace sylva {

namespace {

using Rgb = std::array<float, 3>;

float distance2(const Rgb& a, const Rgb& b)
{
    const float dr = a[0] - b[0], dg = a[1] - b[1], db = a[2] - b[2];
    return dr * dr + dg * dg + db * db;
}

Rgb pixelAt(const RgbaImage& image, size_t i)
{
    const uint8_t* p = &image.rgba[4 * i];
    return {float(p[0]), float(p[1]), float(p[2])};
}

// The pixels of a band along all four borders.
std::vector<Rgb> borderSamples(const RgbaImage& image, double band)
{
    const int b = std::max(1, int(std::lround(band * std::min(image.width, image.height))));
    std::vector<Rgb> out;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const bool inBand = y < b || y >= image.height - b || x < b || x >= image.width - b;
            if (inBand)
                out.push_back(pixelAt(image, size_t(y) * size_t(image.width) + size_t(x)));
        }
    return out;
}

// k-means with farthest-point seeding from the mean (deterministic); clusters holding under 2% of the
// samples are dropped, so a trunk crossing the border does not become a background colour.
std::vector<Rgb> backgroundColors(const std::vector<Rgb>& samples, int k)
{
    Rgb mean = {0, 0, 0};
    for (const Rgb& s : samples)
        for (int c = 0; c < 3; ++c)
            mean[c] += s[c] / float(samples.size());
    std::vector<Rgb> centres = {mean};
    std::vector<float> nearest(samples.size());
    for (size_t i = 0; i < samples.size(); ++i)
        nearest[i] = distance2(samples[i], mean);
    while (int(centres.size()) < k) {
        const size_t far = size_t(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
        if (nearest[far] < 1.0f)
            break;
        centres.push_back(samples[far]);
        for (size_t i = 0; i < samples.size(); ++i)
            nearest[i] = std::min(nearest[i], distance2(samples[i], samples[far]));
    }
    std::vector<size_t> counts(centres.size());
    for (int iteration = 0; iteration < 12; ++iteration) {
        std::vector<std::array<double, 3>> sums(centres.size(), {0, 0, 0});
        std::fill(counts.begin(), counts.end(), 0);
        for (const Rgb& s : samples) {
            size_t best = 0;
            for (size_t c = 1; c < centres.size(); ++c)
                if (distance2(s, centres[c]) < distance2(s, centres[best]))
                    best = c;
            for (int ch = 0; ch < 3; ++ch)
                sums[best][ch] += s[ch];
            ++counts[best];
        }
        for (size_t c = 0; c < centres.size(); ++c)
            if (counts[c] > 0)
                for (int ch = 0; ch < 3; ++ch)
                    centres[c][ch] = float(sums[c][ch] / double(counts[c]));
    }
    std::vector<Rgb> kept;
    for (size_t c = 0; c < centres.size(); ++c)
        if (double(counts[c]) >= 0.02 * double(samples.size()))
            kept.push_back(centres[c]);
    return kept.empty() ? std::vector<Rgb>{mean} : kept;
}

// Otsu's threshold over integer distance bins: the bin edge that maximizes the between-class variance.
double otsuThreshold(const std::vector<float>& values)
{
    constexpr int kBins = 443; // RGB distances lie in [0, 441.7]
    std::array<double, kBins> hist{};
    for (float v : values)
        hist[std::clamp(int(v), 0, kBins - 1)] += 1;
    double total = double(values.size()), sumAll = 0;
    for (int i = 0; i < kBins; ++i)
        sumAll += i * hist[i];
    double weightLow = 0, sumLow = 0, best = -1;
    int bestBin = 0;
    for (int t = 0; t < kBins; ++t) {
        weightLow += hist[t];
        sumLow += t * hist[t];
        const double weightHigh = total - weightLow;
        if (weightLow == 0 || weightHigh == 0)
            continue;
        const double meanLow = sumLow / weightLow, meanHigh = (sumAll - sumLow) / weightHigh;
        const double between = weightLow * weightHigh * (meanLow - meanHigh) * (meanLow - meanHigh);
        if (between > best) {
            best = between;
            bestBin = t;
        }
    }
    return bestBin + 1.0; // values >= this are foreground
}

// Square max (dilate) or min (erode) filter of radius r, separable, on a 0/1 mask.
std::vector<uint8_t> squareFilter(const std::vector<uint8_t>& in, int w, int h, int r, bool dilate)
{
    std::vector<uint8_t> tmp(in.size()), out(in.size());
    const uint8_t outside = dilate ? 0 : 1; // beyond the image: nothing to grow from, nothing to erode
    for (int y = 0; y < h; ++y) {
        const uint8_t* row = &in[size_t(y) * size_t(w)];
        int count = 0; // set pixels in the window [x - r, x + r]
        for (int x = -r; x <= r; ++x)
            count += x < 0 || x >= w ? outside : row[x];
        for (int x = 0; x < w; ++x) {
            const int window = 2 * r + 1;
            tmp[size_t(y) * size_t(w) + size_t(x)] = dilate ? count > 0 : count == window;
            const int leave = x - r, enter = x + r + 1;
            count -= leave < 0 ? outside : row[leave];
            count += enter >= w ? outside : row[enter];
        }
    }
    for (int x = 0; x < w; ++x) {
        int count = 0;
        auto at = [&](int y) { return y < 0 || y >= h ? outside : tmp[size_t(y) * size_t(w) + size_t(x)]; };
        for (int y = -r; y <= r; ++y)
            count += at(y);
        for (int y = 0; y < h; ++y) {
            out[size_t(y) * size_t(w) + size_t(x)] = dilate ? count > 0 : count == 2 * r + 1;
            count -= at(y - r);
            count += at(y + r + 1);
        }
    }
    return out;
}

} // namespace

size_t Mask::area() const { return size_t(std::count(on.begin(), on.end(), uint8_t(1))); }

ImageLoadResult loadImage(const std::string& path)
{
    ImageLoadResult out;
    scene::InputRead read = scene::readInput(path, scene::InputKind::Image);
    if (!read.bytes) {
        out.error = read.error;
        return out;
    }
    // The image cap keeps the size within an int.
    const auto* bytes = reinterpret_cast<const stbi_uc*>(read.bytes->data());
    const int size = int(read.bytes->size());
    int w = 0, h = 0, channels = 0;
    // The header first: a few hundred bytes may declare gigabytes of pixels.
    if (!stbi_info_from_memory(bytes, size, &w, &h, &channels)) {
        const char* reason = stbi_failure_reason();
        out.error = std::string("cannot read the image: ") + (reason ? reason : "unknown format");
        return out;
    }
    if (w > kMaxImageSide || h > kMaxImageSide || int64_t(w) * int64_t(h) > kMaxImagePixels) {
        out.error = "the image is " + std::to_string(w) + " x " + std::to_string(h) + " pixels: at most " +
                    std::to_string(kMaxImageSide) + " on a side and " + std::to_string(kMaxImagePixels) +
                    " pixels in all";
        return out;
    }
    stbi_uc* pixels = stbi_load_from_memory(bytes, size, &w, &h, &channels, 4);
    if (!pixels) {
        const char* reason = stbi_failure_reason();
        out.error = std::string("cannot read the image: ") + (reason ? reason : "unknown format");
        return out;
    }
    RgbaImage image;
    image.width = w;
    image.height = h;
    image.rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    out.hadAlpha = channels == 2 || channels == 4;
    out.image = std::move(image);
    return out;
}

void keepLargestComponent(Mask& mask)
{
    const int w = mask.width, h = mask.height;
    std::vector<int32_t> label(mask.on.size(), -1);
    std::vector<size_t> stack;
    int32_t bestLabel = -1, next = 0;
    size_t bestArea = 0;
    for (size_t start = 0; start < mask.on.size(); ++start) {
        if (!mask.on[start] || label[start] >= 0)
            continue;
        size_t area = 0;
        label[start] = next;
        stack.push_back(start);
        while (!stack.empty()) {
            const size_t i = stack.back();
            stack.pop_back();
            ++area;
            const int x = int(i % size_t(w)), y = int(i / size_t(w));
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h)
                        continue;
                    const size_t j = size_t(ny) * size_t(w) + size_t(nx);
                    if (mask.on[j] && label[j] < 0) {
                        label[j] = next;
                        stack.push_back(j);
                    }
                }
        }
        if (area > bestArea) {
            bestArea = area;
            bestLabel = next;
        }
        ++next;
    }
    // Background reachable from the border (4-connected, the complement of 8-connected foreground).
    std::vector<uint8_t> outside(mask.on.size(), 0);
    auto seed = [&](int x, int y) {
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        if (label[i] != bestLabel && !outside[i]) {
            outside[i] = 1;
            stack.push_back(i);
        }
    };
    if (bestLabel >= 0) {
        for (int x = 0; x < w; ++x) {
            seed(x, 0);
            seed(x, h - 1);
        }
        for (int y = 0; y < h; ++y) {
            seed(0, y);
            seed(w - 1, y);
        }
    }
    while (!stack.empty()) {
        const size_t i = stack.back();
        stack.pop_back();
        const int x = int(i % size_t(w)), y = int(i / size_t(w));
        if (x > 0)
            seed(x - 1, y);
        if (x + 1 < w)
            seed(x + 1, y);
        if (y > 0)
            seed(x, y - 1);
        if (y + 1 < h)
            seed(x, y + 1);
    }
    for (size_t i = 0; i < mask.on.size(); ++i)
        mask.on[i] = bestLabel >= 0 && !outside[i] ? 1 : 0;
}

Mask silhouetteMask(const RgbaImage& image, const MaskOptions& options)
{
    Mask mask;
    mask.width = image.width;
    mask.height = image.height;
    const size_t n = size_t(image.width) * size_t(image.height);
    mask.on.assign(n, 0);
    if (n == 0)
        return mask;
    bool translucent = false;
    for (size_t i = 0; i < n && !translucent; ++i)
        translucent = image.rgba[4 * i + 3] < 255;
    if (options.useAlpha && translucent) {
        mask.source = MaskSource::Alpha;
        mask.threshold = 128;
        for (size_t i = 0; i < n; ++i)
            mask.on[i] = image.rgba[4 * i + 3] >= 128 ? 1 : 0;
    } else {
        mask.source = MaskSource::Background;
        const std::vector<Rgb> background = backgroundColors(borderSamples(image, options.borderBand),
                                                             std::max(1, options.backgroundColors));
        std::vector<float> dist(n);
        for (size_t i = 0; i < n; ++i) {
            const Rgb p = pixelAt(image, i);
            float best = distance2(p, background[0]);
            for (size_t c = 1; c < background.size(); ++c)
                best = std::min(best, distance2(p, background[c]));
            dist[i] = std::sqrt(best);
        }
        mask.threshold = std::max(options.minThreshold, otsuThreshold(dist));
        for (size_t i = 0; i < n; ++i)
            mask.on[i] = dist[i] >= mask.threshold ? 1 : 0;
    }
    // A closing joins a sparse crown's leaf clusters and the branches between them into one shape.
    const int r = int(std::lround(options.closingRadius * std::min(image.width, image.height)));
    if (r > 0)
        mask.on = squareFilter(squareFilter(mask.on, mask.width, mask.height, r, true), mask.width, mask.height, r, false);
    keepLargestComponent(mask);
    return mask;
}

} // namespace sylva
