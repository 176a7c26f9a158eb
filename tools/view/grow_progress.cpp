#include "view/grow_progress.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <thread>

namespace sylva {

namespace {

void drawProgress(engine::Window& window, size_t done, size_t total)
{
    ImGui::SetNextWindowPos(ImVec2(float(window.width()) * 0.5f - 160.0f, float(window.height()) * 0.5f - 30.0f));
    ImGui::SetNextWindowSize(ImVec2(320, 0));
    ImGui::Begin("Growing the forest", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::ProgressBar(float(done) / float(std::max<size_t>(total, 1)));
    ImGui::Text("%zu of %zu trees", done, total);
    ImGui::End();
}

} // namespace

bool growWithProgress(engine::Window& window, engine::Renderer& renderer, const std::string& path, GrownScene& grown,
                      std::vector<std::string>& errors)
{
    std::atomic<size_t> done{0}, total{1};
    std::atomic<bool> finished{false};
    bool ok = false;
    std::thread grower([&] {
        GrowSceneOptions options;
        options.progress = false;
        options.onProgress = [&](size_t d, size_t t) {
            done = d;
            total = t;
        };
        ok = growScene(path, options, grown, errors);
        finished = true;
    });
    const engine::Camera empty{};
    while (!finished && !window.shouldClose()) {
        engine::Window::Frame frame;
        if (!window.beginFrame(frame)) {
            glfwWaitEventsTimeout(0.05);
            continue;
        }
        window.beginUi();
        drawProgress(window, done, total);
        renderer.record(frame.cmd, frame.target, empty, frame.slot);
        window.endFrame(frame, true);
    }
    grower.join();
    return ok;
}

} // namespace sylva
