// The window's main panel: the scene, the device, frame statistics, the camera, the selected tree and
// its volumes, and switches for the panels that stay closed until asked for.
#pragma once

#include "view/camera.h"

#include "grown/grown_scene.h"

#include "engine/renderer.h"
#include "engine/vk/device.h"

#include <functional>
#include <optional>

namespace sylva {

struct ScenePanel {
    const GrownScene& grown;
    const engine::Device& device;
    const engine::FrameStats& stats;
    double frameMs = 0;
    const FlyCamera& camera;
    std::optional<uint32_t> selected;
    bool* showHelp = nullptr;      // the key help overlay (F1)
    bool* showReference = nullptr; // the reference photo panel (R)
    int* toolRequest = nullptr;    // set to 3 by the sketch tool's button (EditUiState::toolRequest)
    std::function<void(double)> setSeason; // applies a setSeason edit from the season slider
};

void drawScenePanel(const ScenePanel& panel);

} // namespace sylva
