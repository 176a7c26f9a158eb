// sylva validate: checks scene and species files with the strict loader and reports every problem.
#include "cli/cli_args.h"
#include "cli/command_table.h"

#include "growth/scene/scene_load.h"

#include <cstdio>

namespace sylva {
namespace {

const char* kValidateUsage = R"(usage: sylva validate [--verbose] FILE...

Checks each sylva-scene or sylva-species file (scenes/README.md describes the format): syntax, keys,
types, ranges, references, whether every scattered tree can be placed, and whether the work the
scene implies (trees, branches, bytes) is within the budget scenes/README.md states ("Limits"). Prints
one line per problem, "FILE: /json/pointer: reason", and nothing for a good file.

  --verbose     also print one summary line per good file, and for a scene a line with its estimate
  --help        print this help

Exit codes: 0 every file is good, 2 a file has problems (or bad usage).
)";

} // namespace

int runValidate(int argc, char** argv)
{
    CliArgs args(argc, argv, {}, {"verbose", "help"});
    if (args.flag("help")) {
        std::fputs(kValidateUsage, stdout);
        return 0;
    }
    if (!args.ok() || args.positional().empty()) {
        std::fprintf(stderr, "sylva validate: %s\n\n%s", args.ok() ? "expected at least one FILE" : args.error().c_str(),
                     kValidateUsage);
        return 2;
    }
    bool allGood = true;
    for (const std::string& file : args.positional()) {
        scene::FileCheck check = scene::checkFile(file);
        for (const scene::LoadError& e : check.errors)
            std::printf("%s\n", scene::formatError(e).c_str());
        if (!check.errors.empty())
            allGood = false;
        else if (args.flag("verbose")) {
            std::printf("%s: ok: %s\n", file.c_str(), check.summary.c_str());
            if (!check.estimate.empty())
                std::printf("%s: %s\n", file.c_str(), check.estimate.c_str());
        }
    }
    return allGood ? 0 : 2;
}

} // namespace sylva
