#include "expand.h"

#include "growth_param_table.h"
#include "placed_trees.h"
#include "scatter_plan.h"
#include "terrain.h"
#include "terrain_field.h"

#include "growth/rng.h"
#include "growth/sketch/sketch_hosts.h"
#include "growth/two_line.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

namespace scene {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint64_t kVolumeSalt = 0x5bec1e5;     // a species tree's volume stream
constexpr uint64_t kInstanceSalt = 0x1457a1ce;  // a variant tree's variant, rotation and scale
constexpr uint64_t kExplicitKeySalt = 0xe7b11c17; // an explicit tree's template key
constexpr uint64_t kAgeSalt = 0xa9e5;             // a species tree's age, from its template seed
constexpr uint64_t kAgeKeySalt = 0xa9e5c1a5;      // a variant tree given its own age: its own template

using detail::PlacedTree;
using detail::planScatter;
using detail::ScatterPlan;

float rad(double degrees) { return float(degrees * (kPi / 180.0)); }

glm::vec3 v3(const Vec3& v) { return {float(v[0]), float(v[1]), float(v[2])}; }
Vec3 d3(glm::vec3 v) { return {double(v.x), double(v.y), double(v.z)}; }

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

// A species tree: unique (its own seed) or one of the species' K shared templates. A given rotation or
// scale replaces the random one.
Instance instanceOf(const Scene& scene, const Species& species, uint64_t seed, std::optional<double> rotation,
                    std::optional<double> scale)
{
    Instance in;
    if (species.variants <= 0) {
        in.rotation = rotation ? rad(*rotation) : 0.0f;
        in.scale = scale ? float(*scale) : 1.0f;
        in.templateSeed = seed;
        return in;
    }
    growth::Pcg32 rng(growth::hash64(seed, kInstanceSalt));
    in.variant = rng.uniformInt(0, species.variants - 1);
    float randomRotation = rng.uniform(0.0f, float(2.0 * kPi));
    float randomScale = rng.uniform(0.85f, 1.15f);
    in.rotation = rotation ? rad(*rotation) : randomRotation;
    in.scale = scale ? float(*scale) : randomScale;
    in.templateSeed = growth::hash64(growth::hash64(scene.seed, nameHash(speciesSeedName(species))), uint64_t(in.variant));
    return in;
}

// Degrees that rad() turns back into exactly `radians`.
double degreesOf(float radians)
{
    double d = double(radians) * (180.0 / kPi);
    for (int i = 0; i < 8 && rad(d) != radians; ++i)
        d = std::nextafter(d, rad(d) < radians ? 1e9 : -1e9);
    return d;
}

// A young tree puts out fewer buds: each count times sqrt(age), rounded, and at least 1 where it was.
void ageBuds(GrowthParams& g, double age)
{
    const double f = std::sqrt(age);
    for (IntRange* r : {&g.firstBuds, &g.secondBuds}) {
        r->min = r->min > 0 ? std::max(1, int(std::lround(r->min * f))) : 0;
        r->max = r->max > 0 ? std::max(1, int(std::lround(r->max * f))) : 0;
    }
}

bool excluded(const Scatter& sc, uint32_t id) { return std::binary_search(sc.exclude.begin(), sc.exclude.end(), id); }

bool inScatter(const Scatter& sc, uint32_t id)
{
    return sc.count > 0 && id >= sc.firstId && uint64_t(id) < uint64_t(sc.firstId) + uint64_t(sc.count);
}

// The scatter that grows tree `id` (placed and not excluded), or -1.
int scatterOf(const Scene& scene, uint32_t id)
{
    for (size_t i = 0; i < scene.scatter.size(); ++i)
        if (inScatter(scene.scatter[i], id) && !excluded(scene.scatter[i], id))
            return int(i);
    return -1;
}

class Expander {
public:
    Expander(const Scene& scene, const std::string& fileName, std::vector<LoadError>& errors)
        : scene_(scene), file_(fileName), errors_(errors), ground_(terrainField(scene)), light_(v3(scene.light.direction))
    {
    }

