// Growth-volume growth: Kim 2013, Algorithm 1 (growth information by bud position), Eq. 1 (candidate
// buds under external forces), Algorithm 2 (independent branches), with the step, ownership and length
// rules of docs/growth_model.md. Comments marked (ours) are choices the paper leaves open.
#include "grower.h"

#include "branch_form.h"
#include "frame_math.h"
#include "pipe_model.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace growth {

using detail::perpendicular;
using detail::transport;

namespace {

constexpr glm::vec3 kUp = {0, 1, 0};
constexpr float kPi = 3.14159265358979f;
constexpr int kSegmentsByLevel[] = {12, 8, 5, 3, 3};
constexpr int kTrunkSegmentsPerVolume = 12;
constexpr float kWallClamp = 0.97f;      // a tip that leaves through the side slides along 0.97 R(s)
constexpr float kCapClamp = 0.99f;      // ... and along 0.99 h under the top cap
constexpr float kMinStep = 0.3f;         // a clamped internode shorter than 0.3 l stops the branch
constexpr float kTrunkAim = 0.3f;        // pull of the trunk toward its stack's top centre
constexpr float kSpaceLength = 0.3f;     // growth space: cylinder of length 0.3 l ...
constexpr float kSpaceRadius = 0.3f;     // ... and radius 0.3 l (0.1 l for trunks)
constexpr float kTrunkSpaceRadius = 0.1f;
constexpr float kSecondLevelBuds = 0.6f; // a second-level branch puts out 0.6 * secondBuds children
constexpr float kOffsetShortening = 0.6f;// Weber-Penn: L = lengthRatio * (L_parent - 0.6 * offset)
constexpr float kMinWallDenominator = 0.2f;
constexpr uint64_t kTrunkVolumeStream = 100;   // trunk child plans: one stream per stack volume
constexpr uint64_t kIndependentSeed = 1000;    // sub-trunk seed: hash64(treeSeed, 1000 + volume)
constexpr uint32_t kChildIndexStride = 4096;   // trunk child index: stack position * stride + i
constexpr uint64_t kSeedBranchStream = 0x5eedb7a9c4ull; // a seed branch's seed: hash64(treeSeed, this, index)
constexpr float kHostShare = 0.5f;       // a grown branch on a seed branch: at most half its radius there


float lerp(float a, float b, float t) { return a + (b - a) * t; }

// One child bud's draws, in the order every stream takes them: its place along the parent (u in
// [0, 1) within its slot), then the azimuth and angle jitters. Bud i > 0 turns the azimuth on by the
// phyllotaxis angle plus its jitter.
struct BudDraw {
    float u;
    float angleJitter;
};

BudDraw drawBud(Pcg32& rng, const VolumeParams& p, int i, float& azimuth)
{
    float u = rng.uniform();
    float azJitter = rng.uniform(-1.0f, 1.0f) * p.azimuthJitter;
    float angleJitter = rng.uniform(-1.0f, 1.0f) * p.branchAngleJitter;
    if (i > 0)
        azimuth += p.phyllotaxis + azJitter;
    return {u, angleJitter};
}

} // namespace

