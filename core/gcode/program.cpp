#include "gcode/program.h"

namespace cl::gcode {

std::string Warning::formatted() const {
  std::string s = "warning: ";
  if (!loc.file.empty()) {
    s += loc.file;
    if (loc.line > 0) {
      s += ":" + std::to_string(loc.line);
      if (loc.col > 0) s += ":" + std::to_string(loc.col);
    }
    s += ": ";
  }
  return s + message;
}

const char* kindName(MoveKind k) {
  switch (k) {
    case MoveKind::Rapid: return "rapid";
    case MoveKind::Line: return "line";
    case MoveKind::Arc: return "arc";
    case MoveKind::Spline: return "spline";
  }
  return "?";
}

const char* planeName(Plane p) {
  switch (p) {
    case Plane::XY: return "xy";
    case Plane::ZX: return "zx";
    case Plane::YZ: return "yz";
  }
  return "?";
}

}  // namespace cl::gcode
