// Edit commands on the scene Document (docs/architecture.md, "Every edit is a command"): every change the
// window or a replay script makes is one of these values, applied through applyCommand() and undone with
// its Revert.
//
// Commands name trees by id and volumes by their index in the tree's list. Editing a tree that has no
// volumes of its own (a scattered tree, or an explicit tree given only a species) first makes it
// unique: it becomes an explicit tree holding exactly the volumes expansion gave it (uniqueTree() in
// expand.h; a scattered one is listed in its scatter's "exclude"), so the edit changes that tree alone
// and every other tree grows as before. To add a command: a struct below, a member of Command, a case
// in applyCommand() (edit_command.cpp) and in the JSON reader and writer (command_json.cpp).
#pragma once

#include "growth_param_table.h"
#include "load_error.h"
#include "scene.h"

#include <glm/vec2.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace scene {

// A volume's new shape, in either form (tree-local metres); its kind, parent, attach point and growth
// parameters stay.
struct SetVolume {
    uint32_t tree = 0;
    int volume = 0;
    std::variant<Frustum, Lines> shape;
    bool operator==(const SetVolume&) const = default;
};

// Translates a volume (centres or drawn end points, and an independent volume's attach point) by delta
// metres. Only this volume moves: a volume stacked on it still starts at its top (stacking aligns it)
// and keeps its own top; an independent child keeps its attach point.
struct MoveVolume {
    uint32_t tree = 0;
    int volume = 0;
    Vec3 delta = {0, 0, 0};
    bool operator==(const MoveVolume&) const = default;
};

// Sets the fields of `params` named in `fields` (ParamField bits) on one volume; the others stay.
// Tropisms are fixed values in a volume: give min == max.
struct SetVolumeParams {
    uint32_t tree = 0;
    int volume = 0;
    GrowthParams params;
    uint32_t fields = 0; // ParamField bits, non-zero
    bool operator==(const SetVolumeParams&) const = default;
};

// Appends a volume to a tree (it gets index volumes.size()): stacked on `parent` (which must not have a
// stacked child yet) or independent, growing from `parent`'s trunk at `attach`.
struct AddVolume {
    uint32_t tree = 0;
    Volume volume;
    bool operator==(const AddVolume&) const = default;
};

// Deletes a volume and, with it, every volume that depends on it (its stacked and independent children,
// their children, ...): a volume cannot lose its parent. Later volumes move down to close the gaps and
// parents are renumbered. The root (volume 0) cannot be deleted: delete the tree instead.
struct DeleteVolume {
    uint32_t tree = 0;
    int volume = 0;
    bool operator==(const DeleteVolume&) const = default;
};

// Gives a tree its own seed (growth randomness; a made-unique tree keeps its volumes).
struct SetTreeSeed {
    uint32_t tree = 0;
    uint64_t seed = 0;
    bool operator==(const SetTreeSeed&) const = default;
};

// Appends an explicit tree; its id must be free (no explicit tree, no scattered tree not excluded).
struct AddTree {
    Tree tree;
    bool operator==(const AddTree&) const = default;
};

// Removes a tree: an explicit tree leaves the list, a scattered one joins its scatter's "exclude".
struct DeleteTree {
    uint32_t tree = 0;
    bool operator==(const DeleteTree&) const = default;
};

// Appends a brush stroke to the scene's paint list (scenes/README.md, "Painting"): a scene-wide command.
// A paint stroke's ids (firstId .. firstId + paintDarts() - 1) must be free.
struct BrushStroke {
    Stroke stroke;
    bool operator==(const BrushStroke&) const = default;
};

// Moves, turns or scales one tree (at least one of the three given). A scattered or painted tree first
// becomes an explicit tree of its species where it stands (explicitTreeOf() in paint.h; excluded from
// its scatter or stroke), so it keeps growing from its species and seed.
struct PlaceTree {
    uint32_t tree = 0;
    std::optional<Vec2> position; // world [x, z] metres, on the terrain
    std::optional<double> rotation; // degrees, [-360, 360]
    std::optional<double> scale;    // (0, 100]
    bool operator==(const PlaceTree&) const = default;
};

