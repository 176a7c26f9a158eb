// Branching habit beyond Kim 2013's rules (docs/growth_model.md, "Whorls and drooping branches"):
// trunk buds gathered into whorls, as conifers put out their branches once a year, and lower branches
// sagging under their own weight.
#pragma once

#include "skeleton.h"
#include "tree_spec.h"

namespace growth {

// Where trunk bud i of `count` in a volume goes: its fraction of the volume's bud span and its azimuth
// around the trunk. Without whorls (form.whorl <= 1) exactly the grower's spiral: ((i + u) / count,
// the phyllotaxis azimuth as drawn). With whorls of k buds, bud i sits in whorl i / k, the whorls
// evenly spaced (u only jitters a bud within its whorl), the k buds 360 / k degrees apart and each
// whorl turned on by k phyllotaxis steps; the draws are the same, so no stream moves.
struct TrunkBud {
    float fraction;
    float azimuth;
};
TrunkBud trunkBud(const VolumeParams& params, int i, int count, float u, float azimuth);

// The pull of a trunk toward its stack's top centre in a volume: `usual` (the grower's), or, for a
// whorled trunk (form.whorl > 1), a leader's pull strong enough that the trunk grows straight.
float trunkAim(const VolumeParams& params, float usual);

// Lets the branches of volumes with form.droop > 0 sag: a node at arc a along a branch of target length
// L drops droop * (1 - s) * a^2 / L metres, s the branch's attach height as a fraction of its volume
// (low branches sag most), and carries its children with it. Trunks do not sag themselves. Normals are
// transported onto the new tangents; radii, arcs and topology are unchanged. A skeleton without
// drooping volumes is left untouched.
void droopBranches(Skeleton& skeleton, const TreeSpec& spec);

} // namespace growth
