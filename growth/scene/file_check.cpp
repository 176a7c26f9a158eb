#include "expand.h"
#include "load_parts.h"
#include "paint.h"
#include "scene_load.h"
#include "work_estimate.h"

#include <new>
#include <stdexcept>
#include <unordered_set>

namespace scene {

namespace {

// The expanded trees a paint stroke grows (in a paint stroke's id range, not an explicit tree).
size_t paintedTrees(const Scene& scene, const std::vector<ExpandedTree>& trees)
{
    std::unordered_set<uint32_t> explicitIds;
    for (const Tree& t : scene.trees)
        explicitIds.insert(t.id);
    size_t painted = 0;
    for (const ExpandedTree& t : trees) {
        if (explicitIds.count(t.id))
            continue;
        for (const Stroke& st : scene.paint)
            if (st.kind == StrokeKind::Paint && t.id >= st.firstId && int64_t(t.id - st.firstId) < paintDarts(st)) {
                ++painted;
                break;
            }
    }
    return painted;
}

} // namespace

using detail::Json;

namespace {

FileCheck checkText(const std::string& text, const std::string& file)
{
    FileCheck check;
    detail::StrictParse parsed = detail::parseStrict(text, file);
    if (!parsed.root) {
        check.errors = std::move(parsed.errors);
        return check;
    }
    const Json& root = *parsed.root;
    if (root.is_object() && root.contains("format") && root["format"] == "sylva-species") {
        // Read with a scene's cap (the format was not known yet): a scene refers to it with a preset's.
        if (const InputLimit& preset = inputLimit(InputKind::Preset); text.size() > preset.maxBytes) {
            check.errors.push_back({file, "", "too large: " + std::to_string(text.size()) + " bytes (" + preset.name +
                                                  " is at most " + capText(preset.maxBytes) + ")"});
            return check;
        }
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
    // The estimate first: a scene too big to grow is refused before expansion allocates its trees.
    const WorkEstimate work = estimateWork(*r.scene);
    check.errors = checkWork(work, WorkUse::Stream, file);
    if (!check.errors.empty())
        return check;
    check.estimate = describeWork(work);
    ExpandResult e = expandScene(*r.scene, file);
    check.errors = std::move(e.errors);
    if (check.errors.empty()) {
        const size_t painted = paintedTrees(*r.scene, e.trees);
        check.summary = "scene: " + std::to_string(r.scene->species.size()) + " species, " +
                        std::to_string(e.trees.size()) + " trees (" + std::to_string(r.scene->trees.size()) +
                        " explicit, " + std::to_string(e.trees.size() - r.scene->trees.size() - painted) + " scattered" +
                        (painted > 0 ? ", " + std::to_string(painted) + " painted)" : ")");
    }
    return check;
}

} // namespace

FileCheck checkFile(const std::filesystem::path& path)
{
    const std::string file = path.string();
    const auto failed = [&](std::string reason) {
        FileCheck check;
        check.errors.push_back({file, "", std::move(reason)});
        return check;
    };
    InputRead read = readInput(path, InputKind::Scene);
    if (!read.bytes)
        return failed(read.error);
    try {
        return checkText(*read.bytes, file);
    } catch (const std::bad_alloc&) {
        return failed("out of memory while checking");
    } catch (const std::length_error& e) {
        return failed(std::string("too large to check: ") + e.what());
    } catch (const std::exception& e) {
        return failed(std::string("internal error while loading: ") + e.what());
    }
}

} // namespace scene
