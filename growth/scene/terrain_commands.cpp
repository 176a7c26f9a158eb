#include "terrain_commands.h"

#include "expand.h"
#include "scene_load.h"
#include "scene_save.h"
#include "terrain.h"
#include "terrain_json.h"
#include "understory_json.h"

#include <utility>

namespace scene::detail {
namespace {

CommandFailure failure(std::string field, std::string reason) { return {std::move(field), std::move(reason)}; }

// The terrain's values as the loader checks them (ranges, non-finite numbers, counts), by writing them
// as the saver would and reading them back; pointers are the setTerrain command's keys.
std::optional<CommandFailure> checkValues(const Terrain& t)
{
    std::vector<LoadError> errors;
    Reader r("", errors);
    Terrain back;
    readTerrain(r, Json(terrainJson(t)), "", back);
    if (!errors.empty())
        return failure(errors[0].pointer, "the terrain would be invalid: " + errors[0].reason);
    if (!(back == t))
        return failure("", "the terrain would not save and load back unchanged");
    return std::nullopt;
}

// Whether the Document still holds together on `scene`'s (new) terrain: every explicit tree on it (the
// loader's rule, onTerrain()), and what the loader and expansion check of the scatters (areas on the
// terrain, counts that fit and can be placed), on the Document without its explicit trees.
std::optional<CommandFailure> checkPlacement(Scene& scene)
{
    const Terrain& t = scene.terrain;
    const std::string extent = num(t.size[0]) + " x " + num(t.size[1]) + " m";
    for (const Tree& tree : scene.trees)
        if (!onTerrain(t, tree.position[0], tree.position[1]))
            return failure("/size", "tree " + std::to_string(tree.id) + " at (" + num(tree.position[0]) + ", " +
                                        num(tree.position[1]) + ") would be off the " + extent +
                                        " terrain: move or delete it first");
    if (scene.scatter.empty())
        return std::nullopt;
    std::vector<Tree> trees = std::move(scene.trees);
    Scene rest = scene;
    scene.trees = std::move(trees);
    for (Species& s : rest.species)
        s.preset.reset(); // written in full, so the check needs no preset file
    LoadResult loaded = parseScene(serializeScene(rest), "");
    if (!loaded.errors.empty())
        return failure("/size", "on the " + extent + " terrain " + loaded.errors[0].pointer + " would be invalid: " +
                                    loaded.errors[0].reason);
    ExpandResult expanded = expandScene(rest);
    if (!expanded.errors.empty())
        return failure("/size", "on the " + extent + " terrain " + expanded.errors[0].pointer + " " +
                                    expanded.errors[0].reason);
    return std::nullopt;
}

void restoreStep(Revert& revert, Terrain old)
{
    revert.steps.push_back({Revert::Step::Kind::Restore, 0, {}, {}, [old = std::move(old)](Scene& s) { s.terrain = old; }});
}

} // namespace

std::optional<CommandFailure> setTerrain(Scene& scene, const SetTerrain& c, Revert& revert)
{
    if (!c.size && !c.height && !c.featureSize && !c.resolution && !c.seed)
        return failure("", "names no terrain field to set");
    Terrain t = scene.terrain;
    t.size = c.size.value_or(t.size);
    t.height = c.height.value_or(t.height);
    t.featureSize = c.featureSize.value_or(t.featureSize);
    t.resolution = c.resolution.value_or(t.resolution);
    if (c.seed)
        t.seed = c.seed;
    if (std::optional<CommandFailure> f = checkValues(t))
        return f;
    if (std::optional<std::string> bound = tuftBoundError(scene.understory, t)) // a larger terrain, more tufts
        return failure("/size", *bound);
    Terrain old = std::exchange(scene.terrain, std::move(t));
    if (c.size && scene.terrain.size != old.size)
        if (std::optional<CommandFailure> f = checkPlacement(scene)) {
            scene.terrain = std::move(old);
            return f;
        }
    restoreStep(revert, std::move(old));
    return std::nullopt;
}

std::optional<CommandFailure> terrainStroke(Scene& scene, const TerrainStroke& c, Revert& revert)
{
    if (scene.terrain.edits.size() >= kMaxTerrainEdits)
        return failure("", "the terrain has " + std::to_string(kMaxTerrainEdits) + " edits, the most it may have");
    std::vector<LoadError> errors;
    Reader r("", errors);
    TerrainEdit back;
    readTerrainEdit(r, Json(terrainEditJson(c.edit)), "/edit", back);
    if (!errors.empty())
        return failure(errors[0].pointer, errors[0].reason);
    if (!(back == c.edit))
        return failure("/edit", "the edit would not save and load back unchanged");
    // Undone by dropping the last edit (revert() is given the Document this returned), so an undo step
    // does not hold a copy of every stroke before it.
    revert.steps.push_back({Revert::Step::Kind::Restore, 0, {}, {}, [](Scene& s) { s.terrain.edits.pop_back(); }});
    scene.terrain.edits.push_back(c.edit);
    return std::nullopt;
}

} // namespace scene::detail
