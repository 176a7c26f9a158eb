#include "edit_command.h"

#include "brush_commands.h"
#include "expand.h"
#include "paint.h"
#include "overloaded.h"
#include "scene_load.h"
#include "species_commands.h"
#include "terrain.h"
#include "look_commands.h"
#include "terrain_commands.h"
#include "understory_commands.h"
#include "weather_commands.h"

#include "growth/sketch/sketch_camera.h"
#include "growth/sketch/leaf_shape.h"
#include "growth/sketch/sketch_edit.h"

#include <algorithm>
#include <cmath>

namespace scene {
namespace {

void add(Vec3& p, const Vec3& d)
{
    for (int i = 0; i < 3; ++i)
        p[size_t(i)] += d[size_t(i)];
}

constexpr const char* kSketchOpNames[] = {"sketchBranch", "stroke", "spread", "predict", "pick", "propagate",
                                          "sketchLeaves", "sketchTwig", "envelope", "sketchLeafShape"};

} // namespace

sketch::SketchCamera treeLocalSketchCamera(const Scene& scene, const Tree& tree, const sketch::SketchCamera& world)
{
    glm::dvec3 base(tree.position[0],
                    double(terrainHeight(scene, float(tree.position[0]), float(tree.position[1]))), tree.position[1]);
    double rotation = tree.rotation ? double(float(*tree.rotation * (3.14159265358979323846 / 180.0))) : 0.0;
    sketch::SketchCamera local = sketch::treeLocalCamera(world, base, rotation);
    double scale = tree.scale ? *tree.scale : 1.0;
    local.position /= scale;
    local.target /= scale;
    return local;
}

namespace {

sketch::EditResult runSketchOp(const Scene& scene, Tree& tree, const SketchEdit& c)
{
    sketch::SketchTree& t = *tree.sketch;
    std::optional<sketch::SketchCamera> cam;
    if (c.camera)
        cam = treeLocalSketchCamera(scene, tree, *c.camera);
    auto needCamera = [&]() -> sketch::EditResult { return {false, "camera", "this operation needs a camera"}; };
    switch (c.op) {
    case SketchOp::Branch:
        return cam ? sketch::sketchBranch(t, *cam, c.left, c.right) : needCamera();
    case SketchOp::Stroke:
        return cam ? sketch::applyStroke(t, *cam, c.points) : needCamera();
    case SketchOp::Spread:
        if (c.rule)
            t.spreadRule = *c.rule;
        return sketch::spreadTree(t, cam);
    case SketchOp::Predict:
        return sketch::predict(t, c.branch, treeSeed(scene, tree));
    case SketchOp::Pick:
        if (c.points.empty())
            return sketch::pick(t, c.branches);
        return cam ? sketch::pickLasso(t, *cam, c.points) : needCamera();
    case SketchOp::Propagate:
        return sketch::propagate(t, c.branch);
    case SketchOp::Leaves: {
        std::vector<double> blade = t.leaves ? t.leaves->blade : std::vector<double>{};
        t.leaves = c.leaves;
        t.leaves->blade = std::move(blade); // a drawn leaf shape stays
        return {};
    }
    case SketchOp::LeafShape: {
        // Only the stroke's 2D shape matters: no camera. A tree without leaves gets the default ones.
        std::optional<std::vector<double>> blade = sketch::bladeProfile(c.points);
        if (!blade)
            return {false, "points", "the leaf shape has no length or no width"};
        if (!t.leaves)
            t.leaves = sketch::SketchLeaves{};
        t.leaves->blade = std::move(*blade);
        return {};
    }
    case SketchOp::Twig:
        return cam ? sketch::sketchTwig(t, *cam, c.points) : needCamera();
    case SketchOp::Envelope:
        return cam ? sketch::fitEnvelope(t, *cam, c.points) : needCamera();
    }
    return {false, "op", "unknown sketch operation"};
}

void setParams(GrowthParams& g, const GrowthParams& from, uint32_t fields)
{
    for (const GrowthParam& row : growthParams())
        if (fields & row.bit())
            row.copy(g, from);
}

class Applier {
public:
    Applier(Scene& scene, const ApplyOptions& options) : scene_(scene), options_(options) {}

