// Branch radii from the pipe model (Leonardo's rule; docs/growth_model.md, "Pipe model, flare and
// collars"): a shoot's tip has its volume's twig radius, and walking toward the base every node's
// radius r satisfies r^e = r_next^e + sum over the children attached there of r_child^e + r_tip^e times
// the internode's length over 25 cm, e the pipe exponent of the branch's volume. The length term is
// the foliage an internode carries itself (leaves sit along the last orders, not only at tips); it
// makes radii taper smoothly along a branch instead of stepping only where children leave, and keeps
// short shoots thin.
#pragma once

#include "skeleton.h"
#include "tree_spec.h"

namespace growth {

// Sets every node's radius and skeleton.trunkBaseRadius, and the root flare from the root volume.
// Children must follow their parents in skeleton.branches (the grower's creation order).
void pipeRadii(Skeleton& skeleton, const TreeSpec& spec);

} // namespace growth
