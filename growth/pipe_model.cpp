#include "pipe_model.h"

#include <cmath>

namespace growth {

namespace {

// Every 25 cm of branch carries one twig's pipe area for its own foliage: short shoots stay thin.
constexpr float kShareLength = 0.25f;

} // namespace

void pipeRadii(Skeleton& skeleton, const TreeSpec& spec)
{
    // Node radii first hold the summed pipe areas of the children attached there, each in the exponent
    // of the parent's volume; one backward pass sees every child before its parent.
    std::vector<Node>& nodes = skeleton.nodes;
    for (const Branch& br : skeleton.branches)
        for (uint32_t j = 0; j < br.nodeCount; ++j)
            nodes[br.firstNode + j].radius = 0.0f;
    for (size_t b = skeleton.branches.size(); b-- > 0;) {
        const Branch& br = skeleton.branches[b];
        const FormParams& form = spec.volumes[size_t(br.volume)].params.form;
        const float e = form.pipeExponent;
        const float twig = std::pow(form.twigRadius, e);
        Node* n = nodes.data() + br.firstNode;
        float area = twig + n[br.nodeCount - 1].radius;
        n[br.nodeCount - 1].radius = form.twigRadius;
        if (area > twig)
            n[br.nodeCount - 1].radius = std::pow(area, 1.0f / e);
        for (uint32_t j = br.nodeCount - 1; j-- > 0;) {
            area += twig * ((n[j + 1].arc - n[j].arc) / kShareLength) + n[j].radius;
            n[j].radius = std::pow(area, 1.0f / e);
        }
        if (br.parent >= 0) {
            const Branch& pb = skeleton.branches[size_t(br.parent)];
            const float pe = spec.volumes[size_t(pb.volume)].params.form.pipeExponent;
            nodes[pb.firstNode + br.attachNode].radius += std::pow(n[0].radius, pe);
        }
    }
    skeleton.trunkBaseRadius = nodes.empty() ? 0.0f : nodes[0].radius;
    skeleton.flare = spec.volumes.empty() ? 0.0f : spec.volumes[0].params.form.flare;
}

} // namespace growth
