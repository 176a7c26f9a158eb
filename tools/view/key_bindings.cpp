#include "view/key_bindings.h"

#include "view/interaction_tool.h"
#include "view/view_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstring>

namespace sylva {

namespace {

using App = ViewApp;

// The one table. Rows with the same action next to each other are one line in the help.
const std::array kBindings = {
    KeyBinding{Trigger::Hold, GLFW_KEY_W, kNoModifier, "W", "fly forward", [](App& a) { a.fly({0, 0, 1}); }},
    KeyBinding{Trigger::Hold, GLFW_KEY_S, kNoModifier, "S", "fly back", [](App& a) { a.fly({0, 0, -1}); }},
    KeyBinding{Trigger::Hold, GLFW_KEY_A, kNoModifier, "A", "fly left", [](App& a) { a.fly({-1, 0, 0}); }},
    KeyBinding{Trigger::Hold, GLFW_KEY_D, kNoModifier, "D", "fly right", [](App& a) { a.fly({1, 0, 0}); }},
    KeyBinding{Trigger::Hold, GLFW_KEY_Q, kNoModifier, "Q", "fly down", [](App& a) { a.fly({0, -1, 0}); }},
    KeyBinding{Trigger::Hold, GLFW_KEY_E, kNoModifier, "E", "fly up", [](App& a) { a.fly({0, 1, 0}); }},
    KeyBinding{Trigger::Pointer, 0, kNoModifier, "right drag", "look around", nullptr},
    KeyBinding{Trigger::Pointer, 0, kNoModifier, "wheel", "flying speed", nullptr},
    KeyBinding{Trigger::Pointer, 0, kNoModifier, "left click",
               "select a tree, or a volume of the selected tree by its frustum", nullptr},
    KeyBinding{Trigger::Pointer, 0, kNoModifier, "left drag",
               "move a volume's handles (end or rim points reshape, the centre moves)", nullptr},
    KeyBinding{Trigger::Press, GLFW_KEY_F, kNoModifier, "F", "frame the selected tree",
               [](App& a) { a.frameSelection(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_V, kNoModifier, "V",
               "volume tool: drag the bottom line, then the top line, of a volume stacked on the selected tree "
               "(on the vertical plane through its base, facing you); V again to leave",
               [](App& a) { a.toggleTool(ViewApp::Tool::DrawStacked); }},
    KeyBinding{Trigger::Press, GLFW_KEY_B, kNoModifier, "B",
               "independent-branch tool: click the trunk, then drag the two lines of a volume that grows its "
               "own sub-trunk from there; B again to leave",
               [](App& a) { a.toggleTool(ViewApp::Tool::DrawIndependent); }},
    KeyBinding{Trigger::Press, GLFW_KEY_T, kNoModifier, "T",
               "ecosystem tool and panel: species (edit a template and every tree of it regrows), place, move "
               "and turn trees, paint / erase / thin / reseed trees with a brush, raise / lower / smooth / "
               "flatten the ground; T again to leave",
               [](App& a) { a.toggleTool(ViewApp::Tool::Ecosystem); }},
    KeyBinding{Trigger::Press, GLFW_KEY_K, kNoModifier, "K",
               "sketch tool: click the terrain to plant a sketched tree; two outline strokes draw a branch, a "
               "stroke across a branch cuts it (crossing twice erases it), a loop picks predicted branches, a "
               "click picks one, a double click grows suggestions; turning the view spreads the sketch in 3D; "
               "K again to leave",
               [](App& a) { a.toggleTool(ViewApp::Tool::Sketch); }},
    KeyBinding{Trigger::Press, GLFW_KEY_G, kNoModifier, "G",
               "grow suggestions at the pointer (the sketch tool's double click, for pens): predict on a branch, "
               "pick a predicted one, propagate from the branch last predicted on",
               [](App& a) { a.growSuggestions(); }},
    KeyBinding{Trigger::Pointer, 0, kNoModifier, "Shift+drag (sketch)",
               "a twig from one stroke, tapering from half its parent's radius", nullptr},
    KeyBinding{Trigger::Pointer, 0, kNoModifier, "Alt+drag (sketch)",
               "an envelope around the tree: the trunk's branches stretch to reach it", nullptr},
    KeyBinding{Trigger::Pointer, 0, kNoModifier, "Ctrl+drag (sketch)",
               "draw a leaf shape (a closed stroke, stalk at its start): every leaf of the tree takes it", nullptr},
    KeyBinding{Trigger::Press, GLFW_KEY_RIGHT_BRACKET, kNoModifier, "]", "widen the selected volume's top",
               [](App& a) { a.editVolume(GLFW_KEY_RIGHT_BRACKET); }},
    KeyBinding{Trigger::Press, GLFW_KEY_LEFT_BRACKET, kNoModifier, "[", "narrow the selected volume's top",
               [](App& a) { a.editVolume(GLFW_KEY_LEFT_BRACKET); }},
    KeyBinding{Trigger::Press, GLFW_KEY_PERIOD, kNoModifier, ".", "widen the selected volume's bottom",
               [](App& a) { a.editVolume(GLFW_KEY_PERIOD); }},
    KeyBinding{Trigger::Press, GLFW_KEY_COMMA, kNoModifier, ",", "narrow the selected volume's bottom",
               [](App& a) { a.editVolume(GLFW_KEY_COMMA); }},
    KeyBinding{Trigger::Press, GLFW_KEY_TAB, kNoModifier, "Tab", "select the next volume",
               [](App& a) { a.editVolume(GLFW_KEY_TAB); }},
    KeyBinding{Trigger::Press, GLFW_KEY_Z, kCtrl, "Ctrl+Z", "undo", [](App& a) { a.undo(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_Y, kCtrl, "Ctrl+Y", "redo", [](App& a) { a.redo(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_S, kCtrl, "Ctrl+S", "save the scene (atomically) to --save",
               [](App& a) { a.save(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_X, kNoModifier, "X",
               "export the forest to glTF (--export PATH, default SCENE with .glb), in the background",
               [](App& a) { a.exportForest(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_L, kNoModifier, "L", "shadows on / off", [](App& a) { a.toggleShadows(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_H, kNoModifier, "H", "hide / show the UI and overlays",
               [](App& a) { a.toggleUi(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_R, kNoModifier, "R", "reference photo panel (Kim 2013, Fig. 8)",
               [](App& a) { a.toggleReferencePanel(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_P, kNoModifier, "P", "screenshot into --screenshot-dir (default .)",
               [](App& a) { a.screenshot(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_F1, kNoModifier, "F1", "this help", [](App& a) { a.toggleHelp(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_SLASH, kShift, "?", "this help", [](App& a) { a.toggleHelp(); }},
    KeyBinding{Trigger::Press, GLFW_KEY_ESCAPE, kNoModifier, "Esc", "quit (the camera pose is printed as JSON)",
               [](App& a) { a.quit(); }},
};

// The help's rows: bindings with the same action next to each other share a row ("F1, ?").
struct HelpRow {
    std::string keys;
    const char* action;
};

std::vector<HelpRow> helpRows()
{
    std::vector<HelpRow> rows;
    for (const KeyBinding& b : kBindings) {
        if (!rows.empty() && std::strcmp(rows.back().action, b.action) == 0)
            rows.back().keys += std::string(", ") + b.keys;
        else
            rows.push_back({b.keys, b.action});
    }
    return rows;
}

} // namespace

std::span<const KeyBinding> keyBindings() { return kBindings; }

std::string keyBindingsText()
{
    constexpr size_t kIndent = 16, kWidth = 104;
    std::string text;
    for (const HelpRow& row : helpRows()) {
        std::string line = "  " + row.keys;
        line.resize(std::max(line.size() + 2, kIndent), ' ');
        // Words wrap at kWidth columns, continuing under the first word.
        const std::string action = row.action;
        for (size_t at = 0; at < action.size();) {
            size_t end = action.find(' ', at);
            std::string word = action.substr(at, end == std::string::npos ? std::string::npos : end - at);
            if (line.size() + word.size() > kWidth && line.size() > kIndent) {
                line.pop_back(); // the space after the last word
                text += line + "\n";
                line.assign(kIndent, ' ');
            }
            line += word + " ";
            at = end == std::string::npos ? action.size() : end + 1;
        }
        line.pop_back();
        text += line + "\n";
    }
    return text;
}

void drawKeyHelp(bool* open)
{
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(size.x * 0.9f, size.y * 0.9f));
    if (!ImGui::Begin("Keys (F1 or ? closes)", open, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
        for (const HelpRow& row : helpRows()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(row.keys.c_str());
            ImGui::TableNextColumn();
            ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 520.0f);
            ImGui::TextUnformatted(row.action);
            ImGui::PopTextWrapPos();
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

} // namespace sylva
