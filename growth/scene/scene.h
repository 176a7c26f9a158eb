// The scene Document: what a `sylva-scene` file (version 1, or 2 with sketched trees) holds (scenes/README.md documents every field).
//
// Plain values, compared with operator== (load, save and load again gives an equal Document). Units:
// metres, Y up, angles in DEGREES (the growth library takes radians: expand.h converts). Real numbers
// are stored as double, exactly as read; integers as integers. Optional fields remember whether the
// file gave them, so saving writes back what was read. The loader (scene_load.h) guarantees every
// range stated here; a Document built by hand must respect them before saveScene() or expandScene().
#pragma once

#include "growth/sketch/sketch_tree.h"
#include "look.h"
#include "understory_layer.h"
#include "weather.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace scene {

using Vec2 = std::array<double, 2>; // [x, z] on the ground
using Vec3 = std::array<double, 3>; // [x, y, z]

// A [min, max] pair, min <= max; in JSON a single number when min == max.
template <class T>
struct MinMax {
    T min = 0;
    T max = 0;
    bool operator==(const MinMax&) const = default;
};

using Range = MinMax<double>; // a value drawn uniformly from [min, max] per tree
using IntRange = MinMax<int>; // an integer range, both ends inclusive

// The growth parameters of a volume or volume template, with their defaults (growth::VolumeParams',
// docs/growth_model.md). Units, allowed ranges and meaning: the table in growth_param_table.cpp, which
// every reader and writer of these walks. In an explicit volume the tropisms are fixed (min == max);
// templates may give ranges.
struct BranchAngle {
    double bottom = 75; // degrees from the parent at the volume's bottom
    double top = 35;    // degrees at its top
    double jitter = 5;  // uniform +- degrees
    bool operator==(const BranchAngle&) const = default;
};

// External forces, Kim 2013, Eq. 1.
struct Forces {
    double slope = 0.5;       // k_s
    double tilt = 0.3;        // k_theta
    double offset = 0.5;      // k_g
    double inclination = 0.5; // k_i
    double a0 = 1;            // weight 1 / (a0 + a1 * order)
    double a1 = 1;
    bool operator==(const Forces&) const = default;
};

struct Leaves {
    int perBranch = 12;              // leaves per terminal branch
    double size = 0.12;              // metres
    Vec3 color = {0.23, 0.45, 0.12}; // linear RGB
    double colorJitter = 0.15;       // relative brightness
    int perNode = 1;                 // leaves at each leaf node: 1 alternate or spiral, 2 opposite, more a whorl or spray
    double divergence = 137.5;       // degrees from one leaf node to the next (137.5 spiral, 180 alternate, 90 decussate)
    bool operator==(const Leaves&) const = default;
};

// Bark form and branching habit (docs/growth_model.md, "Pipe model, flare and collars").
struct Form {
    double pipeExponent = 2.0; // Leonardo's rule: r_parent^e = sum of r_child^e
    double twigRadius = 0.004; // metres, the bark radius at a shoot's tip
    double flare = 0.6;        // root flare: extra radius at the trunk's foot, a fraction of its radius there
    int whorl = 0;             // trunk branches per whorl (conifers); 0 or 1: one at a time, spiralling
    double droop = 0;          // per metre: how far the lower branches sag toward their tips
    bool operator==(const Form&) const = default;
};

struct GrowthParams {
    IntRange firstBuds = {8, 16};    // branches
    IntRange secondBuds = {4, 10};   // branches
    BranchAngle branchAngle;
    double phyllotaxis = 137.5;      // degrees
    double azimuthJitter = 10;       // degrees
    double crownStart = 0.25;        // fraction of the lowest volume
    Range gravitropism = {0.2, 0.2}; // per metre
    Range phototropism = {0.1, 0.1}; // per metre
    double lengthRatio = 0.6;
    int maxLevel = 3;
    Forces forces;
    Leaves leaves;
    Form form;
    bool operator==(const GrowthParams&) const = default;
};

enum class VolumeKind : uint8_t { Stacked, Independent };

// The generated form: centres (tree-local metres) and diameters (metres, [0, 200]); cb != ct.
struct Frustum {
    Vec3 cb = {0, 0, 0};
    Vec3 ct = {0, 1, 0};
    double wb = 1;
    double wt = 1;
    bool operator==(const Frustum&) const = default;
};

// The drawn form (Kim 2013, Sec. 3.2): end points of the bottom and top diameters on a vertical drawing
// plane (tree-local metres) and the plane's horizontal unit normal (toward the viewer).
struct Lines {
    std::array<Vec3, 2> bottom = {};
    std::array<Vec3, 2> top = {};
    Vec3 planeNormal = {0, 0, 1};
    bool operator==(const Lines&) const = default;
};

