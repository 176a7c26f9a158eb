#include "load_parts.h"
#include "terrain_json.h"
#include "paint.h"
#include "paint_json.h"
#include "tree_reader.h"
#include "understory_json.h"
#include "weather_json.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

namespace scene::detail {
namespace {

class SceneReader {
public:
    SceneReader(std::string file, std::vector<LoadError>& errors)
        : r_(file, errors), errors_(errors), baseDir_(std::filesystem::path(file).parent_path())
    {
    }

    void read(const Json& root)
    {
        if (!readHeader(r_, root, "sylva-scene", kSceneFormatVersion, &version_))
            return;
        r_.object(root, "", {"format", "version", "seed", "branchBudget", "light", "terrain", "cameras", "species",
                             "trees", "scatter", "understory", "paint", "season", "wind", "sky"});
        r_.field(root, "", "seed", false, [&](const Json& v, const std::string& p) { return r_.u64(v, p, scene_.seed); });
        r_.field(root, "", "branchBudget", false,
                 [&](const Json& v, const std::string& p) { return r_.integer(v, p, 1, kMaxBudget, scene_.branchBudget); });
        r_.field(root, "", "light", false, [&](const Json& v, const std::string& p) { return readLight(v, p); });
        r_.optNumber(root, "", "season", {kSeasonMin, kSeasonMax}, scene_.season);
        r_.field(root, "", "terrain", false,
                 [&](const Json& v, const std::string& p) { return detail::readTerrain(r_, v, p, scene_.terrain); });
        readArray(root, "cameras", [&](const Json& v, const std::string& p) { readCamera(v, p); });
        readArray(root, "species", [&](const Json& v, const std::string& p) { readSpecies(v, p); });
        readArray(root, "trees", [&](const Json& v, const std::string& p) { readTree(v, p); });
        readArray(root, "scatter", [&](const Json& v, const std::string& p) { readScatter(v, p); });
        r_.field(root, "", "understory", false, [&](const Json& v, const std::string& p) {
            return readUnderstory(r_, v, p, scene_.terrain, scene_.understory);
        });
        r_.field(root, "", "paint", false, [&](const Json& v, const std::string& p) { return readPaint(v, p); });
        r_.optional(root, "", "wind", scene_.wind, [&](const Json& v, const std::string& p, Wind& w) { return readWind(r_, v, p, w); });
        r_.optional(root, "", "sky", scene_.sky, [&](const Json& v, const std::string& p, Sky& s) { return readSky(r_, v, p, s); });
        checkIds();
    }

    Scene& scene() { return scene_; }

private:
    template <class F>
    void readArray(const Json& root, const char* name, F&& readOne)
    {
        r_.field(root, "", name, false, [&](const Json& v, const std::string& p) {
            if (!v.is_array()) {
                r_.wrongType(v, p, "an array");
                return false;
            }
            for (size_t i = 0; i < v.size(); ++i)
                readOne(v[i], idx(p, i));
            return true;
        });
    }

    bool readLight(const Json& j, const std::string& ptr)
    {
        if (!r_.object(j, ptr, {"direction"}))
            return false;
        r_.field(j, ptr, "direction", false, [&](const Json& v, const std::string& p) {
            Vec3 d{};
            if (!r_.vec(v, p, kWorld, d))
                return false;
            if (!normalizeKeepingUnit(d)) {
                r_.error(p, "must not be zero");
                return false;
            }
            scene_.light.direction = d;
            return true;
        });
        return true;
    }

    void readCamera(const Json& j, const std::string& ptr)
    {
        if (!r_.object(j, ptr, {"name", "position", "target", "fovY"}))
            return;
        Camera c;
        r_.field(j, ptr, "name", true, [&](const Json& v, const std::string& p) {
            if (!r_.string(v, p, c.name))
                return false;
            if (c.name.empty()) {
                r_.error(p, "must not be empty");
                return false;
            }
            for (const Camera& other : scene_.cameras)
                if (other.name == c.name) {
                    r_.error(p, "duplicate camera name \"" + c.name + "\"");
                    return false;
                }
            return true;
        });
        bool pos = r_.field(j, ptr, "position", true, [&](const Json& v, const std::string& p) { return r_.vec(v, p, kWorld, c.position); });
        bool tgt = r_.field(j, ptr, "target", true, [&](const Json& v, const std::string& p) { return r_.vec(v, p, kWorld, c.target); });
        if (pos && tgt && c.position == c.target)
            r_.error(key(ptr, "target"), "must differ from position");
        r_.optNumber(j, ptr, "fovY", {1, 179, true, true}, c.fovY);
        scene_.cameras.push_back(std::move(c));
    }

