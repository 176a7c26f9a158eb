#include "sky_model.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Radiance per kcd/m^2 of the model's luminance: the zenith at a sun 58 degrees high in a sky of
// turbidity 3 about as bright as the gradient sky's zenith (luminance 0.46).
constexpr float kExposure = 0.046f;

// The sun's zenith angle the model is evaluated at: it is fitted to the sun above the horizon, so
// twilight uses the sun just below it, dimmed (nightFade).
float modelZenithAngle(glm::vec3 sun) { return std::min(std::acos(std::clamp(sun.y, -1.0f, 1.0f)), 1.62f); }

float smoothstep(float a, float b, float x)
{
    float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

// Light left after dusk: the sky fades to a faint night as the sun sinks 12 degrees below the horizon.
float nightFade(glm::vec3 sun) { return 0.02f + 0.98f * smoothstep(-0.2f, 0.02f, sun.y); }

// The zenith's luminance (kcd/m^2), Preetham's fit.
float zenithLuminance(float theta, float t)
{
    float chi = (4.0f / 9.0f - t / 120.0f) * (float(kPi) - 2 * theta);
    return std::max((4.0453f * t - 4.9710f) * std::tan(chi) - 0.2155f * t + 2.4192f, 0.05f);
}

// A partial adaptation of the eye: a low sun's dimmer sky and light are brightened, up to 2.5 times.
float exposure(float theta, float t)
{
    return kExposure * std::clamp(std::sqrt(10.0f / zenithLuminance(theta, t)), 1.0f, 2.5f);
}

float chromaticity(const float (&m)[3][4], float theta, float t)
{
    float th[4] = {theta * theta * theta, theta * theta, theta, 1};
    float row[3];
    for (int i = 0; i < 3; ++i)
        row[i] = m[i][0] * th[0] + m[i][1] * th[1] + m[i][2] * th[2] + m[i][3] * th[3];
    return t * t * row[0] + t * row[1] + row[2];
}

glm::vec3 perez(const glm::vec4 (&c)[5], float cosTheta, float gamma, float cosGamma)
{
    glm::vec3 a(c[0]), b(c[1]), cc(c[2]), d(c[3]), e(c[4]);
    return (1.0f + a * glm::exp(b / cosTheta)) * (1.0f + cc * glm::exp(d * gamma) + e * cosGamma * cosGamma);
}

} // namespace

glm::vec3 sunDirectionAt(double hours, double latitude, double dayOfYear)
{
    const double declination = -23.44 * kPi / 180 * std::cos(2 * kPi / 365 * (dayOfYear + 10));
    const double hourAngle = (hours - 12) * kPi / 12;
    const double phi = latitude * kPi / 180;
    const double east = -std::cos(declination) * std::sin(hourAngle);
    const double north = std::sin(declination) * std::cos(phi) - std::cos(declination) * std::sin(phi) * std::cos(hourAngle);
    const double up = std::sin(declination) * std::sin(phi) + std::cos(declination) * std::cos(phi) * std::cos(hourAngle);
    return glm::normalize(glm::vec3(float(east), float(up), float(-north)));
}

PerezSky perezSky(glm::vec3 sun, float t)
{
    // Preetham 1999, appendix: the distribution coefficients, linear in the turbidity.
    static const float kCoeff[5][3][2] = {
        {{0.1787f, -1.4630f}, {-0.0193f, -0.2592f}, {-0.0167f, -0.2608f}},
        {{-0.3554f, 0.4275f}, {-0.0665f, 0.0008f}, {-0.0950f, 0.0092f}},
        {{-0.0227f, 5.3251f}, {-0.0004f, 0.2125f}, {-0.0079f, 0.2102f}},
        {{0.1206f, -2.5771f}, {-0.0641f, -0.8989f}, {-0.0441f, -1.6537f}},
        {{-0.0670f, 0.3703f}, {-0.0033f, 0.0452f}, {-0.0109f, 0.0529f}},
    };
    static const float kZenithX[3][4] = {{0.00166f, -0.00375f, 0.00209f, 0},
                                         {-0.02903f, 0.06377f, -0.03202f, 0.00394f},
                                         {0.11693f, -0.21196f, 0.06052f, 0.25886f}};
    static const float kZenithY[3][4] = {{0.00275f, -0.00610f, 0.00317f, 0},
                                         {-0.04214f, 0.08970f, -0.04153f, 0.00516f},
                                         {0.15346f, -0.26756f, 0.06670f, 0.26688f}};
    PerezSky s;
    for (int k = 0; k < 5; ++k)
        s.perez[k] = glm::vec4(kCoeff[k][0][0] * t + kCoeff[k][0][1], kCoeff[k][1][0] * t + kCoeff[k][1][1],
                               kCoeff[k][2][0] * t + kCoeff[k][2][1], 0);
    s.perez[0].w = 1; // the model is on
    const float theta = modelZenithAngle(sun);
    glm::vec3 zenith(zenithLuminance(theta, t) * exposure(theta, t) * nightFade(sun), chromaticity(kZenithX, theta, t),
                     chromaticity(kZenithY, theta, t));
    glm::vec3 f0 = perez(s.perez, 1.0f, theta, std::cos(theta));
    s.zenithYxy = glm::vec4(zenith / f0, 0);
    return s;
}

