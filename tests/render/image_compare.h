// Golden-image comparison for render tests (filament's renderdiff, Vulkan-Samples' system tests): a
// per-test tolerance, the actual and a diff image written on failure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sylva::testing {

struct RgbaImage {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels; // RGBA8, rows top to bottom
};

struct Tolerance {
    int maxChannelDelta = 0;       // a pixel differs when any channel differs by more than this
    double maxDifferentFraction = 0; // the images match when at most this fraction of pixels differ
};

struct Comparison {
    bool match = false;
    double differentFraction = 1;
    int maxDelta = 255;
    std::string message;
};

bool readPng(const std::string& path, RgbaImage& out);
bool writePng(const std::string& path, const RgbaImage& image);
Comparison compareImages(const RgbaImage& actual, const RgbaImage& golden, const Tolerance& tolerance);
// Black where equal, red scaled by the largest channel difference elsewhere.
RgbaImage diffImage(const RgbaImage& actual, const RgbaImage& golden);

} // namespace sylva::testing