    std::optional<ExpandedTree> explicitTree(size_t i)
    {
        const Tree& tree = scene_.trees[i];
        const std::string ptr = "/trees/" + std::to_string(i);
        ExpandedTree t;
        t.id = tree.id;
        place(t, tree.position);
        const uint64_t seed = treeSeed(scene_, tree);
        const Species* sp = tree.species ? findSpecies(scene_, *tree.species) : nullptr;
        if (tree.sketch) {
            t.rotation = tree.rotation ? rad(*tree.rotation) : 0.0f;
            t.scale = tree.scale ? float(*tree.scale) : 1.0f;
            t.templateKey = growth::hash64(growth::hash64(seed, kExplicitKeySalt), tree.id);
            t.spec.seed = seed;
            t.spec.sketch = std::make_shared<const sketch::SketchTree>(*tree.sketch);
            if (!tree.volumes.empty()) { // both methods: the volumes grow from the sketch's branches
                t.spec.volumes = toGrowthVolumes(tree.volumes);
                t.spec.seeds = sketch::hostSeeds(*t.spec.sketch, t.spec.volumes);
            }
        } else if (!tree.volumes.empty()) {
            t.species = tree.species.value_or("");
            t.rotation = tree.rotation ? rad(*tree.rotation) : 0.0f;
            t.scale = tree.scale ? float(*tree.scale) : 1.0f;
            // Never shared: another tree with this seed may hold other volumes (an edited variant tree
            // keeps its template's seed).
            t.templateKey = growth::hash64(growth::hash64(seed, kExplicitKeySalt), tree.id);
            t.spec.seed = seed;
            t.spec.volumes = toGrowthVolumes(tree.volumes);
        } else if (sp) {
            fromSpecies(t, *sp, seed, tree.rotation, tree.scale, tree.age);
        } else {
            errors_.push_back({file_, ptr, "needs a species, volumes or a sketch"});
            return std::nullopt;
        }
        if (!check(t, ptr))
            return std::nullopt;
        return t;
    }

    std::optional<ExpandedTree> scatteredTree(size_t i, const ScatterPlan& plan, size_t k)
    {
        ExpandedTree t;
        t.id = uint32_t(scene_.scatter[i].firstId + k);
        place(t, plan.points[k]);
        fromSpecies(t, *plan.species[k], growth::hash64(scene_.seed, t.id), std::nullopt, std::nullopt, std::nullopt);
        if (!check(t, "/scatter/" + std::to_string(i)))
            return std::nullopt;
        return t;
    }

    // A scattered or painted tree after the brush strokes (placed_trees.h).
    std::optional<ExpandedTree> placedTree(const PlacedTree& p)
    {
        ExpandedTree t;
        t.id = p.id;
        place(t, p.position);
        fromSpecies(t, *p.species, p.seed, std::nullopt, std::nullopt, std::nullopt);
        if (!check(t, p.scatter >= 0 ? "/scatter/" + std::to_string(p.scatter) : "/paint/" + std::to_string(p.stroke)))
            return std::nullopt;
        return t;
    }

private:
    void place(ExpandedTree& t, const Vec2& xz)
    {
        t.position = {xz[0], double(ground_->height(float(xz[0]), float(xz[1]))), xz[1]};
        t.spec.lightDirection = light_;
        t.spec.branchBudget = scene_.branchBudget;
    }

    void fromSpecies(ExpandedTree& t, const Species& sp, uint64_t seed, std::optional<double> rotation,
                     std::optional<double> scale, std::optional<double> age)
    {
        Instance in = instanceOf(scene_, sp, seed, rotation, scale);
        t.species = sp.name;
        t.rotation = in.rotation;
        t.scale = in.scale;
        t.variant = in.variant;
        t.templateKey = in.templateSeed;
        // A variant tree given its own age no longer looks like its template: it gets a key of its own.
        if (age && in.variant >= 0)
            t.templateKey = growth::hash64(in.templateSeed, kAgeKeySalt, std::bit_cast<uint64_t>(*age));
        t.spec.seed = in.templateSeed;
        t.spec.volumes = toGrowthVolumes(speciesTreeVolumes(sp, in.templateSeed, age));
    }

    bool check(const ExpandedTree& t, const std::string& ptr)
    {
        if (const char* problem = growth::validateSpec(t.spec)) {
            errors_.push_back({file_, ptr, "tree " + std::to_string(t.id) + " cannot grow: " + problem});
            return false;
        }
        return true;
    }

    const Scene& scene_;
    const std::string& file_;
    std::vector<LoadError>& errors_;
    std::shared_ptr<const TerrainField> ground_; // built once for all the trees
    glm::vec3 light_;
};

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
    GrowthParams fixed = g;
    fixed.gravitropism = {gravitropism, gravitropism};
    fixed.phototropism = {phototropism, phototropism};
    return toVolumeParams(fixed);
}

