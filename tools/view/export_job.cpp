#include "view/export_job.h"

#include "export/gltf_export.h"

#include <imgui.h>

#include <algorithm>

namespace sylva {

ExportJob::~ExportJob()
{
    if (thread_.joinable())
        thread_.join();
}

void ExportJob::start(LiveForest& live, const GrownScene& grown, const std::string& path)
{
    if (thread_.joinable())
        return;
    live.setFrozen(true);
    path_ = path;
    done_ = 0;
    total_ = 1;
    finished_ = false;
    thread_ = std::thread([this, &grown] {
        // Refused before the scene is built into a file (minutes for a large forest).
        if (std::string problem = scene::destinationProblem(path_); !problem.empty()) {
            ok_ = false;
            message_ = "export failed: " + problem;
            finished_ = true;
            return;
        }
        ExportInput input = makeExportInput(grown, nullptr);
        ExportOptions options;
        options.format = path_.ends_with(".gltf") ? GltfFormat::Text : GltfFormat::Binary;
        options.progress = [this](size_t done, size_t total) {
            done_ = done;
            total_ = total;
        };
        ExportResult r = buildGltf(input, options);
        scene::WriteResult written = r.ok ? writeExportFile(path_, r.bytes) : scene::WriteResult{false, r.error};
        ok_ = written.ok;
        message_ = written.ok ? "exported " + path_ : "export failed: " + written.error;
        finished_ = true;
    });
}

std::optional<std::string> ExportJob::poll(LiveForest& live)
{
    if (!thread_.joinable() || !finished_)
        return std::nullopt;
    thread_.join();
    live.setFrozen(false);
    if (ok_)
        exported_ = path_;
    return message_;
}

void ExportJob::drawProgress() const
{
    if (!thread_.joinable())
        return;
    ImGui::SetNextWindowPos(ImVec2(400, 10), ImGuiCond_FirstUseEver);
    ImGui::Begin("Export");
    ImGui::Text("%s", path_.c_str());
    ImGui::ProgressBar(float(done_) / float(std::max<size_t>(total_, 1)));
    ImGui::End();
}

} // namespace sylva