    ApplyResult run(const Command& command)
    {
        if (std::optional<uint32_t> tree = commandTree(command))
            result_.touched = {*tree};
        else
            result_.wholeScene = true;
        result_.ok = std::visit(Overloaded{
                                    [&](const SetVolume& c) { return setVolume(c); },
                                    [&](const MoveVolume& c) { return moveVolume(c); },
                                    [&](const SetVolumeParams& c) { return setVolumeParams(c); },
                                    [&](const AddVolume& c) { return addVolume(c); },
                                    [&](const DeleteVolume& c) { return deleteVolume(c); },
                                    [&](const SetTreeSeed& c) { return setTreeSeed(c); },
                                    [&](const AddTree& c) { return addTree(c); },
                                    [&](const DeleteTree& c) { return deleteTree(c); },
                                    [&](const SketchEdit& c) { return sketchEdit(c); },
                                    [&](const SetTerrain& c) { return done(detail::setTerrain(scene_, c, result_.revert)); },
                                    [&](const TerrainStroke& c) { return done(detail::terrainStroke(scene_, c, result_.revert)); },
                                    [&](const AddSpecies& c) { return applySpecies(scene_, c, options_, result_); },
                                    [&](const SetSpecies& c) { return applySpecies(scene_, c, options_, result_); },
                                    [&](const RenameSpecies& c) { return applySpecies(scene_, c, options_, result_); },
                                    [&](const DeleteSpecies& c) { return applySpecies(scene_, c, options_, result_); },
                                    [&](const DeriveSpecies& c) { return applySpecies(scene_, c, options_, result_); },
                                    [&](const BrushStroke& c) { return detail::applyBrushStroke(scene_, c, options_, result_); },
                                    [&](const PlaceTree& c) { return detail::applyPlaceTree(scene_, c, options_, result_); },
                                    [&](const SetUnderstoryLayer& c) { return done(detail::setUnderstoryLayer(scene_, c, result_.revert)); },
                                    [&](const DeleteUnderstoryLayer& c) { return done(detail::deleteUnderstoryLayer(scene_, c, result_.revert)); },
                                    [&](const UnderstoryStroke& c) { return done(detail::understoryStroke(scene_, c, result_.revert)); },
                                    [&](const SetSeason& c) { return done(detail::setSeason(scene_, c, result_.revert)); },
                                    [&](const SetWind& c) { return done(detail::setWind(scene_, c, result_.revert)); },
                                    [&](const SetSky& c) { return done(detail::setSky(scene_, c, result_.revert)); },
                                },
                                command);
        if (!result_.ok)
            result_.revert.steps.clear();
        return std::move(result_);
    }

private:
    // The tree being edited, made unique, and where it goes back.
    struct Editing {
        Tree tree;
        int treeIndex = -1; // its slot in scene.trees, or -1 when it is a scattered tree
        int scatter = -1;   // the scatter to exclude it from when it is one
        int stroke = -1;    // the paint stroke to exclude it from when it is a painted tree
    };

    bool fail(const std::string& field, std::string reason)
    {
        result_.error = {options_.file, options_.pointer + field, std::move(reason)};
        return false;
    }

    // A command applied in its own file (terrain_commands.h): true, or its failure reported.
    bool done(const std::optional<detail::CommandFailure>& failure)
    {
        return failure ? fail(failure->field, failure->reason) : true;
    }

    std::optional<Editing> begin(uint32_t id)
    {
        UniqueTreeResult u = uniqueTree(scene_, id);
        if (!u.tree) {
            fail("/tree", u.errors.empty() ? "no tree with id " + std::to_string(id) : u.errors[0].reason);
            return std::nullopt;
        }
        return Editing{std::move(*u.tree), u.treeIndex, u.scatter, u.stroke};
    }

    bool volumeIndex(const Tree& t, int volume)
    {
        if (volume >= 0 && size_t(volume) < t.volumes.size())
            return true;
        return fail("/volume", "tree " + std::to_string(t.id) + " has no volume " + std::to_string(volume) + " (it has " +
                                   std::to_string(t.volumes.size()) + ")");
    }

    // Checks the edited tree with the loader's rules and puts it into the Document.
    bool commit(Editing& e)
    {
        size_t slot = e.treeIndex >= 0 ? size_t(e.treeIndex) : scene_.trees.size();
        TreeCheck check = checkTree(scene_, e.tree, options_.file, "/trees/" + std::to_string(slot));
        if (!check.tree) {
            std::string reason = "tree " + std::to_string(e.tree.id) + " would be invalid: " + check.errors[0].pointer +
                                 ": " + check.errors[0].reason;
            if (check.errors.size() > 1)
                reason += " (and " + std::to_string(check.errors.size() - 1) + " more)";
            return fail("", reason);
        }
        if (e.treeIndex >= 0) {
            result_.revert.steps.push_back({Revert::Step::Kind::RestoreTree, slot, std::move(scene_.trees[slot]), {}, {}});
            scene_.trees[slot] = std::move(*check.tree);
            return true;
        }
        if (e.scatter >= 0)
            exclude(size_t(e.scatter), e.tree.id);
        if (e.stroke >= 0)
            detail::excludeFromStroke(scene_, size_t(e.stroke), e.tree.id, result_.revert);
        scene_.trees.push_back(std::move(*check.tree));
        result_.revert.steps.push_back({Revert::Step::Kind::RemoveTree, slot, {}, {}, {}});
        return true;
    }

