// Time of day and the physically based sky (docs/renderer.md, "Time of day and sky"): the sun's
// direction from the time, the latitude and the day of the year; the Preetham 1999 sky's coefficients
// for shaders/sky_model.glsl; and the sun's colour through the atmosphere from its elevation.
// World axes: +y up, +x east, -z north.
#pragma once

#include "render_types.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace engine {

// Unit vector toward the sun at local solar time `hours` (12: the sun at its highest), `latitude`
// degrees (north positive), on day `dayOfYear` (1 = January 1st; the declination's cosine fit).
glm::vec3 sunDirectionAt(double hours, double latitude, double dayOfYear);

// What sky_model.glsl reads (FrameUniforms::skyPerez, skyZenithYxy): the Perez coefficients A..E for
// (Y, x, y), and the zenith's (Y, x, y) over F(0, theta_sun) with Y times the exposure.
struct PerezSky {
    glm::vec4 perez[5];
    glm::vec4 zenithYxy;
};
PerezSky perezSky(glm::vec3 sun, float turbidity);

// The model's linear radiance toward `dir` (unit), as the shader computes it.
glm::vec3 perezRadiance(const PerezSky& sky, glm::vec3 sun, glm::vec3 dir);

// The sun's radiance after the atmosphere at its elevation (air mass, Rayleigh and aerosol optical
// depths), dimmed to nothing just below the horizon, with the same exposure as the sky.
glm::vec3 sunRadiance(glm::vec3 sun, float turbidity);

// Lighting for the sky model: `sun` (toward the sun), its colour, and the gradient's horizon and
// zenith (which colour the fog and the ambient light) taken from the model; skyModel on.
void applySkyModel(Lighting& lighting, glm::vec3 sun, float turbidity);

} // namespace engine