    void readSpecies(const Json& j, const std::string& ptr)
    {
        Species s;
        if (j.is_object() && j.contains("preset")) {
            if (!r_.object(j, ptr, {"preset"}))
                return;
            std::string preset;
            if (!r_.string(j["preset"], key(ptr, "preset"), preset))
                return;
            if (preset.empty()) {
                r_.error(key(ptr, "preset"), "must not be empty");
                return;
            }
            if (!readPreset(preset, key(ptr, "preset"), s))
                return;
            s.preset = preset;
        } else if (!readSpeciesBody(r_, j, ptr, scene_.branchBudget, s)) {
            return;
        }
        if (!s.name.empty()) {
            if (findSpecies(scene_, s.name)) {
                r_.error(s.preset ? key(ptr, "preset") : key(ptr, "name"), "duplicate species name \"" + s.name + "\"");
                return;
            }
            declaredSpecies_.insert(s.name);
        }
        for (const Species& other : scene_.species)
            if (!s.name.empty() && speciesSeedName(other) == speciesSeedName(s)) {
                r_.error(s.preset ? key(ptr, "preset") : key(ptr, s.seedName ? "seedName" : "name"),
                         "species \"" + s.name + "\" and \"" + other.name + "\" have the same seed name \"" +
                             std::string(speciesSeedName(s)) + "\" (a seedName, or the name without one, must be unique)");
                return;
            }
        scene_.species.push_back(std::move(s));
    }

    bool readPreset(const std::string& preset, const std::string& ptr, Species& s)
    {
        std::filesystem::path path = (baseDir_ / preset).lexically_normal();
        InputRead read = readInput(path, InputKind::Preset);
        if (!read.bytes) {
            r_.error(ptr, "preset " + path.string() + ": " + read.error);
            return false;
        }
        size_t before = errors_.size();
        StrictParse parsed = parseStrict(*read.bytes, path.string());
        addErrors(errors_, parsed.errors);
        if (!parsed.root)
            return false;
        Reader pr(path.string(), errors_);
        if (readHeader(pr, *parsed.root, "sylva-species")) {
            pr.object(*parsed.root, "", {"format", "version", "species"});
            pr.field(*parsed.root, "", "species", true, [&](const Json& v, const std::string& p) {
                return readSpeciesBody(pr, v, p, scene_.branchBudget, s);
            });
        }
        if (!s.name.empty())
            declaredSpecies_.insert(s.name);
        return errors_.size() == before;
    }

    void readTree(const Json& j, const std::string& ptr)
    {
        Tree t;
        bool idOk = false;
        TreeReader reader(r_, scene_.branchBudget, scene_.terrain, declaredSpecies_);
        reader.allowSketches(version_ >= 2);
        if (!reader.readTree(j, ptr, t, idOk))
            return;
        if (idOk)
            explicitIds_.push_back({t.id, ptr});
        scene_.trees.push_back(std::move(t));
    }

