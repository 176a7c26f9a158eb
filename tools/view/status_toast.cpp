#include "view/status_toast.h"

#include <imgui.h>

#include <utility>

namespace sylva {

void StatusToast::show(std::string message, double now, double seconds)
{
    message_ = std::move(message);
    until_ = now + seconds;
}

void StatusToast::draw(double now) const
{
    if (message_.empty() || now > until_)
        return;
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y - 20), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("##status", nullptr,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoInputs |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    ImGui::PushTextWrapPos(size.x * 0.8f);
    ImGui::TextUnformatted(message_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
}

} // namespace sylva
