// The G and M codes the reader knows, their modal groups (LinuxCNC numbering)
// and how each is handled: executed, accepted with a warning, or refused.
#pragma once

#include <string>

namespace cl::gcode {

// G codes are stored as ten times their value: G59.3 -> 593, G0 -> 0.
enum GGroup {
  kGNonModal = 0, kGMotion = 1, kGPlane = 2, kGDistance = 3, kGArcDistance = 4,
  kGFeedMode = 5, kGUnits = 6, kGCutterComp = 7, kGToolLength = 8, kGRetract = 10,
  kGCoordSystem = 12, kGPathMode = 13, kGSpindleMode = 14, kGLathe = 15, kGGroups = 16
};

enum MGroup {
  kMStop = 4, kMIo = 5, kMTool = 6, kMSpindle = 7, kMCoolant = 8, kMOverride = 9,
  kMUser = 10, kMState = 11, kMGroups = 12
};

enum class Support {
  Unknown,      // not a LinuxCNC code: error
  Executed,     // implemented
  Warn,         // accepted; its effect is left out, with a warning (once per code)
  Refused       // a LinuxCNC code whose effect would change the path: error
};

struct CodeInfo {
  int group = -1;
  Support support = Support::Unknown;
  const char* what = "";  // for warnings and errors
};

CodeInfo gCode(int code10);
CodeInfo mCode(int code);
const char* gGroupName(int group);
const char* mGroupName(int group);
// "G59.3", "G1"
std::string gName(int code10);

}  // namespace cl::gcode
