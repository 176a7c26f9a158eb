#include "view/reference_photo.h"

#include "fit/silhouette.h"

#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace sylva {

void ReferencePhoto::load(const std::string& file)
{
    ImageLoadResult img = loadImage(file);
    if (!img.image) {
        error_ = img.error;
        std::fprintf(stderr, "%s: %s\n", file.c_str(), img.error.c_str());
        return;
    }
    renderer_.setBackdrop(img.image->rgba.data(), uint32_t(img.image->width), uint32_t(img.image->height));
    aspect_ = float(img.image->width) / float(std::max(img.image->height, 1));
    loaded_ = true;
    error_.clear();
    std::snprintf(path_, sizeof(path_), "%s", file.c_str());
}

void ReferencePhoto::place(const GrownScene& grown, std::optional<uint32_t> tree, const engine::Camera& camera)
{
    if (!loaded_ || grown.trees.empty())
        return;
    uint32_t i = tree.value_or(0);
    Bounds b = treeBounds(grown, i);
    glm::vec3 base(grown.trees[i].position);
    float tall = (b.max.y - base.y) * scale_;
    glm::vec3 toViewer = -camera.forward;
    toViewer.y = 0;
    toViewer = glm::length(toViewer) > 1e-4f ? glm::normalize(toViewer) : glm::vec3(0, 0, 1);
    glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), toViewer));
    glm::vec3 centre = base - toViewer * (0.5f * glm::length(b.max - b.min) + 0.5f);
    float half = 0.5f * tall * aspect_;
    glm::vec3 corners[4] = {centre - right * half, centre + right * half, centre + right * half + glm::vec3(0, tall, 0),
                            centre - right * half + glm::vec3(0, tall, 0)};
    renderer_.placeBackdrop(corners, opacity_);
}

void ReferencePhoto::drawPanel(bool* open, const GrownScene& grown, std::optional<uint32_t> tree,
                               const engine::Camera& camera)
{
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 330.0f, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(320, 0), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Reference photo", open)) {
        ImGui::End();
        return;
    }
    ImGui::InputText("file", path_, sizeof(path_));
    if (ImGui::Button("load")) {
        load(path_);
        place(grown, tree, camera);
    }
    if (loaded_) {
        ImGui::SameLine();
        if (ImGui::Button("place behind the tree"))
            place(grown, tree, camera);
        ImGui::SameLine();
        if (ImGui::Button("remove")) {
            renderer_.setBackdrop(nullptr, 0, 0);
            loaded_ = false;
        }
        bool moved = ImGui::SliderFloat("opacity", &opacity_, 0.0f, 1.0f);
        moved |= ImGui::SliderFloat("scale", &scale_, 0.2f, 3.0f);
        if (moved)
            place(grown, tree, camera);
    }
    if (!error_.empty())
        ImGui::TextWrapped("%s", error_.c_str());
    ImGui::End();
}

} // namespace sylva