    void exclude(size_t scatter, uint32_t id)
    {
        std::vector<uint32_t>& ex = scene_.scatter[scatter].exclude;
        result_.revert.steps.push_back({Revert::Step::Kind::RestoreExclude, scatter, {}, ex, {}});
        ex.insert(std::lower_bound(ex.begin(), ex.end(), id), id);
    }

    bool setVolume(const SetVolume& c)
    {
        std::optional<Editing> e = begin(c.tree);
        if (!e || !volumeIndex(e->tree, c.volume))
            return false;
        e->tree.volumes[size_t(c.volume)].shape = c.shape;
        return commit(*e);
    }

    bool moveVolume(const MoveVolume& c)
    {
        std::optional<Editing> e = begin(c.tree);
        if (!e || !volumeIndex(e->tree, c.volume))
            return false;
        Volume& v = e->tree.volumes[size_t(c.volume)];
        if (auto* f = std::get_if<Frustum>(&v.shape)) {
            add(f->cb, c.delta);
            add(f->ct, c.delta);
        } else {
            Lines& l = std::get<Lines>(v.shape);
            for (Vec3& p : l.bottom)
                add(p, c.delta);
            for (Vec3& p : l.top)
                add(p, c.delta);
        }
        if (v.attach)
            add(*v.attach, c.delta);
        return commit(*e);
    }

    bool setVolumeParams(const SetVolumeParams& c)
    {
        if (c.fields == 0 || (c.fields & ~kAllParamFields) != 0)
            return fail("/params", "names no growth parameter to set");
        for (const GrowthParam& row : growthParams()) {
            const ConstParamRef value = row.get(c.params);
            const auto* range = std::get_if<const Range*>(&value);
            if ((c.fields & row.bit()) && range && (*range)->min != (*range)->max)
                return fail("/params", "a volume's tropisms are single values, not ranges");
        }
        std::optional<Editing> e = begin(c.tree);
        if (!e || !volumeIndex(e->tree, c.volume))
            return false;
        setParams(e->tree.volumes[size_t(c.volume)].params, c.params, c.fields);
        return commit(*e);
    }

    bool addVolume(const AddVolume& c)
    {
        std::optional<Editing> e = begin(c.tree);
        if (!e)
            return false;
        e->tree.volumes.push_back(c.volume);
        return commit(*e);
    }

    bool deleteVolume(const DeleteVolume& c)
    {
        std::optional<Editing> e = begin(c.tree);
        if (!e || !volumeIndex(e->tree, c.volume))
            return false;
        if (c.volume == 0)
            return fail("/volume", "volume 0 is the root of tree " + std::to_string(c.tree) + ": delete the tree instead");
        std::vector<Volume>& vs = e->tree.volumes;
        // Parents come before children, so one pass marks the whole subtree.
        std::vector<int> newIndex(vs.size(), -1);
        std::vector<bool> gone(vs.size(), false);
        std::vector<Volume> kept;
        for (size_t i = 0; i < vs.size(); ++i) {
            gone[i] = int(i) == c.volume || (vs[i].parent >= 0 && gone[size_t(vs[i].parent)]);
            if (gone[i])
                continue;
            newIndex[i] = int(kept.size());
            kept.push_back(vs[i]);
            if (kept.back().parent >= 0)
                kept.back().parent = newIndex[size_t(vs[i].parent)];
        }
        vs = std::move(kept);
        return commit(*e);
    }

    bool setTreeSeed(const SetTreeSeed& c)
    {
        std::optional<Editing> e = begin(c.tree);
        if (!e)
            return false;
        e->tree.seed = c.seed;
        return commit(*e);
    }

    bool addTree(const AddTree& c)
    {
        if (idTaken(scene_, c.tree.id))
            return fail("/tree/id", "tree id " + std::to_string(c.tree.id) + " is taken");
        Editing e{c.tree, -1, -1, -1};
        return commit(e);
    }

    bool deleteTree(const DeleteTree& c)
    {
        for (size_t i = 0; i < scene_.trees.size(); ++i) {
            if (scene_.trees[i].id != c.tree)
                continue;
            result_.revert.steps.push_back({Revert::Step::Kind::InsertTree, i, std::move(scene_.trees[i]), {}, {}});
            scene_.trees.erase(scene_.trees.begin() + std::ptrdiff_t(i));
            return true;
        }
        if (!hasTree(scene_, c.tree))
            return fail("/tree", "no tree with id " + std::to_string(c.tree));
        for (size_t i = 0; i < scene_.scatter.size(); ++i) {
            const Scatter& sc = scene_.scatter[i];
            if (sc.count > 0 && c.tree >= sc.firstId && uint64_t(c.tree) < uint64_t(sc.firstId) + uint64_t(sc.count)) {
                exclude(i, c.tree);
                return true;
            }
        }
        if (int s = detail::strokeOf(scene_, c.tree); s >= 0) {
            detail::excludeFromStroke(scene_, size_t(s), c.tree, result_.revert);
            return true;
        }
        return fail("/tree", "no tree with id " + std::to_string(c.tree));
    }

