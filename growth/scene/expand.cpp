#include "expand.h"

#include "scatter.h"
#include "terrain.h"

#include "growth/rng.h"
#include "growth/two_line.h"

#include <algorithm>
#include <cmath>

namespace scene {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint64_t kVolumeSalt = 0x5bec1e5;     // a species tree's volume stream
constexpr uint64_t kInstanceSalt = 0x1457a1ce;  // a variant tree's variant, rotation and scale
constexpr uint64_t kSpeciesPickSalt = 0x5be5;   // a scatter's species choices

float rad(double degrees) { return float(degrees * (kPi / 180.0)); }

glm::vec3 v3(const Vec3& v) { return {float(v[0]), float(v[1]), float(v[2])}; }

float draw(growth::Pcg32& rng, const Range& r)
{
    // Always one draw, so a fixed value does not shift the stream of the values after it.
    float u = rng.uniform();
    return float(r.min + (r.max - r.min) * double(u));
}

struct Instance {
    int variant = -1;
    float rotation = 0;
    float scale = 1;
    uint64_t templateSeed = 0;
};

// A species tree: unique (its own seed) or one of the species' K shared templates.
Instance instanceOf(const Scene& scene, const Species& species, uint64_t seed, std::optional<double> rotation)
{
    Instance in;
    if (species.variants <= 0) {
        in.rotation = rotation ? rad(*rotation) : 0.0f;
        in.templateSeed = seed;
        return in;
    }
    growth::Pcg32 rng(growth::hash64(seed, kInstanceSalt));
    in.variant = rng.uniformInt(0, species.variants - 1);
    float randomRotation = rng.uniform(0.0f, float(2.0 * kPi));
    in.scale = rng.uniform(0.85f, 1.15f);
    in.rotation = rotation ? rad(*rotation) : randomRotation;
    in.templateSeed = growth::hash64(growth::hash64(scene.seed, nameHash(species.name)), uint64_t(in.variant));
    return in;
}

} // namespace

uint64_t nameHash(std::string_view name)
{
    uint64_t h = 0xcbf29ce484222325ull;
    for (char c : name) {
        h ^= uint8_t(c);
        h *= 0x100000001b3ull;
    }
    return h;
}

growth::VolumeParams toVolumeParams(const GrowthParams& g, double gravitropism, double phototropism)
{
    growth::VolumeParams p;
    p.firstBuds = {g.firstBuds.min, g.firstBuds.max};
    p.secondBuds = {g.secondBuds.min, g.secondBuds.max};
    p.branchAngleBottom = rad(g.branchAngle.bottom);
    p.branchAngleTop = rad(g.branchAngle.top);
    p.branchAngleJitter = rad(g.branchAngle.jitter);
    p.phyllotaxis = rad(g.phyllotaxis);
    p.azimuthJitter = rad(g.azimuthJitter);
    p.crownStart = float(g.crownStart);
    p.gravitropism = float(gravitropism);
    p.phototropism = float(phototropism);
    p.lengthRatio = float(g.lengthRatio);
    p.maxLevel = g.maxLevel;
    p.slopeForce = float(g.forces.slope);
    p.tiltForce = float(g.forces.tilt);
    p.offsetForce = float(g.forces.offset);
    p.inclinationForce = float(g.forces.inclination);
    p.forceA0 = float(g.forces.a0);
    p.forceA1 = float(g.forces.a1);
    p.leaves.perBranch = g.leaves.perBranch;
    p.leaves.size = float(g.leaves.size);
    p.leaves.color = v3(g.leaves.color);
    p.leaves.colorJitter = float(g.leaves.colorJitter);
    return p;
}

growth::VolumeParams toVolumeParams(const GrowthParams& g)
{
    return toVolumeParams(g, g.gravitropism.min, g.phototropism.min);
}

std::vector<growth::Volume> toGrowthVolumes(const std::vector<Volume>& volumes)
{
    std::vector<growth::Volume> out;
    out.reserve(volumes.size());
    for (const Volume& v : volumes) {
        growth::VolumeParams params = toVolumeParams(v.params);
        growth::Volume g;
        if (const auto* f = std::get_if<Frustum>(&v.shape)) {
            g = growth::makeVolume(v3(f->cb), v3(f->ct), float(f->wb), float(f->wt), params);
        } else {
            const Lines& l = std::get<Lines>(v.shape);
            growth::DrawnLines lines{{v3(l.bottom[0]), v3(l.bottom[1])}, {v3(l.top[0]), v3(l.top[1])}, v3(l.planeNormal)};
            g = growth::volumeFromLines(lines, params).volume;
        }
        g.kind = v.kind == VolumeKind::Independent ? growth::VolumeKind::Independent : growth::VolumeKind::Stacked;
        g.parent = v.parent;
        if (v.attach)
            g.attach = v3(*v.attach);
        if (g.kind == growth::VolumeKind::Stacked && g.parent >= 0)
            growth::stackOn(g, out[size_t(g.parent)]);
        out.push_back(g);
    }
    return out;
}

