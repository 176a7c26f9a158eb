// The sylva program's subcommands. Each takes the arguments after its name and returns the process
// exit code: 0 success, 2 bad input (a usage error, an invalid file), 1 internal error.
#pragma once

namespace sylva {

int runValidate(int argc, char** argv);
int runGrow(int argc, char** argv);
int runBench(int argc, char** argv);
int runRender(int argc, char** argv);
int runView(int argc, char** argv);
int runBenchRender(int argc, char** argv);
int runExport(int argc, char** argv);
int runReplay(int argc, char** argv);
int runFit(int argc, char** argv);
int runBenchForest(int argc, char** argv);
int runBenchEdit(int argc, char** argv);

} // namespace sylva
