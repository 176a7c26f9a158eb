#include "grown/grown_scene.h"

#include "cli/grow_report.h"

#include "growth/forest_grower.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/work_estimate.h"
#include "growth/tree_hash.h"

#include <tbb/info.h>

#include <chrono>
#include <unordered_map>

namespace sylva {

bool growScene(const std::string& path, const GrowSceneOptions& options, GrownScene& out,
               std::vector<std::string>& errors)
{
    scene::LoadResult loaded = scene::loadScene(path);
    if (!loaded.scene) {
        for (const scene::LoadError& e : loaded.errors)
            errors.push_back(scene::formatError(e));
        return false;
    }
    const scene::WorkUse use = options.onlyTree >= 0 ? scene::WorkUse::GrowOne
                               : options.keepResults ? scene::WorkUse::Hold
                                                     : scene::WorkUse::Stream;
    if (std::vector<scene::LoadError> tooBig = scene::checkWork(scene::estimateWork(*loaded.scene), use, path);
        !tooBig.empty()) {
        for (const scene::LoadError& e : tooBig)
            errors.push_back(scene::formatError(e));
        return false;
    }
    scene::ExpandResult expanded = scene::expandScene(*loaded.scene, path);
    if (!expanded.errors.empty()) {
        for (const scene::LoadError& e : expanded.errors)
            errors.push_back(scene::formatError(e));
        return false;
    }
    out.path = path;
    out.scene = std::move(*loaded.scene);
    out.trees = std::move(expanded.trees);
    if (options.tile) {
        const scene::TileRect tile = scene::resolveTile(*options.tile, out.scene.terrain);
        std::erase_if(out.trees, [&](const scene::ExpandedTree& t) { return !tile.contains(t.position.x, t.position.z); });
    }
    if (options.onlyTree >= 0) {
        std::erase_if(out.trees, [&](const scene::ExpandedTree& t) { return t.id != uint64_t(options.onlyTree); });
        if (out.trees.empty()) {
            errors.push_back(path + ": no tree with id " + std::to_string(options.onlyTree));
            return false;
        }
    }

    std::vector<growth::TreeSpec> specs;
    out.resultOfTree.resize(out.trees.size());
    std::unordered_map<uint64_t, size_t> specOfTemplate;
    for (size_t i = 0; i < out.trees.size(); ++i) {
        auto [it, inserted] = specOfTemplate.try_emplace(out.trees[i].templateKey, specs.size());
        if (inserted)
            specs.push_back(out.trees[i].spec);
        out.resultOfTree[i] = it->second;
    }

    growth::ForestOptions forest;
    forest.threads = options.threads;
    forest.build.maxSteps = options.steps;
    ProgressBar bar("growing");
    if (options.progress || options.onProgress)
        forest.progress = [&](growth::ForestProgress p) {
            if (options.progress)
                bar.update(p.done, p.total);
            if (options.onProgress)
                options.onProgress(p.done, p.total);
        };
    auto t0 = std::chrono::steady_clock::now();
    if (options.keepResults) {
        growth::ForestGrower().grow(specs, out.results, forest, &out.seconds);
    } else {
        out.summaries.resize(specs.size());
        out.seconds.resize(specs.size());
        growth::ForestGrower().growEach(specs, forest, [&](size_t i, const growth::TreeResult& r, double seconds) {
            out.summaries[i] = {growth::statsOf(r), growth::hashTree(r), growth::hashSkeleton(r.skeleton)};
            out.seconds[i] = seconds;
        });
    }
    out.growSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bar.finish();
    out.threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
    return true;
}

} // namespace sylva
