#include "view/species_panel.h"

#include "cli/cli_args.h"

#include "growth/scene/growth_param_table.h"
#include "growth/scene/look.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/species_preset.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace sylva {
namespace {

// A template range as two sliders' worth of [min, max]; true when it changed.
bool rangeSlider(const char* label, scene::Range& r, float lo, float hi)
{
    float v[2] = {float(r.min), float(r.max)};
    if (!ImGui::SliderFloat2(label, v, lo, hi, "%.2f", ImGuiSliderFlags_AlwaysClamp))
        return false;
    r = {double(v[0]), double(std::max(v[0], v[1]))};
    return true;
}

void drawSpeciesList(const LiveForest& live, const GrownScene& grown, SpeciesUiState& s)
{
    std::map<std::string, int> counts;
    for (const scene::ExpandedTree& t : grown.trees)
        if (t.scale > 0 && !t.species.empty())
            ++counts[t.species];
    for (const scene::Species& sp : live.document().species) {
        const std::string label = sp.name + "  (" + std::to_string(counts[sp.name]) + " trees)" +
                                  (sp.preset ? "  [" + *sp.preset + "]" : "");
        if (ImGui::Selectable(label.c_str(), s.chosen == sp.name))
            s.chosen = sp.name;
    }
}

// The chosen species' template sliders; every change is a setSpecies of the whole edited species.
void drawTemplates(LiveForest& live, const scene::Species& species, SpeciesUiState& s, EditUiState& ui)
{
    scene::Species edited = species;
    auto commit = [&](const char* group) { applyFromWidget(live, scene::SetSpecies{edited}, ui, group); };
    int stack[2] = {edited.stackCount.min, edited.stackCount.max};
    if (ImGui::SliderInt2("stack count", stack, 1, int(edited.volumes.size()), "%d", ImGuiSliderFlags_AlwaysClamp)) {
        edited.stackCount = {stack[0], std::max(stack[0], stack[1])};
        commit("stack count");
    }
    if (ImGui::SliderInt("variants (0: every tree unique)", &edited.variants, 0, 64)) {
        commit("variants");
    }
    float bark[3] = {float(edited.bark.color[0]), float(edited.bark.color[1]), float(edited.bark.color[2])};
    if (ImGui::ColorEdit3("bark", bark)) {
        edited.bark.color = {bark[0], bark[1], bark[2]};
        commit("bark");
    }
    // The look (bark, leaf, autumn colour): the trees keep their shapes and only redraw.
    const scene::SpeciesLook look = edited.look.value_or(scene::SpeciesLook::Broadleaf);
    if (ImGui::BeginCombo("look", std::string(scene::speciesLookName(look)).c_str())) {
        for (size_t k = 0; k < std::size(scene::kSpeciesLookNames); ++k)
            if (ImGui::Selectable(std::string(scene::kSpeciesLookNames[k]).c_str(), size_t(look) == k) &&
                size_t(look) != k) {
                edited.look = scene::SpeciesLook(k);
                commit("look");
            }
        ImGui::EndCombo();
    }
    s.level = std::clamp(s.level, 0, int(edited.volumes.size()) - 1);
    ImGui::SliderInt("stack level", &s.level, 0, int(edited.volumes.size()) - 1);
    scene::VolumeTemplate& t = edited.volumes[size_t(s.level)];
    struct Row {
        const char* label;
        scene::Range* range;
        float lo, hi;
    } rows[] = {
        {"height (m)", &t.height, 0.1f, 40},
        {"bottom width (m)", &t.bottomWidth, 0, 30},
        {"top width (m)", &t.topWidth, 0, 30},
        {"tilt (deg)", &t.tilt, 0, 60},
    };
    for (const Row& r : rows)
        if (rangeSlider(r.label, *r.range, r.lo, r.hi))
            commit(r.label);
    if (!ImGui::CollapsingHeader("growth parameters of this level"))
        return;
    for (const scene::GrowthParam& row : scene::growthParams()) {
        const std::string label = row.pointer().substr(1) + " (" + std::string(row.unit) + ")";
        if (paramSlider(row, label.c_str(), t.params, true))
            commit(label.c_str());
    }
}

// The preset files shipped beside the default forest (scenes/species/*.json).
std::vector<std::filesystem::path> presetFiles()
{
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(findDataFile("scenes/species"), ec))
        if (e.path().extension() == ".json")
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

void drawPresets(LiveForest& live, SpeciesUiState& s, EditUiState& ui)
{
    if (!ImGui::BeginCombo("add a preset", "choose..."))
        return;
    for (const std::filesystem::path& p : presetFiles()) {
        if (!ImGui::Selectable(p.filename().string().c_str()))
            continue;
        scene::SpeciesLoadResult loaded = scene::loadSpeciesFile(p);
        if (!loaded.species) {
            ui.status = loaded.errors.empty() ? "cannot read " + p.string() : scene::formatError(loaded.errors[0]);
            continue;
        }
        // Kept inline: the scene may live anywhere, and a preset reference is relative to it.
        ui.status = live.apply(scene::AddSpecies{*loaded.species});
        if (ui.status.empty())
            s.chosen = loaded.species->name;
    }
    ImGui::EndCombo();
}

void drawActions(LiveForest& live, const scene::Species& species, std::optional<uint32_t> selectedTree,
                 SpeciesUiState& s, EditUiState& ui)
{
    if (ImGui::Button("duplicate")) {
        scene::Species copy = species;
        copy.name = species.name + "_copy";
        copy.preset.reset();
        copy.seedName.reset();
        ui.status = live.apply(scene::AddSpecies{copy});
        if (ui.status.empty())
            s.chosen = copy.name;
    }
    ImGui::SameLine();
    if (ImGui::Button("delete"))
        ui.status = live.apply(scene::DeleteSpecies{species.name});
    ImGui::InputText("##rename", s.rename, sizeof(s.rename));
    ImGui::SameLine();
    if (ImGui::Button("rename") && s.rename[0]) {
        ui.status = live.apply(scene::RenameSpecies{species.name, s.rename});
        if (ui.status.empty())
            s.chosen = s.rename;
    }
    ImGui::InputText("##preset", s.presetPath, sizeof(s.presetPath));
    ImGui::SameLine();
    if (ImGui::Button("save as preset")) {
        scene::PresetSaveResult w = scene::saveSpeciesPreset(species, s.presetPath);
        ui.status = w.ok ? std::string("saved ") + s.presetPath : w.error;
    }
    ImGui::BeginDisabled(!selectedTree);
    ImGui::InputText("##derived", s.derived, sizeof(s.derived));
    ImGui::SameLine();
    if (ImGui::Button("derive from the selected tree") && selectedTree) {
        ui.status = live.apply(scene::DeriveSpecies{*selectedTree, s.derived, 0.15});
        if (ui.status.empty())
            s.chosen = s.derived;
    }
    ImGui::EndDisabled();
}

} // namespace

void drawSpeciesPanel(LiveForest& live, const GrownScene& grown, std::optional<uint32_t> selectedTree,
                      SpeciesUiState& s, EditUiState& ui)
{
    drawSpeciesList(live, grown, s);
    drawPresets(live, s, ui);
    const scene::Species* species = scene::findSpecies(live.document(), s.chosen);
    if (!species)
        return;
    ImGui::Separator();
    drawTemplates(live, *species, s, ui);
    // drawTemplates may have replaced the species: look it up again.
    if ((species = scene::findSpecies(live.document(), s.chosen)))
        drawActions(live, *species, selectedTree, s, ui);
}

} // namespace sylva