std::vector<growth::Volume> speciesVolumes(const Species& species, uint64_t seed)
{
    growth::Pcg32 rng(growth::hash64(seed, kVolumeSalt));
    int levels = rng.uniformInt(species.stackCount.min, species.stackCount.max);
    levels = std::clamp(levels, 1, int(species.volumes.size()));
    std::vector<growth::Volume> out;
    out.reserve(size_t(levels));
    glm::vec3 base(0.0f);
    for (int k = 0; k < levels; ++k) {
        const VolumeTemplate& t = species.volumes[size_t(k)];
        float height = draw(rng, t.height);
        float wb = draw(rng, t.bottomWidth);
        float wt = draw(rng, t.topWidth);
        float tilt = rad(draw(rng, t.tilt));
        float azimuth = rng.uniform(0.0f, float(2.0 * kPi));
        float gravitropism = draw(rng, t.params.gravitropism);
        float phototropism = draw(rng, t.params.phototropism);
        glm::vec3 dir(std::sin(tilt) * std::cos(azimuth), std::cos(tilt), std::sin(tilt) * std::sin(azimuth));
        glm::vec3 top = base + height * dir;
        growth::Volume v = growth::makeVolume(base, top, wb, wt, toVolumeParams(t.params, gravitropism, phototropism));
        if (k > 0) {
            v.parent = k - 1;
            growth::stackOn(v, out.back());
        }
        out.push_back(v);
        base = top;
    }
    return out;
}

ExpandResult expandScene(const Scene& scene, const std::string& fileName)
{
    ExpandResult result;
    const uint64_t groundSeed = terrainSeed(scene);
    const glm::vec3 light = v3(scene.light.direction);

    auto place = [&](ExpandedTree& t, const Vec2& xz) {
        t.position = {xz[0], double(terrainHeight(scene.terrain, groundSeed, float(xz[0]), float(xz[1]))), xz[1]};
        t.spec.lightDirection = light;
        t.spec.branchBudget = scene.branchBudget;
    };
    auto fromSpecies = [&](ExpandedTree& t, const Species& sp, uint64_t seed, std::optional<double> rotation) {
        Instance in = instanceOf(scene, sp, seed, rotation);
        t.species = sp.name;
        t.rotation = in.rotation;
        t.scale = in.scale;
        t.variant = in.variant;
        t.templateKey = in.templateSeed;
        t.spec.seed = in.templateSeed;
        t.spec.volumes = speciesVolumes(sp, in.templateSeed);
    };
    auto check = [&](const ExpandedTree& t, const std::string& ptr) {
        if (const char* problem = growth::validateSpec(t.spec))
            result.errors.push_back({fileName, ptr, "tree " + std::to_string(t.id) + " cannot grow: " + problem});
    };

    for (size_t i = 0; i < scene.trees.size(); ++i) {
        const Tree& tree = scene.trees[i];
        ExpandedTree t;
        t.id = tree.id;
        place(t, tree.position);
        const uint64_t seed = treeSeed(scene, tree);
        const Species* sp = tree.species ? findSpecies(scene, *tree.species) : nullptr;
        if (!tree.volumes.empty()) {
            t.species = tree.species.value_or("");
            t.rotation = tree.rotation ? rad(*tree.rotation) : 0.0f;
            t.templateKey = seed;
            t.spec.seed = seed;
            t.spec.volumes = toGrowthVolumes(tree.volumes);
        } else if (sp) {
            fromSpecies(t, *sp, seed, tree.rotation);
        } else {
            result.errors.push_back({fileName, "/trees/" + std::to_string(i), "needs a species or volumes"});
            continue;
        }
        check(t, "/trees/" + std::to_string(i));
        result.trees.push_back(std::move(t));
    }

    for (size_t i = 0; i < scene.scatter.size(); ++i) {
        const Scatter& sc = scene.scatter[i];
        const std::string ptr = "/scatter/" + std::to_string(i);
        const uint64_t seed = scatterSeed(scene, i);
        PoissonOptions options;
        options.center = sc.area ? sc.area->center : Vec2{0, 0};
        options.size = sc.area ? sc.area->size : scene.terrain.size;
        options.minDistance = sc.minDistance;
        options.count = sc.count;
        options.seed = seed;
        std::vector<Vec2> points = poissonDisk(options);
        if (int(points.size()) < sc.count) {
            result.errors.push_back({fileName, ptr, "placed only " + std::to_string(points.size()) + " of " +
                                                        std::to_string(sc.count) +
                                                        " trees: lower count or minDistance, or enlarge the area"});
            continue;
        }
        std::vector<const Species*> species;
        double total = 0;
        for (const SpeciesWeight& w : sc.species) {
            species.push_back(findSpecies(scene, w.species));
            total += w.weight;
        }
        if (species.empty() || std::find(species.begin(), species.end(), nullptr) != species.end()) {
            result.errors.push_back({fileName, ptr + "/species", "names a species this scene does not have"});
            continue;
        }
        growth::Pcg32 pick(growth::hash64(seed, kSpeciesPickSalt));
        for (size_t k = 0; k < points.size(); ++k) {
            double u = double(pick.next()) * (1.0 / 4294967296.0) * total;
            size_t s = 0;
            while (s + 1 < species.size() && u >= sc.species[s].weight) {
                u -= sc.species[s].weight;
                ++s;
            }
            ExpandedTree t;
            t.id = uint32_t(sc.firstId + k);
            place(t, points[k]);
            fromSpecies(t, *species[s], growth::hash64(scene.seed, t.id), std::nullopt);
            check(t, ptr);
            result.trees.push_back(std::move(t));
        }
    }

    if (!result.errors.empty()) {
        result.trees.clear();
        return result;
    }
    std::sort(result.trees.begin(), result.trees.end(),
              [](const ExpandedTree& a, const ExpandedTree& b) { return a.id < b.id; });
    return result;
}

} // namespace scene