// A sketch operation on a sketched tree (growth/sketch/sketch_edit.h; scenes/README.md, "Sketch
// commands"). Cameras are in world metres and strokes in that camera's pixels, exactly what the window
// saw, so replaying a logged drawing gives the same tree. Which fields an op reads: kSketchOps in
// edit_command.cpp and the script reader.
enum class SketchOp : uint8_t { Branch, Stroke, Spread, Predict, Pick, Propagate, Leaves, Twig, Envelope, LeafShape };

struct SketchEdit {
    uint32_t tree = 0;
    SketchOp op = SketchOp::Branch;
    std::optional<sketch::SketchCamera> camera; // Branch, Stroke, Twig, Envelope, a lasso Pick; Spread optionally
    std::vector<glm::dvec2> left, right;        // Branch: the two outline strokes
    std::vector<glm::dvec2> points;             // Stroke, Twig: the stroke; Pick: a lasso; Envelope, LeafShape: a polygon
    uint32_t branch = 0;                        // Predict, Propagate
    std::vector<uint32_t> branches;             // Pick by id
    sketch::SketchLeaves leaves;                // Leaves (its blade is not used: a drawn shape stays)
    std::optional<sketch::SpreadRule> rule;     // Spread: the rule to spread by from now on (default: the tree's)
    bool operator==(const SketchEdit&) const = default;
};

// Scene-wide terrain commands (terrain_commands.cpp). Trees keep their (x, z) and stand on the new ground.
// Sets the terrain fields given; the others and the edits stay. A resize that would leave a tree or a
// scatter area off the terrain is refused, naming it.
struct SetTerrain {
    std::optional<Vec2> size;
    std::optional<double> height, featureSize, resolution;
    std::optional<uint64_t> seed;
    bool operator==(const SetTerrain&) const = default;
};

// Appends one brush stroke to the terrain's edits.
struct TerrainStroke {
    TerrainEdit edit;
    bool operator==(const TerrainStroke&) const = default;
};

// The species commands (scenes/README.md, "Species commands"; applied in species_commands.cpp). All are
// scene-wide: any number of trees may change.

// Appends a species; its name (and seed name) must be new. With `preset` set it came from that preset
// file (the path as the scene refers to it) and saving writes only the reference.
struct AddSpecies {
    Species species;
    bool operator==(const AddSpecies&) const = default;
};

// Replaces species `species.name` with `species` (every field; a preset reference is dropped: the scene
// then holds the edited species inline). Its trees regrow; trees made unique keep their own volumes.
struct SetSpecies {
    Species species;
    bool operator==(const SetSpecies&) const = default;
};

// Renames a species and every reference to it (trees, scatter weights). Its seed name stays (set to
// the old name when it had none), so no tree changes shape, place or species.
struct RenameSpecies {
    std::string name;
    std::string to;
    bool operator==(const RenameSpecies&) const = default;
};

// Removes a species no tree or scatter uses.
struct DeleteSpecies {
    std::string name;
    bool operator==(const DeleteSpecies&) const = default;
};

// Adds species `name` made from tree `tree`'s stacked volumes, its ranges the tree's values +- spread
// times their size (speciesFromTree() in species_commands.h). The tree itself is unchanged.
struct DeriveSpecies {
    uint32_t tree = 0;
    std::string name;
    double spread = 0.15; // [0, 1]
    bool operator==(const DeriveSpecies&) const = default;
};

// Scene-wide understory commands (understory_commands.cpp): the ground cover changes, no tree does.
// Adds the layer when no layer has its name, else replaces that layer (its place in the list stays).
struct SetUnderstoryLayer {
    UnderstoryLayer layer;
    bool operator==(const SetUnderstoryLayer&) const = default;
};

struct DeleteUnderstoryLayer {
    std::string name;
    bool operator==(const DeleteUnderstoryLayer&) const = default;
};

// Appends one brush stroke to layer `layer`'s strokes.
struct UnderstoryStroke {
    std::string layer;
    CoverStroke stroke;
    bool operator==(const UnderstoryStroke&) const = default;
};

