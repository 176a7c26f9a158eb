// Render-side looks of trees: per-species bark and leaf (a "look"), and the season's effect on leaves.
// Looks never change growth: a tree's mesh and hash are the same whatever its look or the season.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>

namespace engine {

// A tree mesh's look: the layer of the bark texture array, the leaf blade the leaf shaders draw
// (shaders/leaf_blade.glsl), its autumn colour and whether it keeps its leaves in winter. Ground cover
// (grass, shrubs) has its own: evergreen, with its drawn blade.
enum class TreeLook : uint32_t { Broadleaf = 0, Birch = 1, Conifer = 2, Poplar = 3, GroundCover = 4 };
constexpr uint32_t kTreeLookCount = 5;
constexpr uint32_t kBarkLookCount = 4; // bark texture layers: the tree looks (ground cover uses broadleaf's)

struct LookTraits {
    const char* name;  // "broadleaf", "birch", "conifer", "poplar", "ground cover" (export's material names)
    glm::vec3 autumn;  // linear colour its leaves turn to in autumn
    bool evergreen;    // keeps its leaves (and their colour, a little darker) through winter
};

// The one table of the looks' traits (engine/tree_look.cpp); the shaders read it through MeshInfo.
const LookTraits& lookTraits(TreeLook look);

// The season's effect on deciduous leaves, from a continuous season value (0 spring, 1 summer, 2 autumn,
// 3 winter; values between blend the two neighbours). One definition for the shaders (FrameUniforms::
// season) and the CPU (which skips the leaves of bare trees altogether).
struct SeasonState {
    float value = 1;    // the season, clamped to [0, 3]
    float fresh = 0;    // [0, 1]: spring's light yellow-green and smaller leaves; 1 at 0 (spring), 0 from 1
    float autumn = 0;   // [0, 1]: how far autumn colours have spread (per leaf, from a hash); 1 at 2.5
    float dropped = 0;  // [0, 1]: the share of a deciduous tree's leaves shed; 1 (bare) from 2.9
    float winter = 0;   // [0, 1]: winter's darker evergreens and dormant ground; 1 at 3
};
SeasonState seasonState(float season);

// Whether a deciduous look is bare (draws no leaves at all) in this season.
bool leafless(TreeLook look, const SeasonState& season);

// One leaf in a season, as shaders/season.glsl draws it (the same formulas, for export): its hash from
// its card's first three words (LeafCard: position, size and orientation, as stored), whether it is
// shed, and its colour (linear) from its grown colour.
using LeafWords = std::array<uint32_t, 3>;
float leafHash(const LeafWords& words);
bool leafShed(TreeLook look, float hash, const SeasonState& season);
glm::vec3 leafSeasonColor(glm::vec3 grown, TreeLook look, float hash, const SeasonState& season);

} // namespace engine
