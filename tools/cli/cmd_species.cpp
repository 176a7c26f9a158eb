// sylva species: a scene's species with their tree counts, one species as preset text, or saved as a
// preset file (growth/scene/species_preset.h).
#include "cli/cli_args.h"
#include "cli/command_table.h"

#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/species_preset.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <string>

namespace sylva {
namespace {

const char* kSpeciesUsage = R"(usage: sylva species SCENE [--json]
       sylva species SCENE NAME [--save OUT.json]

Without NAME, lists the species of SCENE: each one's name, how many of the scene's trees are of it, its
variants, volume templates, and the preset file it came from. With NAME, prints that species as a
sylva-species preset file (the format of scenes/species/*.json), or with --save writes it to OUT.json
(atomically; never over anything but a regular file), for other scenes to refer to with
{"preset": "path/to/OUT.json"}. A preset is a fresh recipe: a seed name (scenes/README.md) is left out.
  --json        the list as {"species": [{"name", "trees", "variants", "templates", "preset", "seedName"}]}
Exit codes: 0 ok, 2 bad input (a bad scene, no such species, an unusable OUT path), 1 a failed write.
)";

int listSpecies(const scene::Scene& doc, const std::string& file, bool json)
{
    scene::ExpandResult e = scene::expandScene(doc, file);
    for (const scene::LoadError& err : e.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(err).c_str());
    if (!e.errors.empty())
        return 2;
    std::map<std::string, size_t> trees;
    for (const scene::ExpandedTree& t : e.trees)
        ++trees[t.species];
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const scene::Species& s : doc.species) {
        nlohmann::ordered_json j;
        j["name"] = s.name;
        j["trees"] = trees[s.name];
        j["variants"] = s.variants;
        j["templates"] = s.volumes.size();
        j["preset"] = s.preset ? nlohmann::ordered_json(*s.preset) : nlohmann::ordered_json(nullptr);
        j["seedName"] = s.seedName ? nlohmann::ordered_json(*s.seedName) : nlohmann::ordered_json(nullptr);
        list.push_back(std::move(j));
    }
    if (json) {
        std::printf("%s\n", nlohmann::ordered_json{{"species", std::move(list)}}.dump(2).c_str());
        return 0;
    }
    for (const nlohmann::ordered_json& j : list)
        std::printf("%-20s %6zu trees  %zu templates  %d variants%s\n", j["name"].get<std::string>().c_str(),
                    j["trees"].get<size_t>(), j["templates"].get<size_t>(), j["variants"].get<int>(),
                    j["preset"].is_null() ? "" : ("  preset " + j["preset"].get<std::string>()).c_str());
    return 0;
}

int oneSpecies(const scene::Scene& doc, const std::string& name, const std::optional<std::string>& out)
{
    const scene::Species* s = scene::findSpecies(doc, name);
    if (!s) {
        std::string names;
        for (const scene::Species& x : doc.species)
            names += (names.empty() ? "" : ", ") + x.name;
        std::fprintf(stderr, "sylva species: no species named \"%s\" (the scene has %s)\n", name.c_str(),
                     names.empty() ? "none" : names.c_str());
        return 2;
    }
    if (!out) {
        std::fputs(scene::speciesPresetText(*s).c_str(), stdout);
        return 0;
    }
    scene::PresetSaveResult saved = scene::saveSpeciesPreset(*s, *out);
    if (!saved.ok) {
        std::fprintf(stderr, "sylva species: %s\n", saved.error.c_str());
        return saved.refused ? 2 : 1;
    }
    std::printf("wrote %s (species %s)\n", out->c_str(), name.c_str());
    return 0;
}

} // namespace

int runSpecies(int argc, char** argv)
{
    CliArgs args(argc, argv, {"save"}, {"json", "help"});
    if (args.flag("help"))
        return printHelp(kSpeciesUsage);
    const size_t n = args.positional().size();
    if (!args.ok() || n < 1 || n > 2)
        return usageError("species", args.ok() ? "expected SCENE and optionally NAME" : args.error(), kSpeciesUsage);
    if (n == 1 && args.value("save"))
        return usageError("species", "--save needs the NAME of the species to save", kSpeciesUsage);
    if (n == 2 && args.flag("json"))
        return usageError("species", "--json lists the species: give no NAME", kSpeciesUsage);
    // Checked again when saving; told here before the scene is read.
    if (std::string problem = args.value("save") ? scene::destinationProblem(*args.value("save")) : ""; !problem.empty()) {
        std::fprintf(stderr, "sylva species: %s\n", problem.c_str());
        return 2;
    }
    const std::string& file = args.positional()[0];
    scene::LoadResult loaded = scene::loadScene(file);
    for (const scene::LoadError& e : loaded.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    if (!loaded.scene)
        return 2;
    if (n == 1)
        return listSpecies(*loaded.scene, file, args.flag("json"));
    return oneSpecies(*loaded.scene, args.positional()[1], args.value("save"));
}

} // namespace sylva
