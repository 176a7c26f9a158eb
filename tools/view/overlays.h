// The selected tree's overlay lines: its volumes as wire frusta (the internal volume in Fig. 3's pink,
// the edited one brighter), a drawn volume's two lines as the user drew them (Fig. 3's yellow), and
// Fig. 8's bud points.
#pragma once

#include "grown/grown_scene.h"

#include "engine/render_types.h"

#include <vector>

namespace sylva {

// Everything above for tree `tree` (index into grown.trees); `editedVolume` is drawn brighter.
void appendTreeOverlay(const GrownScene& grown, size_t tree, int editedVolume, std::vector<engine::LineVertex>& out);

} // namespace sylva
