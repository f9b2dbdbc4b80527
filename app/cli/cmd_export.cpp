// contourlab-cli export linuxcnc SCENARIO.json --axis x [--output velocity|drive] [--units mm|inch]
// contourlab-cli export json SCENARIO.json
// Our gains in LinuxCNC's HAL pid terms (SPEC section 10, docs/captures.md).
#include <iostream>

#include "capture/export_gains.h"
#include "commands.h"
#include "io/scenario_io.h"
#include "util/error.h"

namespace cl::cli {

int cmdExport(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--axis", true}, {"--output", true}, {"--units", true}});
  const char* usage =
      "usage: contourlab-cli export linuxcnc SCENARIO.json --axis x|y|z [--output velocity|drive] "
      "[--units mm|inch] | export json SCENARIO.json";
  if (pa.positional.size() != 2) return fail(usage);
  const std::string& what = pa.positional[0];
  if (what != "linuxcnc" && what != "json") return fail(usage);
  io::LoadedScenario ls = io::readScenarioFile(pa.positional[1]);
  const Scenario& s = ls.scenario;
  if (what == "json") {
    if (pa.has("--axis") || pa.has("--output") || pa.has("--units")) return fail("export json takes no options");
    std::cout << capture::gainsJson(s).dump(2) << "\n";
    return 0;
  }
  if (!pa.has("--axis")) return fail("export linuxcnc: --axis x|y|z is required");
  const std::string axis = pa.value("--axis");
  int a = -1;
  for (int i = 0; i < s.naxes(); ++i)
    if (s.axes[i].name == axis) a = i;
  if (a < 0) return fail("export linuxcnc: the scenario has no axis '" + axis + "'");
  const std::string units = pa.value("--units", "mm");
  capture::HalPid p = capture::halPid(s.axes[a], s.T(), pa.value("--output"), units);
  std::cout << capture::linuxcncIni(s, a, p, units);
  return 0;
}

}  // namespace cl::cli
