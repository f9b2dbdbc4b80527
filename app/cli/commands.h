// The subcommands of contourlab-cli; each returns the process exit code.
#pragma once

#include "cli_util.h"
#include "study/ranks.h"

namespace cl::cli {

int cmdRun(const Args& args);      // run SCENARIO.json --out DIR
int cmdStudy(const Args& args);    // study STUDY.json --out DIR
int cmdGcode(const Args& args);    // gcode FILE --segments | --summary
int cmdCutting(const Args& args);  // cutting identify|fit|forces ...
int cmdBallbar(const Args& args);  // ballbar SCENARIO.json --out DIR
int cmdBode(const Args& args);     // bode SCENARIO.json --out DIR (cmd_bode.cpp)
int cmdAutotune(const Args& args); // autotune SCENARIO.json --axis A --out DIR (cmd_autotune.cpp)
int cmdTune(const Args& args);     // tune TUNE.json --out DIR (cmd_tune.cpp)
int cmdDocs(const Args& args);     // docs scenario (prints docs/scenario.md)
int cmdCapture(const std::string& cmd, const Args& args);  // analyse | identify | export (cmd_analyse.cpp)

// The processes of this invocation (mpi_ranks.cpp): MPI ranks under mpirun when built
// with CONTOURLAB_MPI, else this process alone. study and tune share their runs out.
void startRanks(int& argc, char**& argv);
const Ranks& cliRanks();

}  // namespace cl::cli
