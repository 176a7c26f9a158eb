// What `sylva render` and `sylva bench render` share: their common options, and a session that grows
// the scene and holds a device, a renderer and an offscreen target.
#pragma once

#include "cli/cli_args.h"
#include "grown/grown_scene.h"

#include "engine/headless.h"
#include "engine/renderer.h"
#include "engine/vk/device.h"

#include <memory>
#include <string>

namespace sylva {

struct RenderSetup {
    std::string scenePath;
    uint32_t width = 1280, height = 720;
    std::string camera;
    std::string device;
    bool validate = false;
    bool shadows = true;
    int forcedLod = -1; // --lod: draw every tree at this level (0 full, 1 reduced, 2 impostor)
    int windShadowHz = 0; // --wind-shadow-hz: shadows follow the wind's sway this often (0: rest pose)
};

// Reads --width, --height, --camera, --device, --validate, --no-shadows, --lod and --wind-shadow-hz;
// false on a bad value.
bool parseRenderSetup(CliArgs& args, RenderSetup& setup);

struct RenderSession {
    GrownScene grown;
    engine::Device device;
    std::unique_ptr<engine::Renderer> renderer;
    std::unique_ptr<engine::OffscreenTarget> target;
    engine::Camera camera;

    ~RenderSession() { close(); }
    // Frees the target, the renderer and the device (idempotent). Leaked objects are reported as
    // validation errors while the device goes, so count them after this.
    void close();
};

// Grows the scene and prepares the device, renderer and target. Returns 0, or the exit code after
// printing the errors.
int openRenderSession(const RenderSetup& setup, RenderSession& session);

} // namespace sylva
