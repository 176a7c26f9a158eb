// The understory's document fields (scenes/README.md, "Understory"): layers of ground cover, grass or
// shrubs, each grown as tufts wherever its density rules and its painted strokes say. Plain values with
// the loader's bounds; placement is understory.h's.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace scene {

enum class CoverKind : uint8_t { Grass, Shrub };

// A brush stroke over a layer: within `radius` of its path it raises the layer's cover toward 1
// ("add") or lowers it toward 0 ("remove"), fully inside radius * (1 - falloff), fading to nothing at
// the radius. Strokes apply in order.
struct CoverStroke {
    bool remove = false;
    std::vector<std::array<double, 2>> path; // world [x, z] metres, 1..kMaxStrokePoints points
    double radius = 5;                       // metres, (0, 10000]
    double falloff = 0.5;                    // [0, 1]
    bool operator==(const CoverStroke&) const = default;
};

struct UnderstoryLayer {
    std::string name;              // [A-Za-z0-9_-]{1,64}, unique among the layers
    CoverKind kind = CoverKind::Grass;
    double density = 4;            // tufts per square metre where the layer grows fully, (0, 100]
    std::array<double, 2> height = {0.25, 0.45}; // a tuft's height, metres: [min, max], 0 < min <= max <= 10
    double width = 0.3;            // a tuft's diameter, metres, (0, 10]
    std::array<double, 3> color = {0.16, 0.33, 0.07}; // linear RGB, each [0, 1]
    double colorJitter = 0.15;     // relative brightness, [0, 1]
    double cover = 1;              // the fraction of full density before strokes, [0, 1]
    double maxSlope = 35;          // degrees, [0, 90]: none on steeper ground (thinning over the last 5)
    double shade = 0.7;            // [0, 1]: how much a dense canopy overhead thins the layer
    double patchSize = 12;         // metres between patch-noise lattice points, [0, 10000]; 0: no patches
    double patchCover = 0.6;       // about this fraction of the ground lies in patches, (0, 1]
    std::optional<uint64_t> seed;  // default understorySeed(): from the scene seed and the name
    std::vector<CoverStroke> strokes; // 0..kMaxStrokes
    bool operator==(const UnderstoryLayer&) const = default;
};

inline constexpr size_t kMaxUnderstoryLayers = 64;
inline constexpr size_t kMaxStrokes = 4096;
inline constexpr size_t kMaxStrokePoints = 4096;
// Every layer's density times the terrain's area, summed: what placement can produce at most.
inline constexpr double kMaxTufts = 1000000;

} // namespace scene
