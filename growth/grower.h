// The growth-volume grower (Kim 2013, Algorithm 1 and Eq. 1, Algorithm 2; docs/growth_model.md).
//
// Growth runs in steps: in each step every growing branch, in creation order, adds one internode;
// children whose attach internode exists sprout at the end of the step and grow from the next one.
// So growth stopped after k steps is a prefix of the full growth (same branches in the same order,
// each with a prefix of its nodes), which is what a growth animation shows.
//
// Thread safety: a TreeGrower is used by one thread at a time; different growers share nothing.
// Determinism: the result depends only on the TreeSpec (seed included), never on timing or threads.
#pragma once

#include "rng.h"
#include "skeleton.h"
#include "tree_spec.h"

namespace growth {

class TreeGrower {
public:
    // Starts growing `spec` (copied). Reuses the buffers of a previous tree. Requires
    // validateSpec(spec) == nullptr.
    void reset(const TreeSpec& spec);

    // One growth step. Returns false once nothing grows any more (the step then did nothing).
    bool step();

    // Steps until nothing grows or `maxSteps` steps were taken in all (negative: no limit), then
    // computes the pipe-model radii. Returns the skeleton, valid until the next reset().
    const Skeleton& grow(int maxSteps = -1);

    // Pipe-model radii (growth/pipe_model.h: r_parent^e = sum r_child^e from the twig radius up) of
    // the skeleton as grown so far. grow() calls it. With seed branches (TreeSpec::seeds) those come first
    // in the skeleton, keep their radii, and the grown branches' tips are sized by their hosts.
    void computeRadii();

    const Skeleton& skeleton() const { return skeleton_; }
    const TreeSpec& spec() const { return spec_; }

private:
    struct ChildPlan {
        float arc;        // attach distance along the parent
        float azimuth;    // radians around the parent, from its transported normal
        float angleJitter;// radians added to the interpolated branch angle
        uint32_t childIndex; // the child's seed is hash64(parent seed, childIndex)
    };
    struct BranchState {
        uint32_t planFirst = 0;
        uint32_t planCount = 0;
        uint32_t planNext = 0;   // next plan to sprout
        Pcg32 rng;               // the branch's own stream, seeded with Branch::seed
        glm::vec3 dir = {0, 1, 0}; // direction of the last internode (or of the first, for a sprout)
        float siblingCarry = 0.5f; // error diffusion of fractional child counts among its children
        int stackVolume = 0;     // trunks: the stack volume the tip is in
        bool forceNext = true;   // apply e_s + e_g to the next internode
    };

    void resetSeeds();
    void computeGrownRadii();
    void plan(int branch);
    void sprout(int parent, const ChildPlan& plan, uint32_t childIndex);
    void sproutIndependent(int volume);
    enum class Grew { More, Last, Stopped }; // added an internode / added its last one / added none
    Grew growInternode(int branch);
    int ownerOfTrunkChild(int trunk, glm::vec3 p) const;
    int branchCapacity(int level, bool trunk, int stackVolume) const;

    TreeSpec spec_;
    Skeleton skeleton_;
    std::vector<BranchState> state_;
    std::vector<ChildPlan> plans_;
    std::vector<int> stackNext_;      // per volume: its stacked child, or -1
    std::vector<int> trunkOfVolume_;  // per stack root volume: the trunk branch growing it, or -1
    std::vector<float> stackHeight_;  // per stack root volume: summed heights of its stack
    std::vector<uint8_t> independentStarted_;
    size_t seedCount_ = 0;            // spec_.seeds.size(): branches [0, seedCount_) are seed branches
};

// Convenience: grows a whole tree.
Skeleton growSkeleton(const TreeSpec& spec, int maxSteps = -1);

} // namespace growth