// One volume of an explicit tree, in tree-local coordinates (the tree's base is the origin).
struct Volume {
    std::optional<std::string> name;
    VolumeKind kind = VolumeKind::Stacked;
    int parent = -1;                     // index of an earlier volume of the same tree; -1 only for volume 0
    std::variant<Frustum, Lines> shape;  // which form the file used
    std::optional<Vec3> attach;          // independent volumes only (required there), tree-local metres
    GrowthParams params;                 // tropisms fixed (min == max)
    bool operator==(const Volume&) const = default;
};

// Stack level k of a species' trees; every range is drawn per tree (per template with variants).
struct VolumeTemplate {
    Range height = {5, 5};      // metres, (0, 200]
    Range bottomWidth = {4, 4}; // diameter, metres, [0, 200]
    Range topWidth = {2, 2};    // diameter, metres, [0, 200]
    Range tilt = {0, 0};        // degrees from vertical, [0, 60], toward a random azimuth
    GrowthParams params;
    bool operator==(const VolumeTemplate&) const = default;
};

struct Bark {
    Vec3 color = {0.30, 0.24, 0.18}; // linear RGB, each [0, 1]
    bool operator==(const Bark&) const = default;
};

// Where a species' trees may stand, for scatters and paint strokes (scenes/README.md, "Placement rules").
// Ranges are hard limits; softEdge thins the density toward their ends.
struct Placement {
    std::optional<Range> altitude; // ground height, world metres
    std::optional<Range> slope;    // ground slope, degrees [0, 90]
    double moisture = 0;           // [-1, 1]: > 0 prefers wet valleys, < 0 dry ridges (terrain curvature)
    double softEdge = 0;           // [0, 0.5]: fraction of each range's width over which density fades to 0
    double clustering = 0;         // [0, 1]: fraction of darts thrown near trees of the same species
    bool operator==(const Placement&) const = default;
};

struct Species {
    std::string name;                    // [A-Za-z0-9_-]{1,64}, unique in the scene
    int variants = 0;                    // 0: every tree unique; K in [1, 4096]: K shared grown templates
    IntRange stackCount = {1, 1};        // stacked volumes per tree, [1, 16], max <= volumes.size()
    std::vector<VolumeTemplate> volumes; // 1..16; template k gives stack level k
    Bark bark;
    std::optional<Placement> placement;  // none: placed anywhere (scatters as before)
    std::optional<Range> age;            // [0.05, 1] drawn per tree (per template with variants); 1 = as written
    // Set when the scene referenced a preset file: the path as written (relative to the scene file).
    // The fields above then hold the preset's content, and saving writes only this reference.
    std::optional<std::string> preset;
    // The name its random choices are keyed by (its variants' template seeds, its place in a scatter's
    // draw): set by a rename to the old name, so no tree changes. Unset: its name. Unique in the scene.
    std::optional<std::string> seedName;
    std::optional<SpeciesLook> look;     // its bark and leaf as drawn (look.h); none: broadleaf. Never growth
    bool operator==(const Species&) const = default;
};

struct Tree {
    uint32_t id = 0;                    // unique across explicit trees and the scattered trees not excluded
    Vec2 position = {0, 0};             // world [x, z] metres, on the terrain; y comes from the terrain
    std::optional<uint64_t> seed;       // default hash64(scene seed, id)
    std::optional<double> rotation;     // degrees about +Y, [-360, 360]
    std::optional<double> scale;        // uniform instance scale, (0, 100]; default 1 (variants: random)
    std::optional<std::string> species; // a species name; required when volumes is empty
    std::vector<Volume> volumes;        // 0..64; non-empty: this tree's own volumes, overriding the species
    // Format version 2: a tree made by sketching (growth/sketch/, docs/sketch-model.md) instead of from
    // volumes or a species; then volumes is empty and species unset.
    std::optional<sketch::SketchTree> sketch;
    std::optional<double> age;          // [0.05, 1], a species tree only (no volumes, no sketch): its size class
    bool operator==(const Tree&) const = default;
};

struct SpeciesWeight {
    std::string species; // a species name of this scene
    double weight = 1;   // (0, 1e6]
    bool operator==(const SpeciesWeight&) const = default;
};

struct Area {
    Vec2 center = {0, 0}; // world [x, z] metres
    Vec2 size = {100, 100}; // metres, each (0, 100000]
    bool operator==(const Area&) const = default;
};

// Poisson-disk scattered trees with ids firstId .. firstId + count - 1.
struct Scatter {
    int count = 0;                       // [0, 1000000]
    std::optional<uint64_t> seed;        // default hash64(scene seed, 0x5ca77e70 + scatter index)
    uint32_t firstId = 0;
    std::optional<Area> area;            // default: the whole terrain; must lie on the terrain
    double minDistance = 1;              // metres between trunks, (0, 1000]
    std::vector<SpeciesWeight> species;  // non-empty, sorted by name, names unique
    // Ids of this scatter (firstId .. firstId + count - 1) that it does not grow, strictly increasing:
    // deleted trees, or trees an explicit tree of the same id replaces (an edited scattered tree).
    // Placement and species choices are made for them all the same, so no other tree moves.
    std::vector<uint32_t> exclude;
    bool operator==(const Scatter&) const = default;
};

