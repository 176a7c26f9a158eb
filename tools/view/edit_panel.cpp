#include "view/edit_panel.h"

#include "grown/volume_edits.h"

#include "growth/scene/growth_param_table.h"
#include "growth/scene/overloaded.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

double distance(const scene::Vec3& a, const scene::Vec3& b)
{
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}


void drawHierarchy(const scene::Tree& tree, int v, EditUiState& ui)
{
    const scene::Volume& vol = tree.volumes[size_t(v)];
    std::string label = "volume " + std::to_string(v) +
                        (vol.name ? " \"" + *vol.name + "\"" : std::string()) +
                        (vol.kind == scene::VolumeKind::Independent ? "  (independent)" : "");
    ImGui::PushID(v);
    if (ImGui::Selectable(label.c_str(), ui.volume == v))
        ui.volume = v;
    ImGui::PopID();
    for (size_t c = 0; c < tree.volumes.size(); ++c)
        if (tree.volumes[c].parent == v && tree.volumes[c].kind == scene::VolumeKind::Stacked) {
            ImGui::Indent();
            drawHierarchy(tree, int(c), ui);
            ImGui::Unindent();
        }
    for (size_t c = 0; c < tree.volumes.size(); ++c)
        if (tree.volumes[c].parent == v && tree.volumes[c].kind == scene::VolumeKind::Independent)
            drawHierarchy(tree, int(c), ui);
}

using scene::Overloaded;

