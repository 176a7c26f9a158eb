#include "view/ecosystem_tool.h"

#include "view/edit_panel.h"
#include "view/ground_pick.h"

#include "growth/rng.h"
#include "growth/scene/paint.h"
#include "growth/scene/terrain.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace sylva {
namespace {

struct ModeInfo {
    EcoMode mode;
    const char* name;
    const char* prompt;
};

// Every mode once: the panel's buttons, the prompt, and which command a stroke becomes.
constexpr ModeInfo kModes[] = {
    {EcoMode::Place, "place", "click the ground to add a tree; drag a tree to move it"},
    {EcoMode::Paint, "paint", "drag on the ground to paint trees of the species mix"},
    {EcoMode::Erase, "erase", "drag to erase scattered and painted trees"},
    {EcoMode::Thin, "thin", "drag to remove a fraction of the trees"},
    {EcoMode::Reseed, "reseed", "drag to give the trees under the brush new seeds"},
    {EcoMode::Raise, "raise", "drag to raise the ground"},
    {EcoMode::Lower, "lower", "drag to lower the ground"},
    {EcoMode::Smooth, "smooth", "drag to smooth the ground"},
    {EcoMode::Flatten, "flatten", "drag to flatten the ground to the stroke's start"},
};

const ModeInfo& info(EcoMode mode) { return kModes[int(mode)]; }

bool terrainMode(EcoMode m) { return m >= EcoMode::Raise; }

double distance(const scene::Vec2& a, const scene::Vec2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

glm::vec3 onGround(const scene::Scene& doc, const scene::Vec2& p, float lift = 0.15f)
{
    const float x = float(p[0]), z = float(p[1]);
    return {x, scene::terrainHeight(doc, x, z) + lift, z};
}

// A circle of `radius` on the ground around `centre`.
void appendRing(const scene::Scene& doc, const scene::Vec2& centre, double radius, uint32_t color,
                std::vector<engine::LineVertex>& out)
{
    constexpr int kSegments = 48;
    for (int i = 0; i < kSegments; ++i) {
        auto at = [&](int k) {
            const double a = 2 * M_PI * k / kSegments;
            return onGround(doc, {centre[0] + radius * std::cos(a), centre[1] + radius * std::sin(a)});
        };
        out.push_back({at(i), color});
        out.push_back({at(i + 1), color});
    }
}

scene::Command strokeCommand(const BrushSettings& s, const scene::Scene& doc, std::vector<scene::Vec2> path)
{
    if (terrainMode(s.mode)) {
        scene::TerrainEdit e;
        e.kind = scene::TerrainEditKind(int(s.mode) - int(EcoMode::Raise));
        e.path = std::move(path);
        e.radius = s.radius;
        e.strength = s.mode == EcoMode::Raise || s.mode == EcoMode::Lower ? s.strength : std::min(1.0, s.strength);
        e.falloff = s.falloff;
        return scene::TerrainStroke{e};
    }
    scene::Stroke st;
    st.kind = scene::StrokeKind(int(s.mode) - int(EcoMode::Paint));
    st.path = std::move(path);
    st.radius = s.radius;
    st.falloff = s.falloff;
    st.density = s.density;
    st.minDistance = s.minDistance;
    st.fraction = s.fraction;
    st.species = s.mix.empty() ? std::vector<scene::SpeciesWeight>{{s.species, 1}} : s.mix;
    std::sort(st.species.begin(), st.species.end(),
              [](const scene::SpeciesWeight& a, const scene::SpeciesWeight& b) { return a.species < b.species; });
    st.firstId = scene::nextFreeId(doc);
    // The seed is written out (not derived from the stroke's index), so the stroke keeps its trees
    // whatever strokes are undone before it.
    st.seed = growth::hash64(doc.seed ^ 0x9a1a7000, st.firstId);
    return scene::BrushStroke{st};
}

} // namespace

const char* EcosystemTool::prompt() const { return info(settings_.mode).prompt; }

void EcosystemTool::reset()
{
    path_.clear();
    moving_.reset();
    moved_ = false;
}

void EcosystemTool::pointer(const PointerEvent& event, ToolContext& context)
{
    hover_ = pickGround(context.live.document(), event.ray);
    if (event.leftPressed)
        press(event, context);
    else if (event.leftDown)
        drag(event, context);
    if (event.leftReleased)
        release(context);
}

void EcosystemTool::press(const PointerEvent& event, ToolContext& context)
{
    path_.clear();
    if (settings_.mode != EcoMode::Place) {
        if (hover_)
            path_.push_back(*hover_);
        return;
    }
    if (std::optional<uint32_t> hit = pickTree(context.grown, event.ray)) {
        context.selected = *hit;
        moving_ = context.grown.trees[*hit].id;
        moved_ = false;
        return;
    }
    if (!hover_ || settings_.species.empty())
        return;
    scene::Tree tree;
    tree.id = scene::nextFreeId(context.live.document());
    tree.position = *hover_;
    tree.species = settings_.species;
    context.ui.status = context.live.apply(scene::AddTree{tree});
}

void EcosystemTool::drag(const PointerEvent& event, ToolContext& context)
{
    (void)event;
    if (!hover_)
        return;
    if (moving_) {
        scene::PlaceTree move{.tree = *moving_, .position = *hover_, .rotation = {}, .scale = {}};
        context.ui.status = context.live.apply(move, moved_);
        moved_ = context.ui.status.empty() || moved_;
        return;
    }
    // Points a quarter radius apart: the swath is the same, the command stays small.
    if (!path_.empty() && distance(path_.back(), *hover_) >= std::max(0.5, 0.25 * settings_.radius))
        path_.push_back(*hover_);
}

void EcosystemTool::release(ToolContext& context)
{
    moving_.reset();
    if (!path_.empty()) {
        context.ui.status = applyStroke(context);
        path_.clear();
    }
}

std::string EcosystemTool::applyStroke(ToolContext& context)
{
    std::string error = context.live.apply(strokeCommand(settings_, context.live.document(), path_));
    strokes_ += error.empty() ? 1 : 0;
    return error;
}

void EcosystemTool::appendOverlay(const ToolContext& context, const engine::Camera&,
                                  std::vector<engine::LineVertex>& out) const
{
    const scene::Scene& doc = context.live.document();
    const uint32_t ring = terrainMode(settings_.mode) ? lineColor(0.9f, 0.6f, 0.2f) : lineColor(0.3f, 1, 0.4f);
    if (hover_ && settings_.mode != EcoMode::Place) {
        appendRing(doc, *hover_, settings_.radius, ring, out);
        appendRing(doc, *hover_, settings_.radius * (1 - settings_.falloff), lineColor(1, 1, 1, 0.5f), out);
    }
    if (hover_ && settings_.mode == EcoMode::Place)
        appendCross(onGround(doc, *hover_), 0.6f, ring, out);
    for (size_t i = 1; i < path_.size(); ++i) {
        out.push_back({onGround(doc, path_[i - 1]), ring});
        out.push_back({onGround(doc, path_[i]), ring});
    }
}

void EcosystemTool::drawPanel(ToolContext& context)
{
    const scene::Scene& doc = context.live.document();
    for (const ModeInfo& m : kModes) {
        if (m.mode != EcoMode::Place && m.mode != EcoMode::Raise)
            ImGui::SameLine();
        if (ImGui::RadioButton(m.name, settings_.mode == m.mode))
            settings_.mode = m.mode;
    }
    auto slider = [](const char* label, double& v, float lo, float hi, const char* format) {
        float f = float(v);
        if (ImGui::SliderFloat(label, &f, lo, hi, format, ImGuiSliderFlags_AlwaysClamp))
            v = double(f);
    };
    if (settings_.mode != EcoMode::Place) {
        slider("radius (m)", settings_.radius, 1, 100, "%.1f");
        slider("falloff", settings_.falloff, 0, 1, "%.2f");
    }
    if (settings_.mode == EcoMode::Paint) {
        slider("density (trees/ha)", settings_.density, 1, 2000, "%.0f");
        slider("spacing (m)", settings_.minDistance, 0.5f, 30, "%.1f");
        ImGui::TextDisabled("species mix (weights; all 0: the chosen species)");
        for (const scene::Species& sp : doc.species) {
            auto it = std::find_if(settings_.mix.begin(), settings_.mix.end(),
                                   [&](const scene::SpeciesWeight& w) { return w.species == sp.name; });
            float w = it == settings_.mix.end() ? 0.0f : float(it->weight);
            if (ImGui::SliderFloat(sp.name.c_str(), &w, 0, 10, "%.1f")) {
                if (it != settings_.mix.end())
                    settings_.mix.erase(it);
                if (w > 0)
                    settings_.mix.push_back({sp.name, double(w)});
            }
        }
    }
    if (settings_.mode == EcoMode::Thin)
        slider("fraction removed", settings_.fraction, 0.05f, 1, "%.2f");
    if (terrainMode(settings_.mode))
        slider(settings_.mode == EcoMode::Raise || settings_.mode == EcoMode::Lower ? "strength (m)" : "strength",
               settings_.strength, 0.05f, settings_.mode == EcoMode::Raise || settings_.mode == EcoMode::Lower ? 20 : 1,
               "%.2f");
    selectedTreeButtons(context);
}

void EcosystemTool::drawTerrainPanel(ToolContext& context)
{
    const scene::Terrain& t = context.live.document().terrain;
    float size[2] = {float(t.size[0]), float(t.size[1])};
    float height = float(t.height), feature = float(t.featureSize);
    auto apply = [&](const scene::SetTerrain& c, const char* group) { applyFromWidget(context.live, c, context.ui, group); };
    // Applied when the drag ends: a resize or a new relief moves every tree.
    ImGui::SliderFloat2("size (m)", size, 10, 2000, "%.0f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemDeactivatedAfterEdit())
        apply({.size = scene::Vec2{size[0], size[1]}, .height = {}, .featureSize = {}, .resolution = {}, .seed = {}}, "size");
    ImGui::SliderFloat("relief (m)", &height, 0, 100, "%.1f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemDeactivatedAfterEdit())
        apply({.size = {}, .height = double(height), .featureSize = {}, .resolution = {}, .seed = {}}, "relief");
    ImGui::SliderFloat("feature size (m)", &feature, 5, 500, "%.0f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemDeactivatedAfterEdit())
        apply({.size = {}, .height = {}, .featureSize = double(feature), .resolution = {}, .seed = {}}, "feature size");
    if (ImGui::Button("new terrain seed")) {
        const uint64_t seed = growth::hash64(scene::terrainSeed(context.live.document()), 0x5eed);
        context.ui.status = context.live.apply(
            scene::SetTerrain{.size = {}, .height = {}, .featureSize = {}, .resolution = {}, .seed = seed});
    }
    ImGui::SameLine();
    ImGui::TextDisabled("%zu ground strokes", t.edits.size());
}

void EcosystemTool::selectedTreeButtons(ToolContext& context)
{
    if (!context.selected || *context.selected >= context.grown.trees.size())
        return;
    const scene::ExpandedTree& t = context.grown.trees[*context.selected];
    ImGui::Separator();
    ImGui::Text("tree %u (%s)", t.id, t.species.empty() ? "own volumes" : t.species.c_str());
    const double degrees = double(t.rotation) * 180.0 / M_PI;
    auto turn = [&](double by) {
        double r = std::fmod(degrees + by, 360.0);
        context.ui.status = context.live.apply(scene::PlaceTree{.tree = t.id, .position = {}, .rotation = r, .scale = {}});
    };
    if (ImGui::Button("turn -15"))
        turn(-15);
    ImGui::SameLine();
    if (ImGui::Button("turn +15"))
        turn(15);
    ImGui::SameLine();
    if (ImGui::Button("duplicate")) {
        const scene::Scene& doc = context.live.document();
        if (std::optional<scene::Tree> copy = scene::duplicateOf(doc, t.id, scene::nextFreeId(doc))) {
            copy->position[0] += 3; // beside it; drag it where it belongs
            context.ui.status = context.live.apply(scene::AddTree{*copy});
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("delete"))
        context.ui.status = context.live.apply(scene::DeleteTree{t.id});
}

} // namespace sylva
