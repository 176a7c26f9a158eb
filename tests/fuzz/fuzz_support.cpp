#include "fuzz_support.h"

#include "growth/scene/json_strict.h"
#include "growth/scene/paint.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <cstdio>
#include <cstdlib>

namespace fuzz {
namespace {

using scene::detail::Json;

bool insideScenes(const Json& j, const std::filesystem::path& baseDir, const std::string& scenes)
{
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) {
            if (k == "preset" && v.is_string()) {
                std::filesystem::path p = (baseDir / v.get<std::string>()).lexically_normal();
                if (p.string().rfind(scenes, 0) != 0)
                    return false;
            }
            if (!insideScenes(v, baseDir, scenes))
                return false;
        }
    } else if (j.is_array()) {
        for (const Json& v : j)
            if (!insideScenes(v, baseDir, scenes))
                return false;
    }
    return true;
}

} // namespace

void fail(const std::string& what, const std::string& detail)
{
    std::fprintf(stderr, "fuzz finding: %s\n%s\n", what.c_str(), detail.c_str());
    std::abort();
}

void checkErrors(const std::vector<scene::LoadError>& errors)
{
    for (const scene::LoadError& e : errors)
        if (e.reason.rfind("internal error", 0) == 0)
            fail("the loader caught an exception", scene::formatError(e));
}

bool presetsStayInScenes(std::string_view text, const std::filesystem::path& baseDir)
{
    if (text.find("preset") == std::string_view::npos && text.find('\\') == std::string_view::npos)
        return true; // no key can spell "preset" (an escape could)
    scene::detail::StrictParse parsed = scene::detail::parseStrict(text, "guard");
    if (!parsed.root)
        return true;
    return insideScenes(*parsed.root, baseDir, (sourceDir() / "scenes").lexically_normal().string() + "/");
}

scene::Scene loadShipped(const std::filesystem::path& path)
{
    scene::LoadResult r = scene::loadScene(path);
    if (!r.scene)
        fail("cannot load " + path.string(), r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return std::move(*r.scene);
}

void checkSavesBack(const scene::Scene& doc, const std::string& fileName, const char* after)
{
    std::string saved = scene::serializeScene(doc);
    scene::LoadResult back = scene::parseScene(saved, fileName);
    if (!back.scene)
        fail(std::string("a Document does not load back after ") + after,
             (back.errors.empty() ? "" : scene::formatError(back.errors[0])) + "\n" + saved);
    if (!(*back.scene == doc))
        fail(std::string("a Document loads back different after ") + after, saved);
    if (scene::serializeScene(*back.scene) != saved)
        fail(std::string("saving a loaded-back Document gives other bytes after ") + after, saved);
}

bool cheapToExpand(const scene::Scene& doc)
{
    int64_t trees = int64_t(doc.trees.size());
    for (const scene::Scatter& s : doc.scatter)
        trees += s.count;
    for (const scene::Stroke& s : doc.paint)
        trees += scene::paintDarts(s);
    return trees <= 64 && doc.terrain.edits.size() <= 4 && doc.paint.size() <= 4;
}

} // namespace fuzz