    bool sketchEdit(const SketchEdit& c)
    {
        std::optional<Editing> e = begin(c.tree);
        if (!e)
            return false;
        if (!e->tree.sketch)
            return fail("/tree", "tree " + std::to_string(c.tree) + " is not a sketched tree (add one with addTree and \"sketch\": {})");
        sketch::EditResult r = runSketchOp(scene_, e->tree, c);
        if (!r.ok)
            return fail(r.field.empty() ? "" : "/" + r.field, r.error);
        return commit(*e);
    }

    Scene& scene_;
    const ApplyOptions& options_;
    ApplyResult result_;
};

} // namespace

const char* commandName(const Command& command)
{
    return std::visit(Overloaded{
                          [](const SetVolume&) { return "setVolume"; },
                          [](const MoveVolume&) { return "moveVolume"; },
                          [](const SetVolumeParams&) { return "setVolumeParams"; },
                          [](const AddVolume&) { return "addVolume"; },
                          [](const DeleteVolume&) { return "deleteVolume"; },
                          [](const SetTreeSeed&) { return "setTreeSeed"; },
                          [](const AddTree&) { return "addTree"; },
                          [](const DeleteTree&) { return "deleteTree"; },
                          [](const SketchEdit& c) { return sketchOpName(c.op); },
                          [](const SetTerrain&) { return "setTerrain"; },
                          [](const TerrainStroke&) { return "terrainStroke"; },
                          [](const AddSpecies&) { return "addSpecies"; },
                          [](const SetSpecies&) { return "setSpecies"; },
                          [](const RenameSpecies&) { return "renameSpecies"; },
                          [](const DeleteSpecies&) { return "deleteSpecies"; },
                          [](const DeriveSpecies&) { return "deriveSpecies"; },
                          [](const BrushStroke&) { return "brushStroke"; },
                          [](const PlaceTree&) { return "placeTree"; },
                          [](const SetUnderstoryLayer&) { return "setUnderstoryLayer"; },
                          [](const DeleteUnderstoryLayer&) { return "deleteUnderstoryLayer"; },
                          [](const UnderstoryStroke&) { return "understoryStroke"; },
                          [](const SetSeason&) { return "setSeason"; },
                          [](const SetWind&) { return "setWind"; },
                          [](const SetSky&) { return "setSky"; },
                      },
                      command);
}

static_assert(std::size(kSketchOpNames) == size_t(SketchOp::LeafShape) + 1, "one name per SketchOp");

const char* sketchOpName(SketchOp op) { return kSketchOpNames[int(op)]; }

std::optional<uint32_t> commandTree(const Command& command)
{
    return std::visit(Overloaded{
                          [](const AddTree& c) -> std::optional<uint32_t> { return c.tree.id; },
                          [](const SetTerrain&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const TerrainStroke&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const SetUnderstoryLayer&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const DeleteUnderstoryLayer&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const UnderstoryStroke&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const SetSeason&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const SetWind&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const SetSky&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const BrushStroke&) -> std::optional<uint32_t> { return std::nullopt; },
                          [](const auto& c) -> std::optional<uint32_t> {
                              if constexpr (isSpeciesCommand<std::decay_t<decltype(c)>>)
                                  return std::nullopt; // scene-wide (deriveSpecies changes no tree)
                              else
                                  return c.tree;
                          },
                      },
                      command);
}

ApplyResult applyCommand(Scene& scene, const Command& command, const ApplyOptions& options)
{
    return Applier(scene, options).run(command);
}

void revert(Scene& scene, const Revert& r)
{
    for (auto it = r.steps.rbegin(); it != r.steps.rend(); ++it) {
        const Revert::Step& s = *it;
        switch (s.kind) {
        case Revert::Step::Kind::RestoreTree:
            scene.trees[s.index] = s.tree;
            break;
        case Revert::Step::Kind::RemoveTree:
            scene.trees.erase(scene.trees.begin() + std::ptrdiff_t(s.index));
            break;
        case Revert::Step::Kind::InsertTree:
            scene.trees.insert(scene.trees.begin() + std::ptrdiff_t(s.index), s.tree);
            break;
        case Revert::Step::Kind::RestoreExclude:
            scene.scatter[s.index].exclude = s.exclude;
            break;
        case Revert::Step::Kind::Restore:
            s.restore(scene);
            break;
        }
    }
}

} // namespace scene
