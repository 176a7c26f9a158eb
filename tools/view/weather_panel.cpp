#include "view/weather_panel.h"

#include <imgui.h>

namespace sylva {
namespace {

constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;

bool slider(const char* label, double& value, float lo, float hi, const char* format)
{
    float f = float(value);
    if (!ImGui::SliderFloat(label, &f, lo, hi, format, kClamp))
        return false;
    value = double(f);
    return true;
}

void report(EditUiState& ui, const std::string& error)
{
    if (!error.empty())
        ui.status = error;
}

void windSection(LiveForest& live, EditUiState& ui)
{
    const std::optional<scene::Wind>& current = live.document().wind;
    bool on = current.has_value();
    if (ImGui::Checkbox("wind", &on))
        report(ui, live.apply(scene::SetWind{on ? std::optional<scene::Wind>(scene::Wind{}) : std::nullopt}));
    if (!current)
        return;
    scene::Wind w = *current;
    bool changed = slider("strength", w.strength, 0, 3, "%.2f");
    changed = slider("direction (deg)", w.direction, 0, 359.9f, "%.0f") || changed;
    changed = slider("gusts", w.gusts, 0, 1, "%.2f") || changed;
    changed = slider("gust speed (m/s)", w.gustSpeed, 0.5f, 30, "%.1f") || changed;
    if (changed)
        applyFromWidget(live, scene::SetWind{w}, ui, "wind");
}

void skySection(LiveForest& live, EditUiState& ui)
{
    const std::optional<scene::Sky>& current = live.document().sky;
    bool on = current.has_value();
    if (ImGui::Checkbox("sky and time of day", &on))
        report(ui, live.apply(scene::SetSky{on ? std::optional<scene::Sky>(scene::Sky{}) : std::nullopt}));
    if (!current)
        return;
    scene::Sky s = *current;
    bool changed = slider("time of day (h)", s.timeOfDay, 0, 24, "%.2f");
    changed = slider("latitude (deg)", s.latitude, -90, 90, "%.0f") || changed;
    changed = slider("day of year", s.dayOfYear, 1, 366, "%.0f") || changed;
    changed = slider("haze (turbidity)", s.turbidity, 1.7f, 10, "%.1f") || changed;
    if (changed)
        applyFromWidget(live, scene::SetSky{s}, ui, "sky");
}

} // namespace

void drawWeatherPanel(LiveForest& live, EditUiState& ui)
{
    windSection(live, ui);
    ImGui::Separator();
    skySection(live, ui);
}

} // namespace sylva
