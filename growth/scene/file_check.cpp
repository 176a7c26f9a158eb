#include "expand.h"
#include "load_parts.h"
#include "scene_load.h"

namespace scene {

using detail::Json;

FileCheck checkFile(const std::filesystem::path& path)
{
    FileCheck check;
    const std::string file = path.string();
    std::string error;
    std::optional<std::string> text = detail::readFile(file, error);
    if (!text) {
        check.errors.push_back({file, "", error});
        return check;
    }
    detail::StrictParse parsed;
    try {
        parsed = detail::parseStrict(*text, file);
    } catch (const std::exception& e) {
        check.errors.push_back({file, "", std::string("internal error while loading: ") + e.what()});
        return check;
    }
    if (!parsed.root) {
        check.errors = std::move(parsed.errors);
        return check;
    }
    const Json& root = *parsed.root;
    if (root.is_object() && root.contains("format") && root["format"] == "sylva-species") {
        SpeciesLoadResult r = detail::speciesFromRoot(root, file, std::move(parsed.errors));
        check.errors = std::move(r.errors);
        if (r.species)
            check.summary = "species preset \"" + r.species->name + "\", " + std::to_string(r.species->volumes.size()) +
                            " volume templates";
        return check;
    }
    LoadResult r = detail::sceneFromRoot(root, file, std::move(parsed.errors));
    check.errors = std::move(r.errors);
    if (!r.scene)
        return check;
    ExpandResult e = expandScene(*r.scene, file);
    check.errors = std::move(e.errors);
    if (check.errors.empty())
        check.summary = "scene: " + std::to_string(r.scene->species.size()) + " species, " +
                        std::to_string(e.trees.size()) + " trees (" + std::to_string(r.scene->trees.size()) +
                        " explicit, " + std::to_string(e.trees.size() - r.scene->trees.size()) + " scattered)";
    return check;
}

} // namespace scene
