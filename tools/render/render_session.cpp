#include "render/render_session.h"

#include "grown/render_scene.h"

#include <cstdio>

namespace sylva {

bool parseRenderSetup(CliArgs& args, RenderSetup& setup)
{
    setup.width = uint32_t(args.integer("width", 1280, 16, 16384));
    setup.height = uint32_t(args.integer("height", 720, 16, 16384));
    setup.camera = args.value("camera").value_or("");
    setup.device = args.value("device").value_or("");
    setup.validate = args.flag("validate");
    setup.shadows = !args.flag("no-shadows");
    setup.forcedLod = int(args.integer("lod", -1, 0, 2));
    setup.windShadowHz = int(args.integer("wind-shadow-hz", 0, 0, 240));
    return args.ok();
}

void RenderSession::close()
{
    target.reset();
    renderer.reset();
    if (device.device)
        engine::destroyDevice(device);
    device = {};
}

int openRenderSession(const RenderSetup& setup, RenderSession& s)
{
    std::vector<std::string> errors;
    if (!growScene(setup.scenePath, {}, s.grown, errors)) {
        for (const std::string& e : errors)
            std::fprintf(stderr, "%s\n", e.c_str());
        return 2;
    }
    std::optional<engine::Camera> camera = sceneCamera(s.grown, setup.camera);
    if (!camera) {
        std::fprintf(stderr, "%s: no camera named '%s'\n", setup.scenePath.c_str(), setup.camera.c_str());
        return 2;
    }
    s.camera = *camera;
    engine::DeviceOptions deviceOptions;
    deviceOptions.validation = setup.validate;
    deviceOptions.choice = setup.device;
    s.device = engine::createDevice(deviceOptions);
    std::fprintf(stderr, "device: %s (%s)\n", s.device.name.c_str(), s.device.driver.c_str());
    engine::RendererOptions rendererOptions;
    rendererOptions.framesInFlight = 1;
    rendererOptions.windShadowHz = float(setup.windShadowHz);
    s.renderer = std::make_unique<engine::Renderer>(s.device, rendererOptions);
    uploadScene(s.grown, *s.renderer);
    engine::Lighting lighting = sceneLighting(s.grown);
    lighting.shadows = setup.shadows;
    s.renderer->setLighting(lighting);
    s.renderer->forceLod(setup.forcedLod);
    s.target = std::make_unique<engine::OffscreenTarget>(s.device, setup.width, setup.height);
    return 0;
}

} // namespace sylva
