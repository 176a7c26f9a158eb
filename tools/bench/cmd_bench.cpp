// sylva bench: speed figures as medians of several runs (these machines are shared and noisy). The
// benchmarks are in cli/command_table.cpp's bench table; each lives in its own file here.
#include "cli/command_table.h"

#include <cstdio>
#include <string>

namespace sylva {

int runBench(int argc, char** argv)
{
    const std::string usage = "usage: sylva bench NAME [options] [--json]   (sylva bench NAME --help for each)\n\n" +
                              commandList(benchTable());
    const std::string name = argc >= 2 ? argv[1] : "";
    if (const CommandEntry* bench = findCommand(benchTable(), name))
        return bench->run(argc - 1, argv + 1);
    if (name == "--help" || name == "-h")
        return printHelp(usage.c_str());
    return usageError("bench", name.empty() ? "expected a benchmark name" : "unknown benchmark '" + name + "'",
                      usage.c_str());
}

} // namespace sylva
