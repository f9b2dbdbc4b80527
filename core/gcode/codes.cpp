#include "gcode/codes.h"

namespace cl::gcode {

CodeInfo gCode(int g) {
  using S = Support;
  switch (g) {
    // group 0: non-modal
    case 40: return {kGNonModal, S::Executed, "dwell"};
    case 100: return {kGNonModal, S::Executed, "coordinate system data"};
    case 280: case 281: case 300: case 301: return {kGNonModal, S::Executed, "reference position"};
    case 520: return {kGNonModal, S::Executed, "local offset"};
    case 530: return {kGNonModal, S::Executed, "machine coordinates"};
    case 920: case 921: case 922: case 923: return {kGNonModal, S::Executed, "axis offsets"};
    // group 1: motion
    case 0: case 10: case 20: case 30: return {kGMotion, S::Executed, "motion"};
    case 50: case 51: case 52: case 53: return {kGMotion, S::Executed, "spline motion"};
    case 330: return {kGMotion, S::Warn, "spindle-synchronized motion G33 is followed as a straight feed move at K*S"};
    case 331: return {kGMotion, S::Warn, "rigid tapping G33.1 is followed as a feed move in and out at K*S"};
    case 382: case 383: case 384: case 385:
      return {kGMotion, S::Refused, "probing moves (G38.x) are not supported: their end point depends on the probe"};
    case 700: case 710: case 711: case 712: case 720: case 721: case 722:
      return {kGMotion, S::Refused, "lathe roughing/finishing cycles (G70-G72) are not supported"};
    case 760: return {kGMotion, S::Refused, "the lathe threading cycle G76 is not supported"};
    case 880: return {kGMotion, S::Refused, "G88 is not supported: the operator retracts the tool by hand"};
    case 730: case 740: case 800: case 810: case 820: case 830: case 840: case 850: case 860: case 870: case 890:
      return {kGMotion, S::Executed, "canned cycle"};
    // group 2: plane
    case 170: case 180: case 190: return {kGPlane, S::Executed, "plane"};
    case 171: case 181: case 191:
      return {kGPlane, S::Refused, "the UVW planes G17.1/G18.1/G19.1 are not supported (X, Y, Z only)"};
    case 900: case 910: return {kGDistance, S::Executed, "distance mode"};
    case 901: case 911: return {kGArcDistance, S::Executed, "arc distance mode"};
    case 930: case 940: case 950: return {kGFeedMode, S::Executed, "feed mode"};
    case 200: case 210: return {kGUnits, S::Executed, "units"};
    case 400: return {kGCutterComp, S::Executed, "cutter compensation off"};
    case 410: case 411: case 420: case 421:
      return {kGCutterComp, S::Warn,
              "cutter radius compensation is ignored: the path is the programmed contour, not the tool centre"};
    case 430: case 431: case 432:
      return {kGToolLength, S::Warn, "tool length offsets are ignored (no tool table): Z is taken as programmed"};
    case 490: return {kGToolLength, S::Executed, "tool length offset off"};
    case 980: case 990: return {kGRetract, S::Executed, "retract mode"};
    case 540: case 550: case 560: case 570: case 580: case 590: case 591: case 592: case 593:
      return {kGCoordSystem, S::Executed, "coordinate system"};
    case 610: case 611: case 640: return {kGPathMode, S::Executed, "path control mode"};
    case 960: return {kGSpindleMode, S::Warn, "constant surface speed G96 is ignored (spindle speed only affects G95 and G33 feeds)"};
    case 970: return {kGSpindleMode, S::Executed, "spindle mode"};
    case 70: return {kGLathe, S::Refused, "lathe diameter mode G7 is not supported (X would be read as a diameter)"};
    case 80: return {kGLathe, S::Executed, "lathe radius mode"};
    default: return {};
  }
}

CodeInfo mCode(int m) {
  using S = Support;
  switch (m) {
    case 0: case 1: case 2: case 30: case 60: return {kMStop, S::Executed, "stop"};
    case 6: case 61: return {kMTool, S::Executed, "tool change"};
    case 3: case 4: case 5: case 19: return {kMSpindle, S::Executed, "spindle"};
    case 7: case 8: case 9: return {kMCoolant, S::Executed, "coolant"};
    case 48: case 49: case 50: case 51: case 52: case 53: return {kMOverride, S::Executed, "overrides"};
    case 62: case 63: case 64: case 65: case 66: case 67: case 68: return {kMIo, S::Executed, "I/O"};
    case 70: case 71: case 72: case 73: return {kMState, S::Executed, "modal state"};
    default:
      if (m >= 100 && m <= 199) return {kMUser, S::Warn, "user M-codes (M100-M199) are ignored"};
      return {};
  }
}

const char* gGroupName(int g) {
  switch (g) {
    case kGNonModal: return "non-modal";
    case kGMotion: return "motion";
    case kGPlane: return "plane";
    case kGDistance: return "distance mode";
    case kGArcDistance: return "arc distance mode";
    case kGFeedMode: return "feed mode";
    case kGUnits: return "units";
    case kGCutterComp: return "cutter compensation";
    case kGToolLength: return "tool length offset";
    case kGRetract: return "retract mode";
    case kGCoordSystem: return "coordinate system";
    case kGPathMode: return "path control";
    case kGSpindleMode: return "spindle mode";
    case kGLathe: return "lathe diameter mode";
    default: return "?";
  }
}

const char* mGroupName(int g) {
  switch (g) {
    case kMStop: return "stopping";
    case kMIo: return "I/O";
    case kMTool: return "tool change";
    case kMSpindle: return "spindle";
    case kMCoolant: return "coolant";
    case kMOverride: return "override";
    case kMUser: return "user";
    case kMState: return "modal state";
    default: return "?";
  }
}

std::string gName(int code10) {
  std::string s = "G" + std::to_string(code10 / 10);
  if (code10 % 10) s += "." + std::to_string(code10 % 10);
  return s;
}

}  // namespace cl::gcode
