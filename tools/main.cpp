// sylva: grow, check, render, export, edit and fly through growth-volume trees and forests. The
// commands live in cli/command_table.cpp; this file picks one and turns what escapes it into an exit
// code: 2 for bad input, 1 for an internal error (a Vulkan error names the call and its result).
#include "cli/cli_args.h"
#include "cli/command_table.h"

#include "engine/vk/device_choice.h"
#include "engine/vk/vk_check.h"
#include "engine/window/window.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>

namespace {

const char* kUsageHead = R"(usage: sylva [--help] [--version] <command> [options]

Sylva grows trees and forests from growth volumes (Kim 2013).

commands:
)";

const char* kUsageTail = R"(
With no command, sylva opens the default forest (scenes/forest.json) in a window, or, when there is
no display, renders it headless into sylva-forest.png and prints where it went.
Run 'sylva <command> --help' for a command's options. Exit codes: 0 ok, 2 bad input, 1 internal error.
)";

void printUsage(std::FILE* to)
{
    std::fprintf(to, "%s%s%s", kUsageHead, sylva::commandList(sylva::commandTable()).c_str(), kUsageTail);
}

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

int dispatch(int argc, char** argv)
{
    if (argc < 2)
        return runDefault();
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        printUsage(stdout);
        return 0;
    }
    if (name == "--version") {
        std::printf("sylva %s\n", SYLVA_VERSION);
        return 0;
    }
    if (const sylva::CommandEntry* command = sylva::findCommand(sylva::commandTable(), name))
        return command->run(argc - 1, argv + 1);
    std::fprintf(stderr, "sylva: unknown command '%s'\n\n", name.c_str());
    printUsage(stderr);
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        return dispatch(argc, argv);
    } catch (const engine::DeviceChoiceError& e) {
        std::fprintf(stderr, "sylva: %s\n", e.what()); // --device names no device: bad input
        return 2;
    } catch (const engine::VulkanError& e) {
        std::fprintf(stderr, "sylva: Vulkan error: %s\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        // The loaders report running out of memory on a file themselves (exit 2); this is the rest.
        std::fprintf(stderr, "sylva: out of memory\n");
        return 1;
    } catch (const std::length_error& e) {
        std::fprintf(stderr, "sylva: out of memory: a size past what this machine can hold (%s)\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sylva: internal error: %s\n", e.what());
        return 1;
    } catch (...) {
        std::fprintf(stderr, "sylva: internal error: an unknown exception\n");
        return 1;
    }
}