    void readScatter(const Json& j, const std::string& ptr)
    {
        if (!r_.object(j, ptr, {"count", "seed", "firstId", "area", "minDistance", "species", "exclude"}))
            return;
        Scatter s;
        bool countOk = r_.field(j, ptr, "count", true, [&](const Json& v, const std::string& p) { return r_.integer(v, p, 0, 1000000, s.count); });
        bool firstOk = r_.field(j, ptr, "firstId", true, [&](const Json& v, const std::string& p) { return r_.u32(v, p, s.firstId); });
        r_.optU64(j, ptr, "seed", s.seed);
        bool areaOk = r_.field(j, ptr, "area", false, [&](const Json& v, const std::string& p) { return readArea(v, p, s); });
        bool distOk = r_.field(j, ptr, "minDistance", true,
                               [&](const Json& v, const std::string& p) { return r_.number(v, p, {0, 1000, true}, s.minDistance); });
        r_.field(j, ptr, "species", true, [&](const Json& v, const std::string& p) { return readWeights(v, p, s); });
        if (countOk && firstOk && s.count > 0 &&
            uint64_t(s.firstId) + uint64_t(s.count) - 1 > std::numeric_limits<uint32_t>::max())
            r_.error(key(ptr, "firstId"), "ids " + std::to_string(s.firstId) + " + " + std::to_string(s.count) +
                                              " trees run past 4294967295");
        if (countOk && distOk && areaOk)
            checkFits(s, ptr);
        const bool idsOk = countOk && firstOk;
        r_.field(j, ptr, "exclude", false, [&](const Json& v, const std::string& p) { return readExclude(v, p, idsOk, s); });
        if (idsOk && s.count > 0)
            scatterIds_.push_back({s.firstId, uint64_t(s.firstId) + uint64_t(s.count) - 1, ptr, s.exclude});
        scene_.scatter.push_back(std::move(s));
    }

    // Brush strokes; a paint stroke's ids join the scatters' in checkIds().
    bool readPaint(const Json& v, const std::string& p)
    {
        if (!v.is_array()) {
            r_.wrongType(v, p, "an array of strokes");
            return false;
        }
        if (v.size() > kMaxStrokes) {
            r_.error(p, "at most " + std::to_string(kMaxStrokes) + " strokes, got " + std::to_string(v.size()));
            return false;
        }
        size_t points = 0;
        int64_t darts = 0;
        for (size_t i = 0; i < v.size(); ++i) {
            const std::string sp = idx(p, i);
            Stroke s;
            size_t before = errors_.size();
            if (!readStroke(r_, v[i], sp, {scene_.terrain, declaredSpecies_}, s))
                continue;
            points += s.path.size();
            if (errors_.size() == before && s.kind == StrokeKind::Paint) {
                const int64_t n = paintDarts(s);
                darts += n;
                if (n > 0)
                    scatterIds_.push_back({s.firstId, uint64_t(s.firstId) + uint64_t(n) - 1, sp, s.exclude});
            }
            scene_.paint.push_back(std::move(s));
        }
        if (points > kMaxPaintPoints)
            r_.error(p, "the strokes have " + std::to_string(points) + " path points in all: at most " + std::to_string(kMaxPaintPoints));
        if (darts > kMaxPaintDarts)
            r_.error(p, "the paint strokes throw " + std::to_string(darts) + " darts in all: at most " +
                            std::to_string(kMaxPaintDarts) + " (lower their density, or shorten them)");
        return true;
    }

    bool readArea(const Json& v, const std::string& p, Scatter& s)
    {
        if (!r_.object(v, p, {"center", "size"}))
            return false;
        Area a;
        bool c = r_.field(v, p, "center", true, [&](const Json& x, const std::string& q) { return r_.vec(x, q, kWorld, a.center); });
        bool z = r_.field(v, p, "size", true, [&](const Json& x, const std::string& q) { return r_.vec(x, q, {0, 100000, true}, a.size); });
        if (!c || !z)
            return false;
        const Vec2& ts = scene_.terrain.size;
        if (std::abs(a.center[0]) + 0.5 * a.size[0] > 0.5 * ts[0] + 1e-9 ||
            std::abs(a.center[1]) + 0.5 * a.size[1] > 0.5 * ts[1] + 1e-9) {
            r_.error(p, "the area must lie on the " + num(ts[0]) + " x " + num(ts[1]) + " m terrain");
            return false;
        }
        s.area = a;
        return true;
    }

