#include "view/scene_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace sylva {

void drawScenePanel(const ScenePanel& panel)
{
    const GrownScene& grown = panel.grown;
    const FlyCamera& camera = panel.camera;
    const std::optional<uint32_t> selected = panel.selected;
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Sylva");
    ImGui::Text("%s", grown.path.c_str());
    ImGui::Text("device: %s", panel.device.name.c_str());
    ImGui::Text("frame: %.2f ms (%.1f fps)", panel.frameMs, panel.frameMs > 0 ? 1000.0 / panel.frameMs : 0.0);
    ImGui::Text("trees: %zu (%zu distinct meshes), grown in %.3f s", grown.trees.size(), grown.results.size(),
                grown.growSeconds);
    ImGui::Text("triangles: %llu, draw calls: %u", (unsigned long long)panel.stats.triangles,
                panel.stats.drawCalls);
    const engine::Camera& c = camera.camera();
    ImGui::Text("camera: (%.1f, %.1f, %.1f), speed %.1f m/s", c.position.x, c.position.y, c.position.z, camera.speed());
    if (panel.showHelp)
        ImGui::Checkbox("keys (F1)", panel.showHelp);
    if (panel.showReference) {
        ImGui::SameLine();
        ImGui::Checkbox("reference photo (R)", panel.showReference);
    }
    if (panel.toolRequest && ImGui::Button("sketch tool (K)"))
        *panel.toolRequest = 3;
    if (panel.setSeason) {
        // 0 spring, 1 summer, 2 autumn, 3 winter (scenes/README.md, "Looks and seasons"); one drag, one edit.
        static const char* const kNames[] = {"spring", "summer", "autumn", "winter"};
        float season = float(grown.scene.season.value_or(scene::kSummer));
        const char* name = kNames[std::clamp(int(std::lround(season)), 0, 3)];
        if (ImGui::SliderFloat("season", &season, float(scene::kSeasonMin), float(scene::kSeasonMax), name))
            panel.setSeason(double(season));
    }
    ImGui::Separator();
    if (!selected) {
        ImGui::TextDisabled("click a tree to select it");
    } else {
        const scene::ExpandedTree& t = grown.trees[*selected];
        growth::TreeStats s = growth::statsOf(grown.results[grown.resultOfTree[*selected]]);
        ImGui::Text("tree %u (%s)", t.id, t.species.empty() ? "hand-made" : t.species.c_str());
        ImGui::Text("%zu branches, %zu leaves, %zu triangles", s.branches, s.leaves, s.triangles);
        for (size_t v = 0; v < t.spec.volumes.size(); ++v) {
            const growth::Volume& vol = t.spec.volumes[v];
            ImGui::PushID(int(v));
            if (ImGui::TreeNodeEx("volume", ImGuiTreeNodeFlags_DefaultOpen, "volume %zu: %s%s", v,
                                  vol.kind == growth::VolumeKind::Stacked ? "stacked" : "independent",
                                  vol.parent >= 0 ? (" on " + std::to_string(vol.parent)).c_str() : "")) {
                ImGui::Text("bottom (%.2f, %.2f, %.2f) width %.2f m", vol.cb.x, vol.cb.y, vol.cb.z, vol.wb);
                ImGui::Text("top    (%.2f, %.2f, %.2f) width %.2f m", vol.ct.x, vol.ct.y, vol.ct.z, vol.wt);
                ImGui::Text("height %.2f m, buds %d-%d / %d-%d", vol.height, vol.params.firstBuds.min,
                            vol.params.firstBuds.max, vol.params.secondBuds.min, vol.params.secondBuds.max);
                ImGui::Text("gravitropism %.2f, phototropism %.2f", vol.params.gravitropism, vol.params.phototropism);
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
    }
    ImGui::End();
}

} // namespace sylva
