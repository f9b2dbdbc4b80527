// Canned cycles expanded into moves, compared with the sequences worked out by
// hand from LinuxCNC's cycle definitions (interp_cycles.cc).
#include <sstream>

#include "gcode_test_util.h"

namespace cl::gcode {
namespace {

using testing::err;
using testing::run;

// "R x,y,z" for rapids and "F x,y,z" for feeds, from move `first` on.
std::string trace(const Program& p, std::size_t first = 0) {
  std::ostringstream os;
  for (std::size_t i = first; i < p.moves.size(); ++i) {
    const Move& m = p.moves[i];
    os << (m.kind == MoveKind::Rapid ? "R " : "F ") << m.to.x() << "," << m.to.y() << "," << m.to.z() << "\n";
  }
  return os.str();
}

TEST(Cycles, G81RetractToOldZOrR) {
  Program old = run("G0 X0 Y0 Z10\nF60\nG98 G81 X5 Y5 Z-2 R1\nX10\n");
  EXPECT_EQ(trace(old, 1),
            "R 5,5,10\nR 5,5,1\nF 5,5,-2\nR 5,5,10\n"
            "R 10,5,10\nR 10,5,1\nF 10,5,-2\nR 10,5,10\n");
  Program r = run("G0 X0 Y0 Z10\nF60\nG99 G81 X5 Y5 Z-2 R1\nX10\n");
  EXPECT_EQ(trace(r, 1),
            "R 5,5,10\nR 5,5,1\nF 5,5,-2\nR 5,5,1\n"
            "R 10,5,1\nF 10,5,-2\nR 10,5,1\n");
}

TEST(Cycles, StartBelowTheRPlane) {
  Program p = run("G0 Z-1\nF60\nG81 X5 Z-3 R2\n");
  EXPECT_EQ(trace(p, 1), "R 0,0,2\nR 5,0,2\nF 5,0,-3\nR 5,0,2\n");
}

TEST(Cycles, PeckDrilling) {
  // G83 rapids out to R after every peck and back to 0.254 mm above the last depth.
  Program g83 = run("G0 X0 Y0 Z5\nF60\nG83 Z-10 R2 Q4\n");
  EXPECT_EQ(trace(g83, 1),
            "R 0,0,2\nF 0,0,-2\nR 0,0,2\nR 0,0,-1.746\nF 0,0,-6\nR 0,0,2\nR 0,0,-5.746\nF 0,0,-10\nR 0,0,5\n");
  // G73 only backs off 0.254 mm.
  Program g73 = run("G0 X0 Y0 Z5\nF60\nG73 Z-10 R2 Q4\n");
  EXPECT_EQ(trace(g73, 1), "R 0,0,2\nF 0,0,-2\nR 0,0,-1.746\nF 0,0,-6\nR 0,0,-5.746\nF 0,0,-10\nR 0,0,5\n");
  // In inch the back-off is 0.010 inch.
  Program inch = run("G20 G0 X0 Y0 Z1\nF10\nG83 Z-0.5 R0.1 Q0.3\n");
  ASSERT_GE(inch.moves.size(), 5u);
  EXPECT_NEAR(inch.moves[4].to.z(), (-0.2 + 0.010) * 25.4, 1e-9);
}

TEST(Cycles, DwellAndBoring) {
  Program g82 = run("G0 Z5\nF60\nG82 X1 Z-1 R1 P0.5\nX2\n");
  EXPECT_DOUBLE_EQ(g82.dwellSeconds, 1.0);
  Program g85 = run("G0 Z5\nF60\nG85 Z-1 R1\n");
  EXPECT_EQ(trace(g85, 1), "R 0,0,1\nF 0,0,-1\nF 0,0,1\nR 0,0,5\n");
  Program g89 = run("G0 Z5\nF60\nG89 Z-1 R1 P2\n");
  EXPECT_EQ(trace(g89, 1), "R 0,0,1\nF 0,0,-1\nF 0,0,5\n");
  EXPECT_DOUBLE_EQ(g89.dwellSeconds, 2.0);
  Program g87 = run("G0 X0 Y0 Z10\nF60\nG87 X5 Y5 R2 Z-5 I1 J0 K-2\n");
  EXPECT_EQ(trace(g87, 1),
            "R 5,5,10\nR 5,5,2\nR 6,5,2\nR 6,5,-5\nR 5,5,-5\nF 5,5,-2\nF 5,5,-5\nR 6,5,-5\nR 6,5,10\nR 5,5,10\n");
}

TEST(Cycles, IncrementalRepeats) {
  // G91: R is relative to the start height (5), Z to R; L3 steps X by 10 each time.
  Program p = run("G0 X0 Y0 Z5\nF60\nG91 G81 X10 Y0 Z-3 R-3 L3\n");
  EXPECT_EQ(trace(p, 1),
            "R 10,0,5\nR 10,0,2\nF 10,0,-1\nR 10,0,5\n"
            "R 20,0,5\nR 20,0,2\nF 20,0,-1\nR 20,0,5\n"
            "R 30,0,5\nR 30,0,2\nF 30,0,-1\nR 30,0,5\n");
}

TEST(Cycles, OtherPlanes) {
  // G18: the cycle drills along Y; X and Z position the hole.
  Program p = run("G18 G0 X0 Y5 Z0\nF60\nG81 X2 Z3 Y-1 R1\n");
  EXPECT_EQ(trace(p, 1), "R 2,5,3\nR 2,1,3\nF 2,-1,3\nR 2,5,3\n");
}

TEST(Cycles, Errors) {
  EXPECT_EQ(err("F60\nG81 X1 Z-1\n"), "error: p.ngc:2:1: G81 needs R (the retract plane) the first time");
  EXPECT_EQ(err("F60\nG81 X1 R1\n"), "error: p.ngc:2:1: G81 needs Z (the bottom of the hole) the first time");
  EXPECT_EQ(err("F60\nG83 Z-1 R1\n"), "error: p.ngc:2:1: G83 needs Q (the peck depth)");
  EXPECT_EQ(err("F60\nG82 Z-1 R1\n"), "error: p.ngc:2:1: G82 needs P (the dwell time in seconds)");
  EXPECT_EQ(err("F60\nG81 Z1 R0\n"), "error: p.ngc:2:1: G81: R is below the bottom of the hole (Z)");
  EXPECT_EQ(err("G81 Z-1 R1\n"), "error: p.ngc:1:1: G81 with zero feed rate (no F word yet)");
  EXPECT_EQ(err("F60\nG93 G81 Z-1 R1 F1\n"), "error: p.ngc:2:5: canned cycles cannot run in inverse time mode (G93)");
  EXPECT_EQ(err("F60\nG81 Z-1 R1 L0\n"), "error: p.ngc:2:12: L (the number of repeats) must be a whole number >= 1");
  EXPECT_EQ(err("F60\nG83 Z-1000 R1 Q0.001\n"),
            "error: p.ngc:2:15: G83 would need more than 100000 pecks (Q too small)");
}

}  // namespace
}  // namespace cl::gcode
