#include "cli/command_table.h"

#include <algorithm>
#include <array>

namespace sylva {

namespace {

const std::array kCommands = {
    CommandEntry{"validate", "FILE...", "check scene and species files; one line per problem", runValidate},
    CommandEntry{"view", "[SCENE]", "fly through a scene in a window and edit its trees", runView},
    CommandEntry{"grow", "SCENE", "grow a scene's trees in parallel and report each one", runGrow},
    CommandEntry{"render", "SCENE -o PNG", "render a scene headless into a PNG", runRender},
    CommandEntry{"export", "SCENE -o GLB", "export trees or a forest to glTF 2.0 (.glb or .gltf)", runExport},
    CommandEntry{"replay", "SCENE SCRIPT", "apply a script of edit commands headlessly (-o OUT.json saves)",
                 runReplay},
    CommandEntry{"species", "SCENE [NAME]", "list a scene's species, or save one as a preset file (--save OUT.json)",
                 runSpecies},
    CommandEntry{"inspect", "SCENE --json", "every branch of a scene's trees as JSON (--tree ID for one)", runInspect},
    CommandEntry{"fit", "PHOTO", "propose stacked growth volumes from a tree's silhouette (-o SCENE.json)", runFit},
    CommandEntry{"bench", "NAME", "measure speed: grow, forest, edit, render, sketch, species or brush", runBench},
};

const std::array kBenchmarks = {
    CommandEntry{"grow", "", "growth and meshing speed of one species", runBenchGrow},
    CommandEntry{"forest", "", "a cold build of a scattered forest (--trees N, --threads N)", runBenchForest},
    CommandEntry{"edit", "", "from a volume edit to the regrown mesh, median and 95th percentile", runBenchEdit},
    CommandEntry{"render", "", "frame times of a scene, optionally along a fly-through or under edits",
                 runBenchRender},
    CommandEntry{"sketch", "", "sketch edits on a 7,900-branch sketched tree, median and 95th percentile",
                 runBenchSketch},
    CommandEntry{"species", "", "from a species template edit to all its trees regrown, as the window does it",
                 runBenchSpecies},
    CommandEntry{"brush", "", "a paint stroke of about 200 trees, from the command to all grown, and their levels",
                 runBenchBrush},
};

} // namespace

std::span<const CommandEntry> commandTable() { return kCommands; }
std::span<const CommandEntry> benchTable() { return kBenchmarks; }

const CommandEntry* findCommand(std::span<const CommandEntry> table, const std::string& name)
{
    auto it = std::find_if(table.begin(), table.end(), [&](const CommandEntry& c) { return name == c.name; });
    return it == table.end() ? nullptr : &*it;
}

std::string commandList(std::span<const CommandEntry> table)
{
    std::string text;
    for (const CommandEntry& c : table) {
        std::string head = std::string("  ") + c.name + (*c.arguments ? std::string(" ") + c.arguments : "");
        head.resize(std::max<size_t>(head.size() + 2, 24), ' ');
        text += head + c.summary + "\n";
    }
    return text;
}

int printHelp(const char* usage)
{
    std::fputs(usage, stdout);
    return 0;
}

int usageError(const char* command, const std::string& error, const char* usage)
{
    std::fprintf(stderr, "sylva %s: %s\n\n%s", command, error.c_str(), usage);
    return 2;
}

} // namespace sylva
