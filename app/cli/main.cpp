// contourlab-cli: the ContourLab engine without a GUI. Wiring only; the work is
// done by core/ and the cmd_*.cpp files.
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "util/error.h"
#include "util/memory.h"

namespace {

void usage(std::ostream& os) {
  os << "usage: contourlab-cli COMMAND ...\n"
        "  run SCENARIO.json --out DIR   simulate; writes DIR/metrics.json and DIR/trace.csv\n"
        "  study STUDY.json --out DIR    run a matrix of scenarios; writes metrics tables\n"
        "  tune TUNE.json --out DIR      optimise gains on the contour error of a tuning set (docs/tuning.md)\n"
        "  gcode FILE --segments|--summary  read a G-code program\n"
        "  cutting identify|fit|forces   end-milling force model (seed 003)\n"
        "  docs scenario                 print the scenario key reference (Markdown)\n"
        "  analyse|identify|export ...   recorded captures, plant fits, LinuxCNC gains (docs/captures.md)\n"
        "  --help, --version\n"
        "Bad input exits with code 2 and one line 'error: FILE:LINE:COL: ...'.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cl::cli;
  cl::util::keepFreedMemoryForReuse();  // study runs reuse the same buffers
  startRanks(argc, argv);               // MPI ranks under mpirun (study, tune)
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
    if (cmd == "tune") return cmdTune(args);
    if (cmd == "docs") return cmdDocs(args);
    if (cmd == "analyse" || cmd == "identify" || cmd == "export") return cmdCapture(cmd, args);
    return fail("unknown command '" + cmd + "' (try --help)");
  } catch (const cl::InputError& e) {
    return fail(e.formatted());
  } catch (const cl::UnstableError& e) {
    std::cerr << e.what() << std::endl;
    return 3;
  } catch (const std::bad_alloc&) {
    // Absurd requests should be refused up front with the key that asks for them; this
    // is the last line for what slips through: a clear message, never a crash.
    return fail("out of memory: the input asks for more than this machine can hold (a very long path, a tiny "
                "feed or sampling time, a huge loop count?)");
  } catch (const std::length_error& e) {
    return fail(std::string("out of memory: the input asks for more elements than a container can hold (") +
                e.what() + ")");
  } catch (const std::filesystem::filesystem_error& e) {
    // A file-system failure is located at the path it concerns.
    std::string where = e.path1().empty() ? std::string() : e.path1().string() + ": ";
    return fail(where + e.code().message());
  } catch (const std::ios_base::failure& e) {
    return fail(std::string("input/output error: ") + e.what());
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what() +
                " (a bug in contourlab-cli, not in your input; please report it with the input)");
  } catch (...) {
    return fail("internal error: an unknown exception (a bug in contourlab-cli; please report it with the input)");
  }
}
