#include "view/recovery_prompt.h"

#include <imgui.h>

namespace sylva {

RecoveryAnswer drawRecoveryPrompt(const FoundRecovery& found)
{
    const char* title = "Unsaved edits";
    if (!ImGui::IsPopupOpen(title))
        ImGui::OpenPopup(title);
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    RecoveryAnswer answer = RecoveryAnswer::None;
    if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::PushTextWrapPos(size.x * 0.6f);
        ImGui::TextUnformatted(found.question().c_str());
        ImGui::PopTextWrapPos();
        if (found.problem.empty() && ImGui::Button("Restore"))
            answer = RecoveryAnswer::Restore;
        if (found.problem.empty())
            ImGui::SameLine();
        if (ImGui::Button("Discard"))
            answer = RecoveryAnswer::Discard;
        if (answer != RecoveryAnswer::None)
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    return answer;
}

} // namespace sylva
