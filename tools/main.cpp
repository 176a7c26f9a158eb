// sylva: grow, check and (as the engine arrives) view and render growth-volume trees and forests.
#include "cli_args.h"
#include "commands.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {

const char* kUsage = R"(usage: sylva [--help] [--version] <command> [options]

Sylva grows trees and forests from growth volumes (Kim 2013).

commands:
  validate FILE...      check scene and species files; one line per problem
  grow SCENE            grow a scene's trees in parallel and report each one
  bench grow            measure growth and meshing speed

With no command, sylva checks the default forest (scenes/forest.json) and grows it.
Run 'sylva <command> --help' for a command's options. Exit codes: 0 ok, 2 bad input, 1 internal error.
)";

int runDefault()
{
    std::string scene = sylva::findDataFile("scenes/forest.json");
    std::string validate = "validate", verbose = "--verbose";
    char* validateArgs[] = {validate.data(), verbose.data(), scene.data()};
    int rc = sylva::runValidate(3, validateArgs);
    if (rc != 0)
        return rc;
    std::string grow = "grow", summary = "--summary";
    char* growArgs[] = {grow.data(), scene.data(), summary.data()};
    return sylva::runGrow(3, growArgs);
}

} // namespace

int main(int argc, char** argv)
{
    try {
        if (argc < 2)
            return runDefault();
        std::string command = argv[1];
        if (command == "--help" || command == "-h" || command == "help") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (command == "--version") {
            std::printf("sylva %s\n", SYLVA_VERSION);
            return 0;
        }
        if (command == "validate")
            return sylva::runValidate(argc - 1, argv + 1);
        if (command == "grow")
            return sylva::runGrow(argc - 1, argv + 1);
        if (command == "bench")
            return sylva::runBench(argc - 1, argv + 1);
        std::fprintf(stderr, "sylva: unknown command '%s'\n\n%s", command.c_str(), kUsage);
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sylva: internal error: %s\n", e.what());
        return 1;
    }
}
