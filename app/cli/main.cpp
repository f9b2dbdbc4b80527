// contourlab-cli: the ContourLab engine without a GUI. Wiring only; the work is
// done by core/ and the cmd_*.cpp files.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "commands.h"
#include "util/error.h"
#include "util/memory.h"

namespace {

void usage(std::ostream& os) {
  os << "usage: contourlab-cli COMMAND ...\n"
        "  run SCENARIO.json --out DIR   simulate; writes DIR/metrics.json and DIR/trace.csv\n"
        "  study STUDY.json --out DIR    run a matrix of scenarios; writes metrics tables\n"
        "  gcode FILE --segments|--summary  read a G-code program\n"
        "  cutting identify|fit|forces   end-milling force model (seed 003)\n"
        "  docs scenario                 print the scenario key reference (Markdown)\n"
        "  --help, --version\n"
        "Bad input exits with code 2 and one line 'error: FILE:LINE:COL: ...'.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cl::cli;
  cl::util::keepFreedMemoryForReuse();  // study runs reuse the same buffers
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  std::string cmd = argv[1];
  Args args(argv + 2, argv + argc);
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      usage(std::cout);
      return 0;
    }
    if (cmd == "--version") {
      std::cout << "contourlab-cli 0.1.0\n";
      return 0;
    }
    if (cmd == "run") return cmdRun(args);
    if (cmd == "study") return cmdStudy(args);
    if (cmd == "gcode") return cmdGcode(args);
    if (cmd == "cutting") return cmdCutting(args);
    if (cmd == "ballbar") return cmdBallbar(args);
    if (cmd == "docs") return cmdDocs(args);
    return fail("unknown command '" + cmd + "' (try --help)");
  } catch (const cl::InputError& e) {
    return fail(e.formatted());
  } catch (const cl::UnstableError& e) {
    std::cerr << e.what() << std::endl;
    return 3;
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what());
  }
}
