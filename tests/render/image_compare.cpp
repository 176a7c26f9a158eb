#include "image_compare.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>

namespace sylva::testing {

bool readPng(const std::string& path, RgbaImage& out)
{
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &out.width, &out.height, &channels, 4);
    if (!data)
        return false;
    out.pixels.assign(data, data + size_t(out.width) * out.height * 4);
    stbi_image_free(data);
    return true;
}

bool writePng(const std::string& path, const RgbaImage& image)
{
    return stbi_write_png(path.c_str(), image.width, image.height, 4, image.pixels.data(), image.width * 4) != 0;
}

Comparison compareImages(const RgbaImage& actual, const RgbaImage& golden, const Tolerance& tolerance)
{
    Comparison c;
    if (actual.width != golden.width || actual.height != golden.height) {
        c.message = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " vs golden " +
                    std::to_string(golden.width) + "x" + std::to_string(golden.height);
        return c;
    }
    size_t different = 0;
    int maxDelta = 0;
    for (size_t i = 0; i < actual.pixels.size(); i += 4) {
        int delta = 0;
        for (int k = 0; k < 4; ++k)
            delta = std::max(delta, std::abs(int(actual.pixels[i + k]) - int(golden.pixels[i + k])));
        maxDelta = std::max(maxDelta, delta);
        different += delta > tolerance.maxChannelDelta ? 1 : 0;
    }
    c.differentFraction = double(different) / double(actual.pixels.size() / 4);
    c.maxDelta = maxDelta;
    c.match = c.differentFraction <= tolerance.maxDifferentFraction;
    c.message = std::to_string(different) + " pixels differ (" + std::to_string(100.0 * c.differentFraction) +
                "%), largest channel difference " + std::to_string(maxDelta);
    return c;
}

RgbaImage diffImage(const RgbaImage& actual, const RgbaImage& golden)
{
    RgbaImage d;
    d.width = actual.width;
    d.height = actual.height;
    d.pixels.assign(actual.pixels.size(), 0);
    if (actual.width != golden.width || actual.height != golden.height)
        return d;
    for (size_t i = 0; i < actual.pixels.size(); i += 4) {
        int delta = 0;
        for (int k = 0; k < 3; ++k)
            delta = std::max(delta, std::abs(int(actual.pixels[i + k]) - int(golden.pixels[i + k])));
        d.pixels[i] = uint8_t(delta == 0 ? 0 : std::min(255, 64 + delta * 4));
        d.pixels[i + 3] = 255;
    }
    return d;
}

} // namespace sylva::testing
