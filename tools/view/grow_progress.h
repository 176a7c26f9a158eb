// Growing the window's forest: the scene grows on a worker thread while the window shows a progress
// bar, so a large forest never leaves a frozen window.
#pragma once

#include "grown/grown_scene.h"

#include "engine/renderer.h"
#include "engine/window/window.h"

#include <string>
#include <vector>

namespace sylva {

// Grows `path` into `grown`; false when the scene could not be grown (`errors` says why). Closing the
// window meanwhile stops showing progress; the growth still finishes.
bool growWithProgress(engine::Window& window, engine::Renderer& renderer, const std::string& path, GrownScene& grown,
                      std::vector<std::string>& errors);

} // namespace sylva
