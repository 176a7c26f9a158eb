#include "bench/bench_scene.h"

#include "growth/scene/scene_load.h"

#include <cstdio>

namespace sylva {

namespace {

std::string scenePath(const CliArgs& args) { return args.value("scene").value_or(findDataFile("scenes/forest.json")); }

} // namespace

std::optional<scene::Scene> loadBenchScene(const CliArgs& args)
{
    scene::LoadResult loaded = scene::loadScene(scenePath(args));
    for (const scene::LoadError& e : loaded.errors)
        std::fprintf(stderr, "%s\n", scene::formatError(e).c_str());
    return std::move(loaded.scene);
}

std::optional<scene::Scene> loadBenchForest(const CliArgs& args, const char* command)
{
    std::optional<scene::Scene> sc = loadBenchScene(args);
    if (sc && (sc->scatter.empty() || sc->species.empty())) {
        std::fprintf(stderr, "sylva bench %s: %s has no scatter to take the species mix from\n", command,
                     scenePath(args).c_str());
        return std::nullopt;
    }
    return sc;
}

} // namespace sylva