    bool readWeights(const Json& v, const std::string& p, Scatter& s)
    {
        if (!v.is_object()) {
            r_.wrongType(v, p, "an object of species weights");
            return false;
        }
        if (v.empty()) {
            r_.error(p, "needs at least one species");
            return false;
        }
        for (const auto& [name, weight] : v.items()) {
            std::string wp = key(p, name);
            double w = 0;
            bool ok = r_.number(weight, wp, {0, 1e6, true}, w);
            if (!declaredSpecies_.count(name)) {
                r_.error(wp, "unknown species \"" + name + "\"");
                ok = false;
            }
            if (ok)
                s.species.push_back({name, w});
        }
        return true;
    }

    // Whether count trees minDistance apart can fit in the scatter's area at all.
    void checkFits(const Scatter& s, const std::string& ptr)
    {
        Vec2 size = s.area ? s.area->size : scene_.terrain.size;
        double d = s.minDistance;
        // Hexagonal packing, the densest there is, puts one tree per d^2 * sqrt(3)/2.
        double most = size[0] * size[1] / (d * d * 0.8660254037844386);
        if (double(s.count) > most)
            r_.error(key(ptr, "count"), std::to_string(s.count) + " trees " + num(d) + " m apart cannot fit in " +
                                            num(size[0]) + " x " + num(size[1]) + " m (at most " +
                                            std::to_string(int64_t(most)) + ")");
    }

    // `idsOk`: count and firstId were read, so the ids can be checked against them.
    bool readExclude(const Json& v, const std::string& p, bool idsOk, Scatter& s)
    {
        return readExcludeIds(r_, v, p, [&](uint32_t id) {
            if (!idsOk || (id >= s.firstId && uint64_t(id) < uint64_t(s.firstId) + uint64_t(s.count)))
                return std::string();
            return "tree id " + std::to_string(id) + " is not one of this scatter's ids " + std::to_string(s.firstId) +
                   ".." + std::to_string(uint64_t(s.firstId) + uint64_t(s.count) - 1);
        }, s.exclude);
    }

    void checkIds()
    {
        std::map<uint32_t, std::string> seen;
        for (const auto& [id, ptr] : explicitIds_) {
            auto [it, inserted] = seen.emplace(id, ptr);
            if (!inserted) {
                r_.error(key(ptr, "id"), "duplicate tree id " + std::to_string(id) + " (also " + it->second + ")");
                continue;
            }
            for (const ScatterIds& s : scatterIds_)
                if (id >= s.first && id <= s.last && !std::binary_search(s.exclude.begin(), s.exclude.end(), id))
                    r_.error(key(ptr, "id"), "tree id " + std::to_string(id) + " is also given to a tree of " + s.ptr +
                                                 " (ids " + std::to_string(s.first) + ".." + std::to_string(s.last) +
                                                 "; list it in its \"exclude\" to replace that tree)");
        }
        for (size_t b = 0; b < scatterIds_.size(); ++b)
            for (size_t a = 0; a < b; ++a) {
                const ScatterIds& x = scatterIds_[a];
                const ScatterIds& y = scatterIds_[b];
                if (y.first <= x.last && x.first <= y.last)
                    r_.error(key(y.ptr, "firstId"), "ids " + std::to_string(y.first) + ".." + std::to_string(y.last) +
                                                        " overlap those of " + x.ptr + " (" + std::to_string(x.first) +
                                                        ".." + std::to_string(x.last) + ")");
            }
    }

    struct ScatterIds {
        uint64_t first;
        uint64_t last;
        std::string ptr;
        std::vector<uint32_t> exclude; // sorted
    };

    Reader r_;
    std::vector<LoadError>& errors_;
    std::filesystem::path baseDir_;
    Scene scene_;
    std::set<std::string> declaredSpecies_; // names of species read, even with errors (no cascades)
    int version_ = 1;
    std::vector<std::pair<uint32_t, std::string>> explicitIds_;
    std::vector<ScatterIds> scatterIds_;
};

} // namespace

LoadResult sceneFromRoot(const Json& root, const std::string& fileName, std::vector<LoadError> errors)
{
    LoadResult result;
    SceneReader reader(fileName, errors);
    try {
        reader.read(root);
    } catch (const TooManyErrors&) { // the errors so far are the result
    }
    if (errors.empty())
        result.scene = std::move(reader.scene());
    result.errors = std::move(errors);
    return result;
}

} // namespace scene::detail
