// sylva: grow, check and (as the engine arrives) view and render growth-volume trees and forests.
#include "cli/cli_args.h"
#include "cli/commands.h"

#include "engine/vk/vk_check.h"
#include "engine/window/window.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

namespace {

const char* kUsage = R"(usage: sylva [--help] [--version] <command> [options]

Sylva grows trees and forests from growth volumes (Kim 2013).

commands:
  validate FILE...      check scene and species files; one line per problem
  view [SCENE]          fly through a scene in a window and select trees
  grow SCENE            grow a scene's trees in parallel and report each one
  render SCENE -o PNG   render a scene headless into a PNG
  export SCENE -o GLB   export trees or a forest to glTF 2.0 (.glb or .gltf)
  replay SCENE SCRIPT   apply a script of edit commands headlessly (-o OUT.json saves the result)
  fit PHOTO             propose stacked growth volumes from a tree's silhouette (-o SCENE.json)
  bench NAME            measure speed: grow, forest, edit or render

With no command, sylva opens the default forest (scenes/forest.json) in a window, or, when there is
no display, renders it headless into sylva-forest.png and prints where it went.
Run 'sylva <command> --help' for a command's options. Exit codes: 0 ok, 2 bad input, 1 internal error.
)";

int runDefault()
{
    std::string scene = sylva::findDataFile("scenes/forest.json");
    if (engine::Window::displayAvailable()) {
        std::string view = "view";
        char* viewArgs[] = {view.data(), scene.data()};
        return sylva::runView(2, viewArgs);
    }
    std::string render = "render", output = "-o", png = "sylva-forest.png";
    char* renderArgs[] = {render.data(), scene.data(), output.data(), png.data()};
    std::fprintf(stderr, "sylva: no display; rendering %s headless\n", scene.c_str());
    int rc = sylva::runRender(4, renderArgs);
    if (rc == 0)
        std::printf("rendered %s into %s\n", scene.c_str(), std::filesystem::absolute(png).c_str());
    return rc;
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
        if (command == "view")
            return sylva::runView(argc - 1, argv + 1);
        if (command == "render")
            return sylva::runRender(argc - 1, argv + 1);
        if (command == "export")
            return sylva::runExport(argc - 1, argv + 1);
        if (command == "replay")
            return sylva::runReplay(argc - 1, argv + 1);
        if (command == "fit")
            return sylva::runFit(argc - 1, argv + 1);
        std::fprintf(stderr, "sylva: unknown command '%s'\n\n%s", command.c_str(), kUsage);
        return 2;
    } catch (const engine::VulkanError& e) {
        std::fprintf(stderr, "sylva: Vulkan error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sylva: internal error: %s\n", e.what());
        return 1;
    }
}