// A brush stroke on the ground (terrain_field.h applies it): along `path`, within `radius` of it.
enum class TerrainEditKind : uint8_t { Raise, Lower, Smooth, Flatten };

struct TerrainEdit {
    TerrainEditKind kind = TerrainEditKind::Raise;
    std::vector<Vec2> path;  // world [x, z] metres, 1 to 1000 points, each within +-1000000
    double radius = 5;       // metres, (0, 1000]
    double strength = 1;     // Raise, Lower: metres, (0, 1000]; Smooth, Flatten: the blend, (0, 1]
    double falloff = 0.5;    // [0, 1]: the outer fraction of the radius over which the effect fades
    bool operator==(const TerrainEdit&) const = default;
};

// A brush stroke (scenes/README.md, "Painting"): its swath is the union of discs of `radius` centred on
// the polyline `path`. Strokes apply in order, after the scatters.
enum class StrokeKind : uint8_t { Paint, Erase, Thin, Reseed };

struct Stroke {
    StrokeKind kind = StrokeKind::Paint;
    std::vector<Vec2> path;              // 1..4096 world [x, z] points on the terrain
    double radius = 10;                  // metres, (0, 1000]
    // Paint only:
    double falloff = 0.5;                // [0, 1]: fraction of the radius over which acceptance fades to the edge
    double density = 100;                // trees per hectare, (0, 10000]
    double minDistance = 4;              // metres, (0, 1000], against every tree already there
    std::vector<SpeciesWeight> species;  // non-empty, sorted by name
    uint32_t firstId = 0;                // dart k gives tree firstId + k (paintDarts() darts)
    std::vector<uint32_t> exclude;       // painted ids not grown (deleted or made explicit), increasing
    // Thin only: the fraction of the trees under it removed.
    double fraction = 0.5;               // (0, 1]
    // Paint, thin, reseed: default hash64(scene seed, 0x9a1a7000 + stroke index).
    std::optional<uint64_t> seed;
    bool operator==(const Stroke&) const = default;
};

struct Terrain {
    Vec2 size = {100, 100};       // metres along x and z, each (0, 100000], centred on the origin
    double height = 0;            // noise amplitude in metres, [0, 1000]; 0 is flat
    double featureSize = 40;      // metres between noise lattice points, (0, 100000]
    std::optional<uint64_t> seed; // default derived from the scene seed (terrainSeed())
    double resolution = 1;        // metres between the edit grid's nodes, [0.1, 1000] (terrain_field.h)
    std::vector<TerrainEdit> edits; // at most 1000, applied in order; none: the noise alone
    bool operator==(const Terrain&) const = default;
};

struct Light {
    Vec3 direction = {0, 1, 0}; // unit vector toward the light (normalized on load)
    bool operator==(const Light&) const = default;
};

struct Camera {
    std::string name;           // non-empty, unique in the scene
    Vec3 position = {0, 1.7, -10}; // world metres
    Vec3 target = {0, 1.7, 0};     // world metres, != position
    double fovY = 50;           // vertical field of view in degrees, (1, 179)
    bool operator==(const Camera&) const = default;
};

struct Scene {
    uint64_t seed = 1;
    int branchBudget = 20000; // per tree, [1, 1000000]
    Light light;
    Terrain terrain;
    std::vector<Camera> cameras;
    std::vector<Species> species;
    std::vector<Tree> trees;
    std::vector<Scatter> scatter;
    std::vector<UnderstoryLayer> understory; // ground cover (understory_layer.h); empty: none
    std::vector<Stroke> paint; // brush strokes, applied in order
    std::optional<double> season; // look.h: [0, 3], 0 spring .. 3 winter; none: summer (1). Never growth
    // How the scene is drawn (weather.h), never how it grows: none means no wind, and the sun along
    // `light` with the fixed gradient sky.
    std::optional<Wind> wind;
    std::optional<Sky> sky;
    bool operator==(const Scene&) const = default;
};

// nullptr when the scene has no species of that name.
const Species* findSpecies(const Scene& scene, std::string_view name);

// The name a species' randomness is keyed by: its seedName, else its name.
std::string_view speciesSeedName(const Species& species);

// A tree's seed: its own, else hash64(scene.seed, id).
uint64_t treeSeed(const Scene& scene, const Tree& tree);

// A scatter's seed: its own, else hash64(scene.seed, 0x5ca77e70 + index).
uint64_t scatterSeed(const Scene& scene, size_t scatterIndex);

// A stroke's seed: its own, else hash64(scene.seed, 0x9a1a7000 + index).
uint64_t strokeSeed(const Scene& scene, size_t strokeIndex);

} // namespace scene