glm::vec3 perezRadiance(const PerezSky& s, glm::vec3 sun, glm::vec3 dir)
{
    float cosTheta = std::max(dir.y, 0.03f);
    float cosGamma = std::clamp(glm::dot(dir, sun), -1.0f, 1.0f);
    glm::vec3 yxy = glm::vec3(s.zenithYxy) * perez(s.perez, cosTheta, std::acos(cosGamma), cosGamma);
    float y = std::max(yxy.x, 0.0f);
    float x = yxy.y / yxy.z * y, z = (1 - yxy.y - yxy.z) / yxy.z * y;
    // Linear sRGB, white-balanced for the model's illuminant C white (as sky_model.glsl).
    glm::vec3 rgb(3.0775f * x - 1.4598f * y - 0.4735f * z, -0.9948f * x + 1.9259f * y + 0.0426f * z,
                  0.0506f * x - 0.1855f * y + 0.9609f * z);
    return glm::max(rgb, glm::vec3(0));
}

glm::vec3 sunRadiance(glm::vec3 sun, float t)
{
    // Optical depths at the zenith for red, green and blue (680, 550, 440 nm): Rayleigh's
    // 0.008735 lambda^-4.08 and the haze's Angstrom beta lambda^-1.3, beta from the turbidity (Preetham).
    const glm::vec3 rayleigh(0.0422f, 0.100f, 0.249f);
    const glm::vec3 angstrom(1.651f, 2.176f, 2.907f);
    const float beta = 0.04608f * t - 0.04586f;
    // Kasten and Young's air mass; the sun's disc sets over a degree below the horizon.
    const float elevation = float(std::asin(std::clamp(double(sun.y), -1.0, 1.0)) * 180 / kPi);
    const float e = std::max(elevation, 0.0f);
    const float mass = 1.0f / (std::sin(e * float(kPi) / 180) + 0.50572f * std::pow(e + 6.07995f, -1.6364f));
    const glm::vec3 transmittance = glm::exp(-mass * (rayleigh + beta * angstrom));
    // Outside the atmosphere: what gives the gradient sky's sun (2.1, 1.95, 1.75) 58 degrees high.
    const glm::vec3 base(2.64f, 2.78f, 3.22f);
    const float theta = modelZenithAngle(sun);
    return base * transmittance * (exposure(theta, t) / kExposure) * smoothstep(-1.0f, 0.5f, elevation);
}

void applySkyModel(Lighting& l, glm::vec3 sun, float turbidity)
{
    sun = glm::normalize(sun);
    const PerezSky s = perezSky(sun, turbidity);
    l.sunDirection = sun;
    l.sunColor = sunRadiance(sun, turbidity);
    l.skyZenith = perezRadiance(s, sun, glm::vec3(0, 1, 0));
    // The horizon's mean over four azimuths, a little above it (the fog's colour all round).
    glm::vec3 h(0);
    glm::vec2 toSun = glm::length(glm::vec2(sun.x, sun.z)) > 1e-4f ? glm::normalize(glm::vec2(sun.x, sun.z)) : glm::vec2(1, 0);
    for (int k = 0; k < 4; ++k) {
        float a = float(k) * float(kPi) / 2;
        glm::vec2 d(toSun.x * std::cos(a) - toSun.y * std::sin(a), toSun.x * std::sin(a) + toSun.y * std::cos(a));
        h += perezRadiance(s, sun, glm::normalize(glm::vec3(d.x, 0.05f, d.y)));
    }
    l.skyHorizon = h * 0.25f;
    l.skyModel = true;
    l.turbidity = turbidity;
}

} // namespace engine
