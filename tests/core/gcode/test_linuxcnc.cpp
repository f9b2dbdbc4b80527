// LinuxCNC's own sample programs against the canonical output of LinuxCNC's
// rs274 (tests/data/gcode/linuxcnc/README.md): every move of ours ends where
// rs274's does, in machine coordinates (canon position + G5x origin + G92
// offset), with the same kind (traverse or feed). rs274 prints 4 decimals, so the
// points agree to half a unit of the last digit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gcode/gcode.h"

namespace cl::gcode {
namespace {

std::string dataFile(const std::string& name) {
  return std::string(CONTOURLAB_SOURCE_DIR) + "/tests/data/gcode/linuxcnc/" + name;
}

struct CanonMove {
  bool feed;
  Vec3 to;  // machine coordinates, mm
  int canonLine;
};

// The moves of a canon file, with the zero-length ones left out (we drop moves
// shorter than 1 nm). Units, G5x origin and G92 offset follow the file.
std::vector<CanonMove> readCanon(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<CanonMove> out;
  double unit = 1.0;
  Vec3 g5x = Vec3::Zero(), g92 = Vec3::Zero(), pos = Vec3::Zero();
  std::string line;
  int n = 0;
  auto args = [](const std::string& s) {
    std::vector<double> v;
    std::string inner = s.substr(s.find('(') + 1);
    inner = inner.substr(0, inner.rfind(')'));
    std::stringstream ss(inner);
    std::string tok;
    while (std::getline(ss, tok, ',')) v.push_back(std::stod(tok));
    return v;
  };
  while (std::getline(in, line)) {
    ++n;
    std::size_t p = line.find("N..... ");
    if (p == std::string::npos) continue;
    std::string call = line.substr(p + 7);
    if (call.rfind("USE_LENGTH_UNITS(CANON_UNITS_INCHES)", 0) == 0) unit = 25.4;
    else if (call.rfind("USE_LENGTH_UNITS(CANON_UNITS_MM)", 0) == 0) unit = 1.0;
    else if (call.rfind("SET_G5X_OFFSET(", 0) == 0) {
      auto v = args(call);
      g5x = Vec3(v[1], v[2], v[3]) * unit;
    } else if (call.rfind("SET_G92_OFFSET(", 0) == 0) {
      auto v = args(call);
      g92 = Vec3(v[0], v[1], v[2]) * unit;
    } else if (call.rfind("STRAIGHT_TRAVERSE(", 0) == 0 || call.rfind("STRAIGHT_FEED(", 0) == 0) {
      auto v = args(call);
      Vec3 to = Vec3(v[0], v[1], v[2]) * unit + g5x + g92;
      if ((to - pos).norm() > 1e-9) out.push_back({call[9] == 'F', to, n});
      pos = to;
    } else if (call.rfind("ARC_FEED(", 0) == 0) {
      ADD_FAILURE() << "ARC_FEED is not compared by this test (line " << n << ")";
    }
  }
  return out;
}

void compareWithRs274(const std::string& program) {
  std::vector<CanonMove> canon = readCanon(dataFile(program + ".canon"));
  Program p = readGcodeFile(dataFile(program + ".ngc"), {});
  ASSERT_EQ(p.moves.size(), canon.size()) << program;
  const double tol = 0.5e-4 * 25.4 + 1e-9;  // half the last printed digit (inch)
  for (std::size_t i = 0; i < canon.size(); ++i) {
    const Move& m = p.moves[i];
    EXPECT_EQ(m.kind != MoveKind::Rapid, canon[i].feed) << program << " move " << i << " (canon line "
                                                        << canon[i].canonLine << ")";
    EXPECT_LE((m.to - canon[i].to).cwiseAbs().maxCoeff(), tol)
        << program << " move " << i << " (canon line " << canon[i].canonLine << "): ours [" << m.to.transpose()
        << "], rs274 [" << canon[i].to.transpose() << "]";
  }
}

TEST(LinuxCnc, PolarNgcMatchesRs274) { compareWithRs274("polar"); }
TEST(LinuxCnc, HoleCircleNgcMatchesRs274) { compareWithRs274("hole-circle"); }

// The bolt circle of hole-circle.ngc by hand: six holes 60 degrees apart on a
// 1.5 inch radius, starting one step after the 0-degree position.
TEST(LinuxCnc, HoleCircleIsASixHoleBoltCircle) {
  Program p = readGcodeFile(dataFile("hole-circle.ngc"), {});
  int holes = 0;
  for (const Move& m : p.moves) {
    if (m.kind == MoveKind::Rapid || m.to.z() > -0.4 * 25.4 + 1e-9) continue;
    ++holes;
    double ang = holes * 60.0 * 3.14159265358979323846 / 180.0;
    EXPECT_NEAR(m.to.x(), 1.5 * 25.4 * std::cos(ang), 1e-9);
    EXPECT_NEAR(m.to.y(), 1.5 * 25.4 * std::sin(ang), 1e-9);
  }
  EXPECT_EQ(holes, 6);
}

}  // namespace
}  // namespace cl::gcode