// The volume's growth parameters, one slider per row of the table; each row is its own undo group.
void drawParamSliders(LiveForest& live, uint32_t id, const scene::Volume& vol, EditUiState& ui)
{
    if (!ImGui::CollapsingHeader("growth parameters", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    for (const scene::GrowthParam& row : scene::growthParams()) {
        const std::string label = row.pointer().substr(1) + " (" + std::string(row.unit) + ")";
        scene::SetVolumeParams c{id, ui.volume, vol.params, row.bit()};
        if (paramSlider(row, label.c_str(), c.params))
            applyFromWidget(live, c, ui, label.c_str());
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%.*s", int(row.description.size()), row.description.data());
    }
}

} // namespace

void applyFromWidget(LiveForest& live, const scene::Command& command, EditUiState& ui, const char* group)
{
    unsigned id = ImGui::GetID(group);
    std::string error = live.apply(command, ui.activeWidget == id);
    ui.activeWidget = id;
    ui.status = error.empty() ? ui.status : error;
}

bool paramSlider(const scene::GrowthParam& row, const char* label, scene::GrowthParams& g, bool ranges)
{
    const float lo = float(row.typical.lo), hi = float(row.typical.hi);
    const ImGuiSliderFlags clamp = ImGuiSliderFlags_AlwaysClamp;
    auto real = [&](double& x) {
        float f = float(x);
        bool changed = ImGui::SliderFloat(label, &f, lo, hi, "%.3g", clamp);
        x = changed ? double(f) : x;
        return changed;
    };
    return std::visit(Overloaded{
                          [&](double* x) { return real(*x); },
                          [&](int* x) { return ImGui::SliderInt(label, x, int(lo), int(hi), "%d", clamp); },
                          [&](scene::Range* x) {
                              if (ranges) { // a template's range, drawn per tree
                                  float v[2] = {float(x->min), float(x->max)};
                                  bool changed = ImGui::SliderFloat2(label, v, lo, hi, "%.3g", clamp);
                                  *x = changed ? scene::Range{v[0], std::max(v[0], v[1])} : *x;
                                  return changed;
                              }
                              bool changed = real(x->min); // a volume's value is fixed: min == max
                              x->max = x->min;
                              return changed;
                          },
                          [&](scene::IntRange* x) {
                              int v[2] = {x->min, x->max};
                              bool changed = ImGui::SliderInt2(label, v, int(lo), int(hi), "%d", clamp);
                              *x = {v[0], std::max(v[0], v[1])};
                              return changed;
                          },
                          [&](scene::Vec3* x) {
                              float v[3] = {float((*x)[0]), float((*x)[1]), float((*x)[2])};
                              bool changed = ImGui::ColorEdit3(label, v);
                              *x = changed ? scene::Vec3{v[0], v[1], v[2]} : *x;
                              return changed;
                          },
                      },
                      row.member(g));
}

void drawEditPanel(LiveForest& live, const GrownScene& grown, size_t treeIndex, EditUiState& ui)
{
    const uint32_t id = grown.trees[treeIndex].id;
    std::optional<scene::Tree> tree = documentTree(live.document(), id);
    if (!tree || tree->volumes.empty())
        return;
    ui.volume = std::clamp(ui.volume, 0, int(tree->volumes.size()) - 1);

    ImGui::SetNextWindowPos(ImVec2(10, 260), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Edit tree");
    ImGui::Text("tree %u: %zu volumes%s", id, tree->volumes.size(), live.pending() ? "  (regrowing...)" : "");
    // The hierarchy (Algorithm 2, right): a stacked volume under the one it sits on, an independent
    // volume beside the stack it grows from.
    drawHierarchy(*tree, 0, ui);
    ImGui::Separator();

    const scene::Volume& vol = tree->volumes[size_t(ui.volume)];
    scene::Frustum f = frustumOf(vol);
    float wb = float(f.wb), wt = float(f.wt);
    float height = float(distance(f.ct, f.cb));
    // Tilt: the axis's lean from vertical (degrees) and its azimuth about +Y.
    double dx = f.ct[0] - f.cb[0], dy = f.ct[1] - f.cb[1], dz = f.ct[2] - f.cb[2];
    float tilt = float(std::atan2(std::sqrt(dx * dx + dz * dz), dy) * 180.0 / 3.14159265358979);
    float azimuth = float(std::atan2(dz, dx) * 180.0 / 3.14159265358979);
    bool changed = ImGui::SliderFloat("bottom width (m)", &wb, 0.1f, 30.0f, "%.2f");
    changed |= ImGui::SliderFloat("top width (m)", &wt, 0.0f, 30.0f, "%.2f");
    changed |= ImGui::SliderFloat("height (m)", &height, 0.5f, 40.0f, "%.2f");
    changed |= ImGui::SliderFloat("tilt (deg)", &tilt, 0.0f, 80.0f, "%.1f");
    changed |= ImGui::SliderFloat("tilt azimuth (deg)", &azimuth, -180.0f, 180.0f, "%.0f");
    if (changed) {
        const double t = double(tilt) * 3.14159265358979 / 180.0, a = double(azimuth) * 3.14159265358979 / 180.0;
        const double h = double(height);
        scene::Vec3 ct = {f.cb[0] + h * std::sin(t) * std::cos(a), f.cb[1] + h * std::cos(t),
                          f.cb[2] + h * std::sin(t) * std::sin(a)};
        applyFromWidget(live, reshapeVolume(id, ui.volume, vol, wb, wt, ct), ui, "shape");
    }

    drawParamSliders(live, id, vol, ui);
    if (!ImGui::IsAnyItemActive())
        ui.activeWidget = 0;

    // The paper's tools (also V and B): draw a volume as two lines.
    if (ImGui::Button("draw stacked volume (V)"))
        ui.toolRequest = 1;
    ImGui::SameLine();
    if (ImGui::Button("draw independent branch (B)"))
        ui.toolRequest = 2;
    if (ImGui::Button("add stacked")) {
        ui.status = live.apply(addStackedVolume(id, *tree, stackTop(*tree)));
        ui.activeWidget = 0;
    }
    ImGui::SameLine();
    if (ImGui::Button("add independent")) {
        ui.status = live.apply(addIndependentVolume(id, *tree, ui.volume));
        ui.activeWidget = 0;
    }
    ImGui::SameLine();
    if (ImGui::Button("delete") && ui.volume > 0) {
        ui.status = live.apply(scene::DeleteVolume{id, ui.volume});
        ui.volume = 0;
        ui.activeWidget = 0;
    }
    ImGui::BeginDisabled(!live.canUndo());
    if (ImGui::Button("undo (Ctrl+Z)"))
        ui.status = live.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!live.canRedo());
    if (ImGui::Button("redo (Ctrl+Y)"))
        ui.status = live.redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("save (Ctrl+S)"))
        ui.saveRequest = true; // the window saves, as Ctrl+S does (its autosave and command log follow)
    ImGui::TextDisabled("[ ] top width, , . bottom width, Tab next volume");
    if (!ui.status.empty())
        ImGui::TextWrapped("%s", ui.status.c_str());
    ImGui::End();
}

bool applyKeyEdit(LiveForest& live, const GrownScene& grown, size_t treeIndex, int key, EditUiState& ui)
{
    const uint32_t id = grown.trees[treeIndex].id;
    std::optional<scene::Tree> tree = documentTree(live.document(), id);
    if (!tree || tree->volumes.empty())
        return false;
    if (key == GLFW_KEY_TAB) {
        ui.volume = (ui.volume + 1) % int(tree->volumes.size());
        return false;
    }
    ui.volume = std::clamp(ui.volume, 0, int(tree->volumes.size()) - 1);
    const scene::Volume& vol = tree->volumes[size_t(ui.volume)];
    scene::Frustum f = frustumOf(vol);
    double wb = f.wb, wt = f.wt;
    switch (key) {
    case GLFW_KEY_RIGHT_BRACKET: wt *= 1.1; break;
    case GLFW_KEY_LEFT_BRACKET: wt /= 1.1; break;
    case GLFW_KEY_PERIOD: wb *= 1.1; break;
    case GLFW_KEY_COMMA: wb /= 1.1; break;
    default: return false;
    }
    std::string error = live.apply(reshapeVolume(id, ui.volume, vol, wb, wt, f.ct));
    ui.status = error;
    ui.activeWidget = 0;
    return error.empty();
}

} // namespace sylva
