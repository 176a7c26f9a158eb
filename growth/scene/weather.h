// The scene's wind and sky (scenes/README.md, "Wind" and "Sky"): how the forest moves and is lit when
// drawn. Neither changes growth: trees grow toward `light` whatever the time of day, and the wind
// bends drawn vertices only, so tree hashes never depend on them.
#pragma once

namespace scene {

struct Wind {
    double strength = 1;     // [0, 3]: 0 still, 1 a fresh breeze, 3 a gale; 0 draws exactly as no wind
    double direction = 0;    // degrees [0, 360): where it blows toward, 0 = +z, 90 = +x
    double gusts = 0.5;      // [0, 1]: how much of the strength comes and goes in gusts
    double gustSpeed = 6;    // (0, 50] m/s: how fast gusts travel across the forest, downwind
    double gustLength = 40;  // [1, 1000] m: the distance between gust fronts
    bool operator==(const Wind&) const = default;
};

struct Sky {
    double timeOfDay = 10;   // hours [0, 24] of local solar time (12 = the sun at its highest)
    double latitude = 45;    // degrees [-90, 90], north positive; -z is north, +x east
    double dayOfYear = 172;  // [1, 366]: the sun's declination (172: the June solstice)
    double turbidity = 3;    // [1.7, 10]: haze of the Preetham sky model (2 clear, 10 hazy)
    bool operator==(const Sky&) const = default;
};

} // namespace scene
