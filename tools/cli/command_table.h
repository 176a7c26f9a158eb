// The sylva program's commands, in one table each for `sylva` and `sylva bench`: name, arguments and
// summary for the usage text, and the function that runs it. Each function takes the arguments from
// its name on and returns the exit code: 0 success, 2 bad input (a usage error, an invalid file), 1 an
// internal error.
#pragma once

#include <cstdio>
#include <span>
#include <string>

namespace sylva {

using CommandFn = int (*)(int argc, char** argv);

struct CommandEntry {
    const char* name;
    const char* arguments; // for the usage line, e.g. "SCENE -o PNG"
    const char* summary;
    CommandFn run;
};

// `sylva <command>` and `sylva bench <benchmark>`.
std::span<const CommandEntry> commandTable();
std::span<const CommandEntry> benchTable();

// The entry named `name`, or nullptr.
const CommandEntry* findCommand(std::span<const CommandEntry> table, const std::string& name);

// The table as usage lines: "  name ARGS   summary".
std::string commandList(std::span<const CommandEntry> table);

// The commands, each defined in its feature's folder.
int runValidate(int argc, char** argv);
int runGrow(int argc, char** argv);
int runRender(int argc, char** argv);
int runExport(int argc, char** argv);
int runReplay(int argc, char** argv);
int runSpecies(int argc, char** argv);
int runFit(int argc, char** argv);
int runInspect(int argc, char** argv);
int runView(int argc, char** argv);
int runBench(int argc, char** argv);
int runBenchGrow(int argc, char** argv);
int runBenchForest(int argc, char** argv);
int runBenchEdit(int argc, char** argv);
int runBenchRender(int argc, char** argv);
int runBenchSketch(int argc, char** argv);
int runBenchSpecies(int argc, char** argv);
int runBenchBrush(int argc, char** argv);

// Shared by the commands: prints `usage` for --help (returns 0), or "sylva CMD: error" and `usage` to
// stderr for a usage error (returns 2).
int printHelp(const char* usage);
int usageError(const char* command, const std::string& error, const char* usage);

} // namespace sylva
