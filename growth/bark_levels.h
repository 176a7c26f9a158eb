// Coarser levels of a bark mesh, implied by its tube grids (docs/growth_model.md, "Bark levels"): the
// same vertices, fewer of each tube's rings and sides, and no tube thinner than the error. They cost a
// pass over the vertices, where a general simplifier costs two orders of magnitude more.
#pragma once

#include "bark_mesher.h"

#include <cstdint>
#include <vector>

namespace growth {

// The triangle list of `mesh` within `relativeError` of its surface (a fraction of the largest extent
// of its box), into `out` (resized; its capacity is kept), counter-clockwise seen from outside as
// writeBarkIndices' are, in tube order:
// - a tube whose rings are all thinner than the error is left out (its surface lies within the error
//   of its axis);
// - its sides are every k-th column (the seam's last kept), the largest k whose polygon keeps the
//   thickest ring within the error of its circle, with three sides at least;
// - a ring is dropped where its vertices lie within the error of the straight surface between the
//   kept rings around it; the first and the last ring are kept, and the tip.
// Half the error goes to the sides and half to the rings. A negative error keeps the full mesh.
void barkLevelIndices(const BarkMesh& mesh, float relativeError, std::vector<uint32_t>& out);

} // namespace growth
