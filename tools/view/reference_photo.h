// The reference photo (Kim 2013, Fig. 8): a backdrop plane behind the selected tree, facing the camera,
// to trace volumes over. Its panel (file, opacity, scale) stays closed until asked for.
#pragma once

#include "view/picking.h"

#include "grown/grown_scene.h"

#include "engine/renderer.h"

#include <optional>
#include <string>

namespace sylva {

class ReferencePhoto {
public:
    explicit ReferencePhoto(engine::Renderer& renderer) : renderer_(renderer) {}

    // Loads a photo as the backdrop; on failure keeps the error for the panel and prints it.
    void load(const std::string& file);
    // Puts the backdrop behind tree `tree` (the first tree when none), facing the camera.
    void place(const GrownScene& grown, std::optional<uint32_t> tree, const engine::Camera& camera);
    // The panel; `open` false closes it.
    void drawPanel(bool* open, const GrownScene& grown, std::optional<uint32_t> tree, const engine::Camera& camera);

    bool loaded() const { return loaded_; }

private:
    engine::Renderer& renderer_;
    char path_[512] = {};
    float opacity_ = 0.6f, scale_ = 1.2f;
    float aspect_ = 1.0f;
    bool loaded_ = false;
    std::string error_;
};

} // namespace sylva
