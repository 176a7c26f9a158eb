// How the benchmarks read their scene: the scene file (scenes/forest.json unless --scene names
// another), with its errors printed as `sylva validate` prints them.
#pragma once

#include "cli/cli_args.h"

#include "growth/scene/scene.h"

#include <optional>

namespace sylva {

// The scene --scene names (default scenes/forest.json); nothing after printing its errors.
std::optional<scene::Scene> loadBenchScene(const CliArgs& args);

// As loadBenchScene, for the forest benchmarks: the scene must have a scatter to take the species
// mix from; `command` names the benchmark in the error.
std::optional<scene::Scene> loadBenchForest(const CliArgs& args, const char* command);

} // namespace sylva
