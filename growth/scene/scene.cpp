#include "scene.h"

#include "growth/rng.h"

namespace scene {

const Species* findSpecies(const Scene& scene, std::string_view name)
{
    for (const Species& s : scene.species)
        if (s.name == name)
            return &s;
    return nullptr;
}

std::string_view speciesSeedName(const Species& species) { return species.seedName ? *species.seedName : species.name; }

uint64_t treeSeed(const Scene& scene, const Tree& tree)
{
    return tree.seed ? *tree.seed : growth::hash64(scene.seed, tree.id);
}

uint64_t scatterSeed(const Scene& scene, size_t scatterIndex)
{
    const Scatter& s = scene.scatter[scatterIndex];
    return s.seed ? *s.seed : growth::hash64(scene.seed, 0x5ca77e70ull + scatterIndex);
}

uint64_t strokeSeed(const Scene& scene, size_t strokeIndex)
{
    const Stroke& s = scene.paint[strokeIndex];
    return s.seed ? *s.seed : growth::hash64(scene.seed, 0x9a1a7000ull + strokeIndex);
}

} // namespace scene
