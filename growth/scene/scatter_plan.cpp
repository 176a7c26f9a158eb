#include "scatter_plan.h"

#include "placement_rules.h"
#include "scatter.h"
#include "spacing_grid.h"

#include <algorithm>
#include <cmath>

namespace scene::detail {
namespace {

constexpr uint64_t kSpeciesPickSalt = 0x5be5;      // a scatter's species choices
constexpr uint64_t kRuledScatterSalt = 0x7a1ed5ca; // the darts of a scatter with placement rules

double unit(growth::Pcg32& rng) { return double(rng.next()) * (1.0 / 4294967296.0); }

// Darts over the area, each of a species chosen by weight and kept with the probability its rules give
// there, until `count` are kept at minDistance from each other or 100 count + 1000 were thrown.
void ruledScatter(const Scene& scene, const Scatter& sc, uint64_t seed, const std::vector<SpeciesWeight>& weights,
                  const std::vector<const Species*>& species, double total, ScatterPlan& plan)
{
    const Vec2 center = sc.area ? sc.area->center : Vec2{0, 0};
    const Vec2 size = sc.area ? sc.area->size : scene.terrain.size;
    const Vec2 lo{center[0] - 0.5 * size[0], center[1] - 0.5 * size[1]};
    const Vec2 hi{lo[0] + size[0], lo[1] + size[1]};
    SpacingGrid grid(lo, hi, sc.minDistance, size_t(sc.count));
    std::vector<std::vector<Vec2>> parents(species.size());
    growth::Pcg32 rng(growth::hash64(seed, kRuledScatterSalt));
    const int64_t attempts = 100 * int64_t(sc.count) + 1000;
    for (int64_t a = 0; a < attempts && int64_t(plan.points.size()) < sc.count; ++a) {
        const Dart d = drawDart(rng);
        const size_t s = pickWeighted(weights, total, d.species);
        Vec2 p;
        if (!clusterDart(*species[s], d, parents[s], sc.minDistance, p))
            p = {lo[0] + size[0] * d.a, lo[1] + size[1] * d.b};
        if (!(p[0] >= lo[0] && p[0] < hi[0] && p[1] >= lo[1] && p[1] < hi[1]) || !grid.clear(p[0], p[1]))
            continue;
        if (species[s]->placement && !(d.keep < placementAcceptance(scene, *species[s]->placement, p[0], p[1])))
            continue;
        grid.add(p[0], p[1]);
        parents[s].push_back(p);
        plan.points.push_back(p);
        plan.species.push_back(species[s]);
    }
}

} // namespace

Dart drawDart(growth::Pcg32& rng)
{
    Dart d;
    d.species = unit(rng);
    d.cluster = unit(rng);
    d.a = unit(rng);
    d.b = unit(rng);
    d.parent = unit(rng);
    d.keep = unit(rng);
    return d;
}

void orderBySeedName(std::vector<SpeciesWeight>& weights, std::vector<const Species*>& species)
{
    std::vector<size_t> order(species.size());
    for (size_t k = 0; k < order.size(); ++k)
        order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return speciesSeedName(*species[a]) < speciesSeedName(*species[b]);
    });
    std::vector<SpeciesWeight> w;
    std::vector<const Species*> sp;
    for (size_t k : order) {
        w.push_back(weights[k]);
        sp.push_back(species[k]);
    }
    weights = std::move(w);
    species = std::move(sp);
}

size_t pickWeighted(const std::vector<SpeciesWeight>& weights, double total, double u)
{
    u *= total;
    size_t s = 0;
    while (s + 1 < weights.size() && u >= weights[s].weight) {
        u -= weights[s].weight;
        ++s;
    }
    return s;
}

bool clusterDart(const Species& species, const Dart& d, const std::vector<Vec2>& parents, double minDistance, Vec2& out)
{
    if (!species.placement || !(d.cluster < species.placement->clustering) || parents.empty())
        return false;
    const Vec2& p = parents[std::min(parents.size() - 1, size_t(d.parent * double(parents.size())))];
    const double angle = 2 * 3.14159265358979323846 * d.a;
    const double distance = minDistance * (1 + 1.5 * d.b);
    out = {p[0] + distance * std::cos(angle), p[1] + distance * std::sin(angle)};
    return true;
}

ScatterPlan planScatter(const Scene& scene, size_t i, const std::string& fileName, std::vector<LoadError>& errors)
{
    ScatterPlan plan;
    const Scatter& sc = scene.scatter[i];
    const std::string ptr = "/scatter/" + std::to_string(i);
    const uint64_t seed = scatterSeed(scene, i);
    std::vector<const Species*> species;
    double total = 0;
    bool ruled = false;
    for (const SpeciesWeight& w : sc.species) {
        species.push_back(findSpecies(scene, w.species));
        total += w.weight;
        ruled = ruled || (species.back() && hasPlacementRules(*species.back()));
    }
    if (species.empty() || std::find(species.begin(), species.end(), nullptr) != species.end()) {
        errors.push_back({fileName, ptr + "/species", "names a species this scene does not have"});
        return plan;
    }
    std::vector<SpeciesWeight> weights = sc.species;
    orderBySeedName(weights, species);
    if (ruled) {
        ruledScatter(scene, sc, seed, weights, species, total, plan);
    } else {
        PoissonOptions options;
        options.center = sc.area ? sc.area->center : Vec2{0, 0};
        options.size = sc.area ? sc.area->size : scene.terrain.size;
        options.minDistance = sc.minDistance;
        options.count = sc.count;
        options.seed = seed;
        plan.points = poissonDisk(options);
    }
    if (int(plan.points.size()) < sc.count) {
        errors.push_back({fileName, ptr, "placed only " + std::to_string(plan.points.size()) + " of " +
                                             std::to_string(sc.count) +
                                             " trees: lower count or minDistance, or enlarge the area" +
                                             (ruled ? " (its species' placement rules leave less room)" : "")});
        return plan;
    }
    if (!ruled) {
        growth::Pcg32 pick(growth::hash64(seed, kSpeciesPickSalt));
        plan.species.reserve(plan.points.size());
        for (size_t k = 0; k < plan.points.size(); ++k)
            plan.species.push_back(species[pickWeighted(weights, total, double(pick.next()) * (1.0 / 4294967296.0))]);
    }
    plan.ok = true;
    return plan;
}

} // namespace scene::detail
