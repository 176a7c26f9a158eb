// The species commands (edit_command.h: addSpecies, setSpecies, renameSpecies, deleteSpecies,
// deriveSpecies; scenes/README.md, "Species commands") and the pieces they are made of, for the window's
// species panel: a species checked with the loader's rules, and a species derived from a tree.
//
// Every command here is scene-wide (commandTree() gives nullopt): its one Revert step restores what it
// captured (the species it changed, and for a rename the references to it).
#pragma once

#include "edit_command.h"
#include "load_error.h"
#include "scene.h"

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace scene {

template <class C>
inline constexpr bool isSpeciesCommand = std::is_same_v<C, AddSpecies> || std::is_same_v<C, SetSpecies> ||
                                         std::is_same_v<C, RenameSpecies> || std::is_same_v<C, DeleteSpecies> ||
                                         std::is_same_v<C, DeriveSpecies>;

// What applyCommand() runs for each: on success the Document has the change and result.revert its
// Restore step; on failure result.error says why (at options.pointer plus the command's key) and the
// Document is unchanged.
bool applySpecies(Scene& scene, const AddSpecies& c, const ApplyOptions& options, ApplyResult& result);
bool applySpecies(Scene& scene, const SetSpecies& c, const ApplyOptions& options, ApplyResult& result);
bool applySpecies(Scene& scene, const RenameSpecies& c, const ApplyOptions& options, ApplyResult& result);
bool applySpecies(Scene& scene, const DeleteSpecies& c, const ApplyOptions& options, ApplyResult& result);
bool applySpecies(Scene& scene, const DeriveSpecies& c, const ApplyOptions& options, ApplyResult& result);

struct SpeciesCheck {
    std::optional<Species> species; // set exactly when errors is empty: the species as loading it back gives
    std::vector<LoadError> errors;  // located at `pointer` inside `fileName`
};

// Checks a species' body as the loader checks an inline species of `scene` (names, ranges, counts,
// stackCount against its templates, the branch budget), by writing it as the saver would and reading it
// back; its preset field is kept as it is. Not checked: whether its name is free. Thread-safe.
SpeciesCheck checkSpecies(const Scene& scene, const Species& species, const std::string& fileName,
                          const std::string& pointer);

// Limits of deriveSpecies' spread: a height range may not reach 0.
inline constexpr double kMaxDeriveSpread = 0.9;

struct DerivedSpecies {
    std::optional<Species> species; // unset when the tree cannot give one (error says why)
    std::string note;               // what the species could not keep (independent volumes, ...), or empty
    std::string error;
};

// A species named `name` whose ranges bracket tree `tree` (made unique first, as uniqueTree() does;
// the Document is not changed): one template per level of its stacked chain (volume 0, the volume
// stacked on it, ...; at most 16), each range the tree's value v widened to [v - spread |v|,
// v + spread |v|] within the loader's bounds (height, widths, tilt, the tropisms), its other growth
// parameters as the volume has them, stackCount the chain's length, no variants, and the bark of the
// tree's species (the default bark without one). Independent volumes (and what grows on them) cannot be
// expressed by templates: they are left out and `note` says so.
DerivedSpecies speciesFromTree(const Scene& scene, uint32_t tree, const std::string& name, double spread);

} // namespace scene
