#include "species_preset.h"

#include "load_parts.h"
#include "scene_load.h"
#include "scene_save.h"
#include "species_commands.h"

namespace scene {

std::string speciesPresetText(const Species& species)
{
    Species recipe = species;
    recipe.preset.reset();
    recipe.seedName.reset();
    return serializeSpeciesFile(recipe);
}

PresetSaveResult saveSpeciesPreset(const Species& species, const std::filesystem::path& path,
                                   const AtomicWriteOptions& options)
{
    std::string text;
    try {
        text = speciesPresetText(species);
    } catch (const std::exception& e) {
        return {false, true, std::string("cannot serialize species \"") + species.name + "\": " + e.what()};
    }
    // What loading the file will check (a NaN width, too many levels, ...): on the values themselves (a
    // NaN would be written as null), then on the very text.
    Scene presetRules;
    presetRules.branchBudget = detail::kMaxBudget;
    SpeciesCheck check = checkSpecies(presetRules, species, path.string(), "/species");
    if (check.errors.empty() && !parseSpeciesFile(text, path.string()).species)
        check.errors = parseSpeciesFile(text, path.string()).errors;
    if (!check.errors.empty())
        return {false, true, "species \"" + species.name + "\" is not a valid preset: " + formatError(check.errors[0])};
    if (std::string problem = destinationProblem(path); !problem.empty())
        return {false, true, problem};
    WriteResult w = writeFileAtomic(path, text, options);
    if (!w.ok)
        return {false, false, "cannot write " + path.string() + ": " + w.error};
    return {};
}

} // namespace scene