growth::VolumeParams toVolumeParams(const GrowthParams& g)
{
    growth::VolumeParams p;
    for (const GrowthParam& row : growthParams())
        row.toGrowth(g, p);
    return p;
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

std::optional<double> speciesAge(const Species& species, uint64_t seed)
{
    if (!species.age)
        return std::nullopt;
    growth::Pcg32 rng(growth::hash64(seed, kAgeSalt));
    return species.age->min + (species.age->max - species.age->min) * double(rng.uniform());
}

std::vector<Volume> speciesTreeVolumes(const Species& species, uint64_t seed, std::optional<double> age)
{
    if (!age)
        age = speciesAge(species, seed);
    // An older tree is larger (size ~ age^0.7) and denser (buds ~ age^0.5); no age: the template as written.
    const float size = age ? float(std::pow(*age, 0.7)) : 1.0f;
    growth::Pcg32 rng(growth::hash64(seed, kVolumeSalt));
    int levels = rng.uniformInt(species.stackCount.min, species.stackCount.max);
    levels = std::clamp(levels, 1, int(species.volumes.size()));
    std::vector<Volume> out;
    out.reserve(size_t(levels));
    glm::vec3 base(0.0f);
    for (int k = 0; k < levels; ++k) {
        const VolumeTemplate& t = species.volumes[size_t(k)];
        float height = draw(rng, t.height);
        float wb = draw(rng, t.bottomWidth);
        float wt = draw(rng, t.topWidth);
        if (age) {
            height *= size;
            wb *= size;
            wt *= size;
        }
        float tilt = rad(draw(rng, t.tilt));
        float azimuth = rng.uniform(0.0f, float(2.0 * kPi));
        glm::vec3 dir(std::sin(tilt) * std::cos(azimuth), std::cos(tilt), std::sin(tilt) * std::sin(azimuth));
        glm::vec3 top = base + height * dir;
        // Every value is a float widened to double, so toGrowthVolumes() narrows it back exactly.
        Volume v;
        v.parent = k - 1;
        v.shape = Frustum{d3(base), d3(top), double(wb), double(wt)};
        v.params = t.params;
        if (age)
            ageBuds(v.params, *age);
        // Then every ranged parameter (the tropisms), in table order.
        for (const GrowthParam& row : growthParams()) {
            ParamRef ref = row.member(v.params);
            if (Range** r = std::get_if<Range*>(&ref)) {
                double x = double(draw(rng, **r));
                **r = {x, x};
            }
        }
        out.push_back(std::move(v));
        base = top;
    }
    return out;
}

std::vector<growth::Volume> speciesVolumes(const Species& species, uint64_t seed, std::optional<double> age)
{
    return toGrowthVolumes(speciesTreeVolumes(species, seed, age));
}

ExpandResult expandScene(const Scene& scene, const std::string& fileName)
{
    ExpandResult result;
    Expander expander(scene, fileName, result.errors);
    for (size_t i = 0; i < scene.trees.size(); ++i)
        if (std::optional<ExpandedTree> t = expander.explicitTree(i))
            result.trees.push_back(std::move(*t));
    if (!scene.paint.empty()) { // the strokes decide which scattered trees stand, and add painted ones
        detail::PlacedTrees placed = detail::placeTrees(scene, fileName, result.errors);
        for (const PlacedTree& p : placed.trees)
            if (!p.excluded)
                if (std::optional<ExpandedTree> t = expander.placedTree(p))
                    result.trees.push_back(std::move(*t));
    }
    for (size_t i = 0; i < scene.scatter.size() && scene.paint.empty(); ++i) {
        ScatterPlan plan = planScatter(scene, i, fileName, result.errors);
        if (!plan.ok)
            continue;
        const Scatter& sc = scene.scatter[i];
        for (size_t k = 0; k < plan.points.size(); ++k) {
            if (excluded(sc, uint32_t(sc.firstId + k)))
                continue;
            if (std::optional<ExpandedTree> t = expander.scatteredTree(i, plan, k))
                result.trees.push_back(std::move(*t));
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

ExpandResult expandTree(const Scene& scene, uint32_t id, const std::string& fileName)
{
    ExpandResult result;
    Expander expander(scene, fileName, result.errors);
    for (size_t i = 0; i < scene.trees.size(); ++i) {
        if (scene.trees[i].id != id)
            continue;
        if (std::optional<ExpandedTree> t = expander.explicitTree(i))
            result.trees.push_back(std::move(*t));
        return result;
    }
    if (!scene.paint.empty()) {
        std::optional<PlacedTree> p = detail::placedTree(scene, id, fileName, result.errors);
        if (p && !p->excluded)
            if (std::optional<ExpandedTree> t = expander.placedTree(*p))
                result.trees.push_back(std::move(*t));
        if (!result.errors.empty() || (p && !p->excluded))
            return result;
    } else if (int i = scatterOf(scene, id); i >= 0) {
        ScatterPlan plan = planScatter(scene, size_t(i), fileName, result.errors);
        if (plan.ok)
            if (std::optional<ExpandedTree> t = expander.scatteredTree(size_t(i), plan, id - scene.scatter[size_t(i)].firstId))
                result.trees.push_back(std::move(*t));
        return result;
    }
    result.errors.push_back({fileName, "", "no tree with id " + std::to_string(id)});
    return result;
}

std::vector<uint32_t> changedTrees(const std::vector<ExpandedTree>& before, const std::vector<ExpandedTree>& after)
{
    auto same = [](const ExpandedTree& a, const ExpandedTree& b) {
        return a.position == b.position && a.rotation == b.rotation && a.scale == b.scale && a.species == b.species &&
               a.variant == b.variant && a.templateKey == b.templateKey && growth::sameSpec(a.spec, b.spec);
    };
    std::vector<uint32_t> ids;
    size_t i = 0, j = 0;
    while (i < before.size() || j < after.size()) {
        if (j == after.size() || (i < before.size() && before[i].id < after[j].id)) {
            ids.push_back(before[i++].id);
        } else if (i == before.size() || after[j].id < before[i].id) {
            ids.push_back(after[j++].id);
        } else {
            if (!same(before[i], after[j]))
                ids.push_back(after[j].id);
            ++i, ++j;
        }
    }
    return ids;
}

bool hasTree(const Scene& scene, uint32_t id)
{
    for (const Tree& t : scene.trees)
        if (t.id == id)
            return true;
    if (!scene.paint.empty()) {
        std::vector<LoadError> errors;
        std::optional<PlacedTree> p = detail::placedTree(scene, id, {}, errors);
        return p && !p->excluded;
    }
    return scatterOf(scene, id) >= 0;
}

UniqueTreeResult uniqueTree(const Scene& scene, uint32_t id, const std::string& fileName)
{
    UniqueTreeResult result;
    const Tree* tree = nullptr;
    for (size_t i = 0; i < scene.trees.size() && !tree; ++i)
        if (scene.trees[i].id == id) {
            tree = &scene.trees[i];
            result.treeIndex = int(i);
        }
    if (tree && (!tree->volumes.empty() || tree->sketch)) {
        result.tree = *tree;
        return result;
    }
    const Species* species = nullptr;
    uint64_t seed = 0;
    Tree out;
    if (tree) {
        out = *tree;
        species = tree->species ? findSpecies(scene, *tree->species) : nullptr;
        seed = treeSeed(scene, *tree);
    } else if (!scene.paint.empty()) {
        if (std::optional<PlacedTree> p = detail::placedTree(scene, id, fileName, result.errors); p && !p->excluded) {
            species = p->species;
            out.id = id;
            out.position = p->position;
            out.species = species->name;
            seed = p->seed;
            result.scatter = p->scatter;
            result.stroke = p->stroke;
        }
        if (!result.errors.empty())
            return result;
    } else {
        if (int i = scatterOf(scene, id); i >= 0) {
            ScatterPlan plan = planScatter(scene, size_t(i), fileName, result.errors);
            if (!plan.ok)
                return result;
            const size_t k = id - scene.scatter[size_t(i)].firstId;
            species = plan.species[k];
            out.id = id;
            out.position = plan.points[k];
            out.species = species->name;
            seed = growth::hash64(scene.seed, id);
            result.scatter = i;
        }
    }
    if (!species) {
        result.errors.push_back({fileName, "", "no tree with id " + std::to_string(id)});
        return result;
    }
    Instance in = instanceOf(scene, *species, seed, out.rotation, out.scale);
    if (in.templateSeed != growth::hash64(scene.seed, id))
        out.seed = in.templateSeed;
    if (in.variant >= 0) {
        if (!out.rotation)
            out.rotation = degreesOf(in.rotation);
        if (!out.scale)
            out.scale = double(in.scale);
    }
    out.volumes = speciesTreeVolumes(*species, in.templateSeed, out.age);
    out.age.reset(); // the volumes have the tree's size now
    result.tree = std::move(out);
    return result;
}

} // namespace scene