// Sets the scene's season (scenes/README.md, "Looks and seasons"; look_commands.cpp): a number in
// [0, 3], or unset (summer, the field removed). Scene-wide, and no tree changes: looks are render-side.
struct SetSeason {
    std::optional<double> season;
    bool operator==(const SetSeason&) const = default;
};

// Scene-wide wind and sky commands (weather_commands.cpp): how the scene is drawn changes, no tree does.
// Replaces the scene's wind (nullopt: no wind).
struct SetWind {
    std::optional<Wind> wind;
    bool operator==(const SetWind&) const = default;
};

// Replaces the scene's sky and time of day (nullopt: the sun along `light`, the fixed gradient sky).
struct SetSky {
    std::optional<Sky> sky;
    bool operator==(const SetSky&) const = default;
};

// A camera given in world metres as tree `tree` sees it (tree-local: the inverse of the placement the
// renderer applies: base on the terrain, rotation about +Y, uniform scale). What SketchEdit does with
// its camera; the window uses it to preview what a stroke will do.
sketch::SketchCamera treeLocalSketchCamera(const Scene& scene, const Tree& tree, const sketch::SketchCamera& world);

// The script name of a sketch op ("sketchBranch", "stroke", "spread", "predict", "pick", "propagate",
// "sketchLeaves", "sketchTwig", "envelope", "sketchLeafShape").
const char* sketchOpName(SketchOp op);

using Command = std::variant<SetVolume, MoveVolume, SetVolumeParams, AddVolume, DeleteVolume, SetTreeSeed, AddTree,
                             DeleteTree, SketchEdit, SetTerrain, TerrainStroke, AddSpecies, SetSpecies, RenameSpecies,
                             DeleteSpecies, DeriveSpecies, BrushStroke, PlaceTree, SetUnderstoryLayer,
                             DeleteUnderstoryLayer, UnderstoryStroke, SetSeason, SetWind, SetSky>;

// The command's name in scripts ("setVolume", ...).
const char* commandName(const Command& command);

// The id of the tree a command edits; nullopt for a command on the whole scene (a species, the
// terrain, a brush stroke), which may change any number of trees (ApplyResult::wholeScene).
std::optional<uint32_t> commandTree(const Command& command);

// What applyCommand() changed, as the steps that put it back (applied in reverse order by revert()).
struct Revert {
    struct Step {
        enum class Kind : uint8_t { RestoreTree, RemoveTree, InsertTree, RestoreExclude, Restore } kind;
        size_t index = 0;               // into scene.trees, or scene.scatter for RestoreExclude
        Tree tree;                      // RestoreTree, InsertTree: the tree as it was
        std::vector<uint32_t> exclude;  // RestoreExclude: the list as it was
        // Restore: puts back what a scene-wide command changed (it captures the old value: the species
        // list, the terrain, the brush strokes).
        std::function<void(Scene&)> restore;
    };
    std::vector<Step> steps;
};

struct ApplyResult {
    bool ok = false;
    std::vector<uint32_t> touched; // ids of the trees to regrow (or to drop: a deleted tree)
    // A scene-wide command: any tree may have moved, changed, appeared or gone. The caller compares the
    // expansions before and after (changedTrees() in expand.h); `touched` is then empty.
    bool wholeScene = false;
    Revert revert;                 // puts the Document back as it was before
    LoadError error;               // when !ok: file and pointer as given by the caller, and the reason
    std::string note;              // on success, what the user should know (deriveSpecies: volumes it dropped)
};

struct ApplyOptions {
    std::string file;    // names the command's source in errors (e.g. a script file)
    std::string pointer; // the command's JSON pointer there, e.g. "/commands/3"
};

// The one function that changes a Document. Checks the command against the Document (ids, indices,
// and the edited tree with the loader's own rules, checkTree() in scene_load.h: a NaN width, a negative
// count, a dangling parent are errors) and on any error leaves `scene` unchanged. On success the
// edited tree is exactly what saving and loading it back gives. Requires a Document the loader
// accepted (or one built to the same rules).
ApplyResult applyCommand(Scene& scene, const Command& command, const ApplyOptions& options = {});

// Undoes one applyCommand() on the Document it returned (or one equal to it): the Document is then
// equal to the one before.
void revert(Scene& scene, const Revert& revert);

} // namespace scene