void TreeGrower::reset(const TreeSpec& spec)
{
    assert(validateSpec(spec) == nullptr);
    spec_ = spec;
    skeleton_.branches.clear();
    skeleton_.nodes.clear();
    skeleton_.steps = 0;
    skeleton_.budgetReached = false;
    state_.clear();
    plans_.clear();
    seedCount_ = spec_.seeds.size();

    const size_t n = spec_.volumes.size();
    stackNext_.assign(n, -1);
    trunkOfVolume_.assign(n, -1);
    stackHeight_.assign(n, 0.0f);
    independentStarted_.assign(n, 0);
    for (size_t i = 1; i < n; ++i)
        if (spec_.volumes[i].kind == VolumeKind::Stacked)
            stackNext_[size_t(spec_.volumes[i].parent)] = int(i);

    if (seedCount_ > 0) {
        resetSeeds();
        return;
    }

    // Algorithm 2 (ours in detail): an independent volume is snapped before growth onto its host
    // stack's guide polyline (the bottom centre, then each top centre), translating its own stack with
    // it; its sub-trunk later starts at the nearest point of the grown host trunk. Snapping before
    // growth lets trunk children see the volume where it will be.
    for (size_t i = 1; i < n; ++i) {
        Volume& v = spec_.volumes[i];
        if (v.kind != VolumeKind::Independent)
            continue;
        int host = v.parent;
        while (spec_.volumes[size_t(host)].kind == VolumeKind::Stacked && spec_.volumes[size_t(host)].parent >= 0)
            host = spec_.volumes[size_t(host)].parent;
        glm::vec3 best = spec_.volumes[size_t(host)].cb;
        float bestDistance = glm::length(v.attach - best);
        glm::vec3 a = spec_.volumes[size_t(host)].cb;
        for (int k = host; k >= 0; k = stackNext_[size_t(k)]) {
            glm::vec3 b = spec_.volumes[size_t(k)].ct;
            glm::vec3 ab = b - a;
            float t = std::clamp(glm::dot(v.attach - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
            glm::vec3 q = a + t * ab;
            float d = glm::length(v.attach - q);
            if (d < bestDistance) {
                bestDistance = d;
                best = q;
            }
            a = b;
        }
        glm::vec3 delta = best - v.cb;
        for (int k = int(i); k >= 0; k = stackNext_[size_t(k)])
            translate(spec_.volumes[size_t(k)], delta);
    }

    for (size_t i = 0; i < n; ++i) {
        if (i != 0 && spec_.volumes[i].kind != VolumeKind::Independent)
            continue;
        float h = 0;
        for (int k = int(i); k >= 0; k = stackNext_[size_t(k)])
            h += spec_.volumes[size_t(k)].height;
        stackHeight_[i] = h;
    }

    // The main trunk grows from the root volume's bottom centre along its axis.
    const Volume& root = spec_.volumes[0];
    int segments = 0;
    for (int k = 0; k >= 0; k = stackNext_[size_t(k)])
        segments += kTrunkSegmentsPerVolume;
    Branch trunk;
    trunk.parent = -1;
    trunk.volume = 0;
    trunk.order = 0;
    trunk.level = 0;
    trunk.trunk = true;
    trunk.length = stackHeight_[0];
    trunk.internode = trunk.length / float(segments);
    trunk.maxNodes = uint16_t(segments + 1);
    trunk.seed = hash64(spec_.seed, 0);
    trunk.firstNode = 0;
    trunk.nodeCount = 1;
    skeleton_.branches.push_back(trunk);
    skeleton_.nodes.resize(trunk.maxNodes);
    skeleton_.nodes[0] = {root.cb, perpendicular(root.axis), 0.0f, 0.0f};

    BranchState st;
    st.rng = Pcg32(trunk.seed);
    st.dir = root.axis;
    st.stackVolume = 0;
    state_.push_back(st);
    trunkOfVolume_[0] = 0;
    plan(0);
}

void TreeGrower::resetSeeds()
{
    // A sketched tree with volumes (docs/sketch-model.md, "Growth volumes on a sketched tree"): no
    // trunks grow and independent volumes are not snapped (there is no grown trunk to snap onto). Every
    // seed branch is a finished branch; the hosts among them (those with a volume) plan their children
    // now, in seed order, as a grown branch of their level plans its own.
    size_t nodes = 0;
    for (const SeedBranch& sb : spec_.seeds)
        nodes += sb.nodes.size();
    skeleton_.nodes.reserve(nodes);
    for (size_t i = 0; i < seedCount_; ++i) {
        const SeedBranch& sb = spec_.seeds[i];
        Branch br;
        br.parent = sb.parent;
        br.volume = sb.volume;
        br.order = sb.level;
        br.level = sb.level;
        br.trunk = false;
        br.growing = false;
        br.firstNode = uint32_t(skeleton_.nodes.size());
        br.nodeCount = br.maxNodes = uint16_t(sb.nodes.size());
        br.length = sb.nodes.back().arc;
        br.internode = sb.nodes.size() > 1 ? br.length / float(sb.nodes.size() - 1) : 0.0f;
        br.seed = hash64(spec_.seed, kSeedBranchStream, uint64_t(i));
        skeleton_.nodes.insert(skeleton_.nodes.end(), sb.nodes.begin(), sb.nodes.end());
        skeleton_.branches.push_back(br);

        BranchState st;
        st.rng = Pcg32(br.seed);
        const glm::vec3 last = sb.nodes.size() > 1 ? sb.nodes.back().position - sb.nodes[sb.nodes.size() - 2].position : kUp;
        st.dir = glm::length(last) > 1e-9f ? glm::normalize(last) : kUp;
        st.forceNext = false;
        state_.push_back(st);
        plan(int(i));
    }
    skeleton_.trunkBaseRadius = spec_.seeds[0].nodes[0].radius;
}

void TreeGrower::plan(int b)
{
    Branch& br = skeleton_.branches[size_t(b)];
    BranchState& st = state_[size_t(b)];
    st.planFirst = uint32_t(plans_.size());

    if (br.trunk) {
        // Algorithm 1: trunk buds take their counts from the volume they sit in. Each stack volume
        // has its own stream, so editing one volume does not reshuffle the others' branches.
        float base = 0;
        int stackIndex = 0;
        for (int k = br.volume; k >= 0; k = stackNext_[size_t(k)], ++stackIndex) {
            const Volume& v = spec_.volumes[size_t(k)];
            const VolumeParams& p = v.params;
            Pcg32 rng(hash64(br.seed, kTrunkVolumeStream + uint64_t(stackIndex)));
            int count = rng.uniformInt(p.firstBuds.min, p.firstBuds.max);
            float azimuth = rng.uniform(0.0f, 2.0f * kPi);
            float lo = base + (k == br.volume ? p.crownStart : 0.0f) * v.height;
            float hi = base + 0.95f * v.height;
            for (int i = 0; i < count; ++i) {
                BudDraw bud = drawBud(rng, p, i, azimuth);
                TrunkBud tb = trunkBud(p, i, count, bud.u, azimuth); // growth/branch_form.h: whorls
                // Child indices are spaced per stack volume so editing one volume's bud count keeps the
                // seeds of the branches in the others.
                plans_.push_back({lerp(lo, hi, tb.fraction), tb.azimuth, bud.angleJitter,
                                  uint32_t(stackIndex) * kChildIndexStride + uint32_t(i)});
            }
            base += v.height;
        }
    } else if (br.volume >= 0) { // (a seed branch outside every volume grows nothing)
        const Volume& v = spec_.volumes[size_t(br.volume)];
        const VolumeParams& p = v.params;
        Pcg32& rng = st.rng;
        int count = 0;
        if (br.level < p.maxLevel) {
            int drawn = rng.uniformInt(p.secondBuds.min, p.secondBuds.max);
            if (br.level <= 1 || br.parent < 0) {
                count = drawn;
            } else {
                // Error diffusion among siblings (tree-gen's fractional counts): the fractional part
                // of 0.6 * secondBuds carries to the next sibling, starting at 0.5.
                BranchState& parentState = state_[size_t(br.parent)];
                float x = kSecondLevelBuds * float(drawn) + parentState.siblingCarry;
                count = int(std::floor(x));
                parentState.siblingCarry = x - float(count);
            }
        }
        float azimuth = rng.uniform(0.0f, 2.0f * kPi);
        for (int i = 0; i < count; ++i) {
            BudDraw bud = drawBud(rng, p, i, azimuth);
            float f = 0.2f + 0.75f * (float(i) + bud.u) / float(count);
            plans_.push_back({f * br.length, azimuth, bud.angleJitter, uint32_t(i)});
        }
    }
    st.planCount = uint32_t(plans_.size()) - st.planFirst;
    st.planNext = 0;
}

int TreeGrower::ownerOfTrunkChild(int trunk, glm::vec3 p) const
{
    // docs/growth_model.md, bud ownership: a branch put out by a trunk takes the last volume, in document order, that
    // contains its attach point, so overlapping volumes grow sub-trees.
    for (size_t i = spec_.volumes.size(); i-- > 0;)
        if (contains(spec_.volumes[i], p, 1e-4f))
            return int(i);
    // Otherwise the stack volume at that height: the last one the point is above the bottom of.
    int owner = skeleton_.branches[size_t(trunk)].volume;
    for (int k = owner; k >= 0; k = stackNext_[size_t(k)])
        if (axialCoords(spec_.volumes[size_t(k)], p).s >= 0.0f)
            owner = k;
    return owner;
}

void TreeGrower::sprout(int parent, const ChildPlan& cp, uint32_t childIndex)
{
    if (int(skeleton_.branches.size()) >= spec_.branchBudget) {
        skeleton_.budgetReached = true;
        return;
    }
    const Branch& pb = skeleton_.branches[size_t(parent)];
    const Node* pn = skeleton_.begin(pb);

    // The attach internode j holds the planned arc: interpolate inside it.
    uint32_t j = 0;
    while (j + 2 < pb.nodeCount && pn[j + 1].arc < cp.arc)
        ++j;
    float span = pn[j + 1].arc - pn[j].arc;
    float t = span > 0 ? std::clamp((cp.arc - pn[j].arc) / span, 0.0f, 1.0f) : 0.0f;
    glm::vec3 start = pn[j].position + t * (pn[j + 1].position - pn[j].position);
    glm::vec3 parentDir = glm::normalize(pn[j + 1].position - pn[j].position);
    glm::vec3 normal = transport(pn[j].normal, parentDir);
    glm::vec3 binormal = glm::cross(parentDir, normal);

    int owner = pb.trunk ? ownerOfTrunkChild(parent, start) : pb.volume;
    const Volume& v = spec_.volumes[size_t(owner)];
    // A seed branch's bud outside its volume does not sprout (its draws were taken all the same, so
    // moving the volume keeps the other buds' seeds and places).
    if (size_t(parent) < seedCount_ && !contains(v, start))
        return;
    const VolumeParams& p = v.params;
    AxialCoords c = axialCoords(v, start);
    float s = std::clamp(c.s, 0.0f, 1.0f);
    float angle = std::clamp(lerp(p.branchAngleBottom, p.branchAngleTop, s) + cp.angleJitter, 0.05f, kPi - 0.05f);

    // Eq. 1's R(phi_i) R(theta_i) v_pr: rotate the parent direction by the branch angle, toward the
    // azimuth measured from the parent's transported normal.
    glm::vec3 radial = std::cos(cp.azimuth) * normal + std::sin(cp.azimuth) * binormal;
    glm::vec3 dir = glm::normalize(std::cos(angle) * parentDir + std::sin(angle) * radial);

    Branch br;
    br.parent = parent;
    br.volume = owner;
    br.order = uint8_t(pb.order + 1);
    br.level = uint8_t(pb.level + 1);
    br.trunk = false;
    if (pb.trunk) {
        // Algorithm 1 made exact: the length that reaches the frustum's wall from the attach point,
        // L = R(s) / (sin theta - (R(1) - R(0)) cos theta / h), less the point's distance from the axis.
        float denom = std::max(std::sin(angle) - (radiusAt(v, 1) - radiusAt(v, 0)) * std::cos(angle) / v.height,
                               kMinWallDenominator);
        float reach = std::max(radiusAt(v, s) - c.radial, 0.1f * radiusAt(v, s));
        br.length = reach / denom;
    } else {
        br.length = p.lengthRatio * (pb.length - kOffsetShortening * cp.arc);
    }
    br.length = std::max(br.length, 0.02f);
    int segments = kSegmentsByLevel[std::min<int>(br.level, 4)];
    br.internode = br.length / float(segments);
    br.maxNodes = uint16_t(segments + 1);
    br.attachArc = cp.arc;
    br.attachNode = j;
    br.seed = hash64(pb.seed, childIndex);
    br.firstNode = uint32_t(skeleton_.nodes.size());
    br.nodeCount = 1;
    skeleton_.nodes.resize(skeleton_.nodes.size() + br.maxNodes);
    skeleton_.nodes[br.firstNode] = {start, transport(parentDir, dir), 0.0f, 0.0f};
    skeleton_.branches[size_t(parent)].childCount++;
    skeleton_.branches.push_back(br);

    BranchState st;
    st.rng = Pcg32(br.seed);
    st.dir = dir;
    st.forceNext = true;
    state_.push_back(st);
    plan(int(skeleton_.branches.size()) - 1);
}

void TreeGrower::sproutIndependent(int volume)
{
    independentStarted_[size_t(volume)] = 1;
    if (int(skeleton_.branches.size()) >= spec_.branchBudget) {
        skeleton_.budgetReached = true;
        return;
    }
    const Volume& v = spec_.volumes[size_t(volume)];
    int hostVolume = v.parent;
    while (spec_.volumes[size_t(hostVolume)].kind == VolumeKind::Stacked && spec_.volumes[size_t(hostVolume)].parent >= 0)
        hostVolume = spec_.volumes[size_t(hostVolume)].parent;
    int host = trunkOfVolume_[size_t(hostVolume)];
    const Branch& hb = skeleton_.branches[size_t(host)];
    const Node* hn = skeleton_.begin(hb);

    // The nearest point of the grown host trunk's polyline to the volume's bottom centre.
    uint32_t bestJ = 0;
    float bestT = 0, bestDistance = INFINITY;
    for (uint32_t j = 0; j + 1 < hb.nodeCount; ++j) {
        glm::vec3 ab = hn[j + 1].position - hn[j].position;
        float t = std::clamp(glm::dot(v.cb - hn[j].position, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
        float d = glm::length(v.cb - (hn[j].position + t * ab));
        if (d < bestDistance) {
            bestDistance = d;
            bestJ = j;
            bestT = t;
        }
    }
    glm::vec3 start = hb.nodeCount >= 2 ? hn[bestJ].position + bestT * (hn[bestJ + 1].position - hn[bestJ].position)
                                        : hn[0].position;

    int segments = 0;
    for (int k = volume; k >= 0; k = stackNext_[size_t(k)])
        segments += kTrunkSegmentsPerVolume;
    Branch br;
    br.parent = host;
    br.volume = volume;
    br.order = uint8_t(hb.order + 1);
    br.level = 0;
    br.trunk = true;
    br.length = stackHeight_[size_t(volume)];
    br.internode = br.length / float(segments);
    br.maxNodes = uint16_t(segments + 1);
    br.attachNode = bestJ;
    br.attachArc = hb.nodeCount >= 2 ? lerp(hn[bestJ].arc, hn[bestJ + 1].arc, bestT) : 0.0f;
    br.seed = hash64(spec_.seed, kIndependentSeed + uint64_t(volume));
    br.firstNode = uint32_t(skeleton_.nodes.size());
    br.nodeCount = 1;
    skeleton_.nodes.resize(skeleton_.nodes.size() + br.maxNodes);
    skeleton_.nodes[br.firstNode] = {start, perpendicular(v.axis), 0.0f, 0.0f};
    skeleton_.branches[size_t(host)].childCount++;
    skeleton_.branches.push_back(br);

    BranchState st;
    st.rng = Pcg32(br.seed);
    st.dir = v.axis;
    st.stackVolume = volume;
    st.forceNext = true;
    state_.push_back(st);
    trunkOfVolume_[size_t(volume)] = int(skeleton_.branches.size()) - 1;
    plan(int(skeleton_.branches.size()) - 1);
}

TreeGrower::Grew TreeGrower::growInternode(int b)
{
    Grew outcome = Grew::More;
    Branch& br = skeleton_.branches[size_t(b)];
    BranchState& st = state_[size_t(b)];
    Node* nodes = skeleton_.nodes.data() + br.firstNode;
    const Node& last = nodes[br.nodeCount - 1];
    const glm::vec3 pi = last.position;
    const float l = br.internode;
    const Volume* v = &spec_.volumes[size_t(br.trunk ? st.stackVolume : br.volume)];
    const VolumeParams& p = v->params;

    // Kim 2013, Eq. 1: candidate bud p_c = p_i + l d, plus omega l (e_s + e_g) on a branch's first
    // internode (and on a trunk's first internode in each volume), omega = 1 / (a0 + a1 d_trunk).
    glm::vec3 pc = pi + l * st.dir;
    if (st.forceNext) {
        float omega = 1.0f / (p.forceA0 + p.forceA1 * float(br.order));
        pc += omega * l * (v->slopeForce + v->offsetForce);
        st.forceNext = false;
    }

    // A random point q of the growth space: a cylinder from p_c along the candidate direction.
    glm::vec3 g = pc - pi;
    float gl = glm::length(g);
    g = gl > 1e-9f ? g / gl : st.dir;
    float u1 = st.rng.uniform();
    float u2 = st.rng.uniform();
    float u3 = st.rng.uniform();
    glm::vec3 e1 = perpendicular(g);
    glm::vec3 e2 = glm::cross(g, e1);
    float spaceRadius = (br.trunk ? kTrunkSpaceRadius : kSpaceRadius) * l * std::sqrt(u2);
    float phi = 2.0f * kPi * u3;
    glm::vec3 q = pc + g * (kSpaceLength * l * u1) + spaceRadius * (std::cos(phi) * e1 + std::sin(phi) * e2);

    glm::vec3 toward = glm::normalize(q - pi);
    glm::vec3 dir;
    if (br.trunk) {
        int top = st.stackVolume;
        while (stackNext_[size_t(top)] >= 0)
            top = stackNext_[size_t(top)];
        glm::vec3 aim = spec_.volumes[size_t(top)].ct - pi;
        float al = glm::length(aim);
        dir = glm::normalize(toward + (al > 1e-6f ? trunkAim(p, kTrunkAim) * aim / al : glm::vec3(0))); // branch_form.h
    } else {
        dir = glm::normalize(toward + l * (p.gravitropism * kUp + p.phototropism * spec_.lightDirection));
    }
    glm::vec3 pnew = pi + l * dir;

    // Containment: a trunk passes from one stack volume into the next through the top cap.
    AxialCoords c = axialCoords(*v, pnew);
    if (br.trunk) {
        if (c.s > 1.0f) {
            int next = stackNext_[size_t(st.stackVolume)];
            if (next < 0) {
                // The trunk ends on its stack's top cap (ours): the last internode is cut there, so a
                // trunk always reaches the top it aims at.
                float alongFrom = glm::dot(pi - v->cb, v->axis);
                float alongTo = c.s * v->height;
                float t = (v->height - alongFrom) / std::max(alongTo - alongFrom, 1e-9f);
                if (t * l < kMinStep * l)
                    return Grew::Stopped;
                pnew = pi + t * (pnew - pi);
                c = axialCoords(*v, pnew);
                c.s = std::min(c.s, 1.0f);
                outcome = Grew::Last;
            } else {
                st.stackVolume = next;
            st.forceNext = true;
                v = &spec_.volumes[size_t(next)];
                c = axialCoords(*v, pnew);
            }
        }
        if (c.s < 0.0f && st.stackVolume == br.volume)
            return Grew::Stopped;
    } else if (c.s < 0.0f) {
        return Grew::Stopped;
    } else if (c.s > 1.0f) {
        // A shoot that reaches the top cap slides along it (ours; a first plan stopped it there): a wide
        // top then fills out instead of ending in stubs, and the shortness rule below still stops it.
        pnew -= v->axis * ((c.s - kCapClamp) * v->height);
        c = axialCoords(*v, pnew);
        if (glm::length(pnew - pi) < kMinStep * l)
            return Grew::Stopped;
    }
    float s = std::clamp(c.s, 0.0f, 1.0f);
    float wall = radiusAt(*v, s);
    if (c.radial > wall) {
        glm::vec3 onAxis = v->cb + v->axis * (c.s * v->height);
        glm::vec3 out = pnew - onAxis;
        pnew = onAxis + out * (kWallClamp * wall / c.radial);
        if (glm::length(pnew - pi) < kMinStep * l)
            return Grew::Stopped;
    }

    glm::vec3 step = pnew - pi;
    float stepLength = glm::length(step);
    if (stepLength < 1e-7f)
        return Grew::Stopped;
    glm::vec3 tangent = step / stepLength;
    nodes[br.nodeCount] = {pnew, transport(last.normal, tangent), last.arc + stepLength, 0.0f};
    br.nodeCount++;
    st.dir = tangent;
    return br.nodeCount >= br.maxNodes ? Grew::Last : outcome;
}

bool TreeGrower::step()
{
    bool changed = false;
    const size_t existing = skeleton_.branches.size();

    for (size_t b = 0; b < existing; ++b) {
        Branch& br = skeleton_.branches[b];
        if (!br.growing)
            continue;
        Grew g = growInternode(int(b));
        br.growing = g == Grew::More;
        changed = true;
    }

    // Children whose attach internode now exists sprout, in branch and plan order, and grow from the
    // next step on.
    for (size_t b = 0; b < existing && !skeleton_.budgetReached; ++b) {
        BranchState& st = state_[b];
        if (st.planNext >= st.planCount)
            continue;
        const Branch& br = skeleton_.branches[b];
        if (br.nodeCount < 2)
            continue;
        float grown = skeleton_.nodes[br.firstNode + br.nodeCount - 1].arc;
        while (state_[b].planNext < state_[b].planCount && !skeleton_.budgetReached) {
            BranchState& s = state_[b];
            ChildPlan cp = plans_[s.planFirst + s.planNext];
            if (cp.arc > grown)
                break;
            s.planNext++;
            sprout(int(b), cp, cp.childIndex);
            changed = true;
        }
    }

    // Algorithm 2: an independent volume's sub-trunk starts once its host trunk has finished.
    for (size_t i = 1; i < spec_.volumes.size() && !skeleton_.budgetReached; ++i) {
        const Volume& v = spec_.volumes[i];
        if (v.kind != VolumeKind::Independent || independentStarted_[i])
            continue;
        int hostVolume = v.parent;
        while (spec_.volumes[size_t(hostVolume)].kind == VolumeKind::Stacked && spec_.volumes[size_t(hostVolume)].parent >= 0)
            hostVolume = spec_.volumes[size_t(hostVolume)].parent;
        int host = trunkOfVolume_[size_t(hostVolume)];
        if (host < 0 || skeleton_.branches[size_t(host)].growing)
            continue;
        sproutIndependent(int(i));
        changed = true;
    }

    if (changed)
        skeleton_.steps++;
    return changed;
}

void TreeGrower::computeRadii()
{
    if (seedCount_ > 0) {
        computeGrownRadii();
        return;
    }
    pipeRadii(skeleton_, spec_); // growth/pipe_model.h
}

void TreeGrower::computeGrownRadii()
{
    // Seed branches keep their sketched radii. Grown branches follow the pipe model among themselves
    // (tips equal, r_parent^2 = sum r_child^2); the tip radius is the largest that keeps every grown
    // branch on a seed branch at most kHostShare times that branch's radius at its attach node.
    std::vector<Node>& nodes = skeleton_.nodes;
    const size_t n = skeleton_.branches.size();
    for (size_t b = seedCount_; b < n; ++b) {
        const Branch& br = skeleton_.branches[b];
        for (uint32_t j = 0; j < br.nodeCount; ++j)
            nodes[br.firstNode + j].radius = 0.0f;
    }
    float tipRadius = INFINITY;
    for (size_t b = n; b-- > seedCount_;) {
        const Branch& br = skeleton_.branches[b];
        Node* nd = nodes.data() + br.firstNode;
        nd[br.nodeCount - 1].radius += 1.0f;
        for (uint32_t j = br.nodeCount - 1; j-- > 0;)
            nd[j].radius += nd[j + 1].radius;
        const Branch& pb = skeleton_.branches[size_t(br.parent)];
        if (size_t(br.parent) >= seedCount_)
            nodes[pb.firstNode + br.attachNode].radius += nd[0].radius;
        else
            tipRadius = std::min(tipRadius, kHostShare * nodes[pb.firstNode + br.attachNode].radius / std::sqrt(nd[0].radius));
    }
    for (size_t b = seedCount_; b < n; ++b) {
        const Branch& br = skeleton_.branches[b];
        for (uint32_t j = 0; j < br.nodeCount; ++j)
            nodes[br.firstNode + j].radius = tipRadius * std::sqrt(nodes[br.firstNode + j].radius);
    }
}

const Skeleton& TreeGrower::grow(int maxSteps)
{
    while (maxSteps < 0 || skeleton_.steps < maxSteps)
        if (!step())
            break;
    computeRadii();
    return skeleton_;
}

Skeleton growSkeleton(const TreeSpec& spec, int maxSteps)
{
    TreeGrower grower;
    grower.reset(spec);
    grower.grow(maxSteps);
    return grower.skeleton();
}

} // namespace growth
