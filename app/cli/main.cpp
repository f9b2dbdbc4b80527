// contourlab-cli: the ContourLab engine without a GUI. Wiring only; the work is
// done by core/ and the cmd_*.cpp files.
#include <cstring>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

#include "commands.h"
#include "contourlab_version.h"
#include "util/error.h"
#include "util/memory.h"

namespace {

using cl::cli::Args;

// THE command table. `--help`, the man page contourlab-cli.1 and the bash completion
// are all made from it (`--commands` prints it for the build-time generators in
// docs/man and completion/), so a new command is one row here and nothing else.
//   options: what completion offers after the command; "--name=VALUE" takes a value,
//   where VALUE is DIR or FILE (completed as such), N (a number: nothing offered) or
//   "a|b|c" (those words). words: sub-command words offered first (e.g. cutting's).
struct Command {
  std::string_view name;
  std::string_view synopsis;  // the arguments after the name
  std::string_view summary;   // one line, as --help shows it
  std::string_view words;
  std::string_view options;
  int (*run)(const std::string& name, const Args& args);
};

const Command kCommands[] = {
    {"run", "SCENARIO.json --out DIR", "simulate; writes DIR/metrics.json and DIR/trace.csv", "",
     "--out=DIR --quiet --no-trace --save-weights=FILE --max-samples=N",
     [](const std::string&, const Args& a) { return cl::cli::cmdRun(a); }},
    {"study", "STUDY.json --out DIR", "run a matrix of scenarios; writes metrics tables", "",
     "--out=DIR --threads=N --quiet --max-samples=N",
     [](const std::string&, const Args& a) { return cl::cli::cmdStudy(a); }},
    {"tune", "TUNE.json --out DIR", "optimise gains on the contour error of a tuning set (docs/tuning.md)", "",
     "--out=DIR --threads=N --quiet", [](const std::string&, const Args& a) { return cl::cli::cmdTune(a); }},
    {"gcode", "FILE --segments|--summary", "read a G-code program (or a DXF or CSV path file)", "",
     "--segments --summary --inch --no-block-delete --rapid-mm-s=N --feed-mm-s=N "
     "--profile=constant|trapezoid|scurve --accel-mm-s2=N --jerk-mm-s3=N --max-loop-iterations=N --layer=NAME "
     "--tolerance-mm=N --spline --help",
     [](const std::string&, const Args& a) { return cl::cli::cmdGcode(a); }},
    {"cutting", "identify|fit|forces ...", "end-milling force model (seed 003)", "identify fit forces",
     "--method=lms-a|lms-b|nn --hidden=N --epochs=N --omit=N --repeats=N --seed=N --out=FILE --diameter=N "
     "--flutes=N --helix-deg=N --radial=N --axial=N --rpm=N --feed=N --revs=N --steps=N --discs=N --kt=N "
     "--kr=N --model=FILE --up --help",
     [](const std::string&, const Args& a) { return cl::cli::cmdCutting(a); }},
    {"analyse", "CAPTURE.json --out DIR", "a recorded capture: metrics.json and trace.csv as run writes them", "",
     "--out=DIR --spline --quiet --no-trace", cl::cli::cmdCapture},
    {"identify", "CAPTURE.json --plant type1|second_order|mass_friction --out DIR",
     "fit the axis plants to a capture; writes identified.json and fit.json", "",
     "--out=DIR --plant=type1|second_order|mass_friction --dead-time-samples=N --max-evaluations=N --write-best "
     "--quiet",
     cl::cli::cmdCapture},
    {"export", "linuxcnc|json SCENARIO.json [--axis x|y|z]", "the LinuxCNC HAL pid settings of the gains",
     "linuxcnc json", "--axis=x|y|z --output=velocity|drive --units=mm|inch", cl::cli::cmdCapture},
    {"ballbar", "SCENARIO_OR_CAPTURE.json --out DIR", "circular test: ballbar.json with the ISO 230-4 figures", "",
     "--out=DIR --quiet", [](const std::string&, const Args& a) { return cl::cli::cmdBallbar(a); }},
    {"bode", "SCENARIO_OR_CAPTURE.json --out DIR",
     "exact loop analysis per axis: frequency.json (margins, K_v), bode.csv; a capture: measured T, G", "",
     "--out=DIR --points=N --f-min-hz=N --measured=prbs|chirp --amplitude=N --segment=N --periodic --quiet",
     [](const std::string&, const Args& a) { return cl::cli::cmdBode(a); }},
    {"autotune", "SCENARIO.json --axis x|y|z --out DIR", "relay autotune of one axis: autotune.json (K_u, T_u, PID gains)", "",
     "--out=DIR --axis=x|y|z --rule=zn|tl|no_overshoot --relay=N --hysteresis=N --max-time=N --quiet",
     [](const std::string&, const Args& a) { return cl::cli::cmdAutotune(a); }},
    {"docs", "scenario", "print the scenario key reference (Markdown)", "scenario", "",
     [](const std::string&, const Args& a) { return cl::cli::cmdDocs(a); }},
};

const Command* findCommand(std::string_view name) {
  for (const Command& c : kCommands)
    if (c.name == name) return &c;
  return nullptr;
}

void usage(std::ostream& os) {
  os << "usage: contourlab-cli COMMAND ARGUMENTS [OPTIONS]\n"
        "       contourlab-cli COMMAND --help | --help | --version\n"
        "commands:\n";
  for (const Command& c : kCommands) {
    const std::string head = std::string(c.name) + " " + std::string(c.synopsis);
    os << "  " << std::left << std::setw(38) << head;
    if (head.size() >= 38) os << "\n  " << std::setw(38) << "";
    os << " " << c.summary << "\n";
  }
  os << "Bad input exits with code 2 and one line 'error: FILE:LINE:COL: ...'; a diverging run exits 3.\n"
        "More: man contourlab-cli, and docs/cli.md.\n";
}

// `contourlab-cli COMMAND --help`: the row of the table, options included.
void commandUsage(const Command& c, std::ostream& os) {
  os << "usage: contourlab-cli " << c.name << " " << c.synopsis << "\n  " << c.summary << "\n";
  if (!c.options.empty()) {
    os << "options:";
    std::string opts(c.options);
    for (char& ch : opts)
      if (ch == '=') ch = ' ';
    os << " " << opts << "\n";
  }
}

// Machine-readable table for the man page and completion generators: one line per
// command, fields separated by tabs: name, synopsis, summary, words, options.
void printCommandTable(std::ostream& os) {
  for (const Command& c : kCommands)
    os << c.name << '\t' << c.synopsis << '\t' << c.summary << '\t' << c.words << '\t' << c.options << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cl::cli;
  cl::util::keepFreedMemoryForReuse();  // study runs reuse the same buffers
  cl::util::useHugePagesForHeap();
  startRanks(argc, argv);               // MPI ranks under mpirun (study, tune)
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  std::string cmd = argv[1];
  Args args(argv + 2, argv + argc);
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      if (cmd == "help" && args.size() == 1) {
        if (const Command* c = findCommand(args[0])) {
          commandUsage(*c, std::cout);
          return 0;
        }
        return fail("unknown command '" + args[0] + "' (try --help)");
      }
      usage(std::cout);
      return 0;
    }
    if (cmd == "--version" || cmd == "-V") {
      std::cout << "contourlab-cli " << CONTOURLAB_VERSION_FULL << "\n";
      return 0;
    }
    if (cmd == "--commands") {
      printCommandTable(std::cout);
      return 0;
    }
    const Command* c = findCommand(cmd);
    if (!c) return fail("unknown command '" + cmd + "' (try --help)");
    // A command's own --help wins where it has one (gcode lists its options itself).
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h") &&
        c->options.find("--help") == std::string_view::npos) {
      commandUsage(*c, std::cout);
      return 0;
    }
    return c->run(cmd, args);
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
