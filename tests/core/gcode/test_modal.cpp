// The modal state machine: units, distance modes, offsets (G54-G59.3, G92,
// G52, G53, G10), feed modes, the order of execution inside a block, warnings.
#include "gcode_test_util.h"

namespace cl::gcode {
namespace {

using testing::err;
using testing::near3;
using testing::run;

TEST(Modal, UnitsConvertToMillimetres) {
  Program p = run("G20 G0 X1 Y2\nG21 G0 X1\n");
  ASSERT_EQ(p.moves.size(), 2u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(25.4, 50.8, 0)));
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(1, 50.8, 0)));
  GcodeOptions inch;
  inch.inch = true;
  EXPECT_TRUE(near3(run("G0 X2\n", inch).moves[0].to, Vec3(50.8, 0, 0)));
}

TEST(Modal, FeedIsMillimetresPerSecond) {
  Program p = run("G21 F600 G1 X10\nG20 G1 X1\nF10\nG1 X2\n");
  ASSERT_EQ(p.moves.size(), 3u);
  EXPECT_DOUBLE_EQ(p.moves[0].feed, 10.0);  // 600 mm/min
  EXPECT_DOUBLE_EQ(p.moves[1].feed, 10.0);  // a physical feed survives G20
  EXPECT_NEAR(p.moves[2].feed, 10 * 25.4 / 60.0, 1e-12);  // F10 inch/min
}

TEST(Modal, FeedBeforeUnitsInTheSameBlock) {
  // Order of execution: F (step 4) comes before G20 (step 16), so F is read in mm.
  Program p = run("G21\nG20 F120 G1 X1\n");
  ASSERT_EQ(p.moves.size(), 1u);
  EXPECT_DOUBLE_EQ(p.moves[0].feed, 2.0);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0].formatted(),
            "warning: p.ngc:2:5: F in the same block as G20 is read in the units before the change "
            "(LinuxCNC's order of execution)");
}

TEST(Modal, InverseTimeAndPerRevolution) {
  Program p = run("G93 G1 X30 F2\nG95 S600 F0.1 G1 X40\n");
  ASSERT_EQ(p.moves.size(), 2u);
  EXPECT_DOUBLE_EQ(p.moves[0].feed, 1.0);   // 30 mm in 1/2 min = 1 mm/s
  EXPECT_DOUBLE_EQ(p.moves[1].feed, 1.0);   // 0.1 mm/rev * 600 rev/min
  EXPECT_EQ(err("G93 G1 X30 F2\nG1 X40\n"), "error: p.ngc:2:1: G1 in inverse time mode (G93) needs an F word");
  EXPECT_EQ(err("G1 X1\n"), "error: p.ngc:1:1: G1 with zero feed rate (no F word yet)");
  EXPECT_EQ(err("G95 F1 G1 X1\n"), "error: p.ngc:1:8: G1 in feed per revolution mode (G95) with zero spindle speed");
}

TEST(Modal, IncrementalAndAbsolute) {
  Program p = run("G0 X1 Y1\nG91 G0 X1 Y-2\nX1\nG90 X0\n");
  ASSERT_EQ(p.moves.size(), 4u);
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(2, -1, 0)));
  EXPECT_TRUE(near3(p.moves[2].to, Vec3(3, -1, 0)));
  EXPECT_TRUE(near3(p.moves[3].to, Vec3(0, -1, 0)));
}

TEST(Modal, WorkOffsets) {
  Program p = run(
      "G10 L2 P2 X10 Y20\n"   // G55 origin at machine (10, 20)
      "G55 G0 X1 Y1\n"        // -> (11, 21)
      "G54 G0 X1 Y1\n"        // G54 origin is 0 -> (1, 1)
      "G55 G53 G0 X3 Y3\n"    // machine coordinates, whatever the system
      "G10 L20 P1 X0 Y0\n"    // G54 origin := here (3, 3)
      "G54 G0 X1\n"           // -> (4, 3)
      "#5221 = 100\n"         // G54 X origin by parameter
      "G0 X0\n");             // -> (100, 3)
  ASSERT_EQ(p.moves.size(), 5u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(11, 21, 0)));
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(1, 1, 0)));
  EXPECT_TRUE(near3(p.moves[2].to, Vec3(3, 3, 0)));
  EXPECT_TRUE(near3(p.moves[3].to, Vec3(4, 3, 0)));
  EXPECT_TRUE(near3(p.moves[4].to, Vec3(100, 3, 0)));
}

TEST(Modal, G92Offsets) {
  Program p = run(
      "G0 X5 Y5\n"
      "G92 X0 Y0\n"     // here is now (0, 0)
      "G0 X1\n"         // machine (6, 5)
      "G92.2\n"         // offsets off, parameters kept
      "G0 X1\n"         // machine (1, 5)
      "G92.3\n"         // offsets back from the parameters
      "G0 X2\n"         // machine (7, 5)
      "G92.1\n"         // offsets and parameters cleared
      "G92.3\n"
      "G0 X2\n"         // machine (2, 5)
      "G52 X10\n"       // a local offset of 10
      "G0 X2\n");       // machine (12, 5)
  ASSERT_EQ(p.moves.size(), 6u);
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(6, 5, 0)));
  EXPECT_TRUE(near3(p.moves[2].to, Vec3(1, 5, 0)));
  EXPECT_TRUE(near3(p.moves[3].to, Vec3(7, 5, 0)));
  EXPECT_TRUE(near3(p.moves[4].to, Vec3(2, 5, 0)));
  EXPECT_TRUE(near3(p.moves[5].to, Vec3(12, 5, 0)));
}

TEST(Modal, ReferencePoints) {
  Program p = run("G0 X5 Y5 Z5\nG28.1\nG0 X0 Y0 Z0\nG28 Z2\nG0 X9\nG30\n");
  // G28 Z2: through (0, 0, 2) to the stored Z only; G30 (never set) -> origin.
  ASSERT_EQ(p.moves.size(), 6u);
  EXPECT_TRUE(near3(p.moves[2].to, Vec3(0, 0, 2)));
  EXPECT_TRUE(near3(p.moves[3].to, Vec3(0, 0, 5)));
  EXPECT_TRUE(near3(p.moves[5].to, Vec3(0, 0, 0)));
}

TEST(Modal, PolarCoordinates) {
  Program p = run("G0 @10 ^90\nG91 G0 ^90\n@5\n");
  ASSERT_EQ(p.moves.size(), 3u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(0, 10, 0)));
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(-10, 0, 0)));  // 90 degrees more
  EXPECT_TRUE(near3(p.moves[2].to, Vec3(-15, 0, 0)));  // 5 mm more radius
  EXPECT_EQ(err("G0 @1 X2\n"), "error: p.ngc:1:4: polar coordinates (@, ^) cannot be combined with X or Y");
  EXPECT_EQ(err("G18 G0 @1\n"), "error: p.ngc:1:8: polar coordinates (@, ^) need the XY plane (G17)");
}

TEST(Modal, AssignmentsTakeEffectAfterTheBlock) {
  // #2 = #1 reads the old #1 (0); X#1 reads the old #1 as well.
  Program p = run("#1 = 3 #2 = [#1 + 1] G0 X#1 Y#2\nG0 X#1 Y#2\n");
  ASSERT_EQ(p.moves.size(), 1u);  // the first block goes to (0, 0): no move
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(3, 1, 0)));
}

TEST(Modal, SavedStateRestoresUnitsAndModes) {
  Program p = run("G21 G90\nM70\nG20 G91\nM72\nG0 X1\n");
  ASSERT_EQ(p.moves.size(), 1u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(1, 0, 0)));
  EXPECT_EQ(err("M72\n"), "error: p.ngc:1:1: M72 without a state saved by M70 or M73");
}

TEST(Modal, ProgramEnd) {
  Program p = run("G0 X1\nM2\nG0 X2\n");
  EXPECT_EQ(p.moves.size(), 1u);
  p = run("%\nG0 X1\n%\nG0 X2\n");
  EXPECT_EQ(p.moves.size(), 1u);
  EXPECT_TRUE(p.warnings.empty());
  p = run("%\nG0 X1\n");
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0].formatted(), "warning: p.ngc:1:1: the program opens with '%' but has no closing '%'");
}

TEST(Modal, WarningsOncePerCodeAtTheFirstLine) {
  Program p = run("F100\nG41 D1 G1 X1\nG40\nG42 G1 X2\nG41 G1 X3\nG43 H1\nM101\nG1 A5 X4\n");
  ASSERT_EQ(p.warnings.size(), 5u);
  EXPECT_EQ(p.warnings[0].formatted(),
            "warning: p.ngc:2:1: G41: cutter radius compensation is ignored: the path is the programmed contour, "
            "not the tool centre");
  EXPECT_EQ(p.warnings[1].loc.line, 4);  // G42
  EXPECT_EQ(p.warnings[2].formatted(),
            "warning: p.ngc:6:1: G43: tool length offsets are ignored (no tool table): Z is taken as programmed");
  EXPECT_EQ(p.warnings[3].formatted(), "warning: p.ngc:7:1: M101: user M-codes (M100-M199) are ignored");
  EXPECT_EQ(p.warnings[4].formatted(), "warning: p.ngc:8:4: A words are ignored: the path has X, Y and Z only");
  EXPECT_EQ(p.moves.size(), 4u);
  // G43.1 takes the Z of its line: no move, just the warning.
  Program q = run("F100 G1 X1\nG43.1 Z5\n");
  EXPECT_EQ(q.moves.size(), 1u);
  EXPECT_EQ(q.warnings.size(), 1u);
}

TEST(Modal, Errors) {
  EXPECT_EQ(err("G1 F10 X1\nG80\nX2\n"), "error: p.ngc:3:1: axis words with no motion mode to use them (G80 is active)");
  EXPECT_EQ(err("G80 X2\n"), "error: p.ngc:1:5: G80 cannot take axis words");
  EXPECT_EQ(err("G92 G0 X1\n"), "error: p.ngc:1:5: G92 and G0 in one block both want the axis words");
  EXPECT_EQ(err("G53 G2 X1 Y1 R1\n"), "error: p.ngc:1:1: G53 needs G0 or G1");
  EXPECT_EQ(err("G0 I1 X2\n"), "error: p.ngc:1:4: I word with no G2, G3, G5, G5.1 or G87 to use it");
  EXPECT_EQ(err("G1 F1 R1 X2\n"), "error: p.ngc:1:7: R word with no G2, G3, G10 or canned cycle to use it");
  EXPECT_EQ(err("G76 X1\n"), "error: p.ngc:1:1: G76: the lathe threading cycle G76 is not supported");
  EXPECT_EQ(err("G38.2 Z-5 F10\n"),
            "error: p.ngc:1:1: G38.2: probing moves (G38.x) are not supported: their end point depends on the probe");
  EXPECT_EQ(err("G7\n"), "error: p.ngc:1:1: G7: lathe diameter mode G7 is not supported (X would be read as a diameter)");
  EXPECT_EQ(err("G4\n"), "error: p.ngc:1:1: G4 needs P (the dwell time in seconds)");
  EXPECT_EQ(err("G10 L2 P1 R30 X0\n"), "error: p.ngc:1:11: coordinate system rotation (G10 L2 R) is not supported");
  EXPECT_EQ(err("#5420 = 1\n"), "error: p.ngc:1:1: parameter #5420 is read-only");
  EXPECT_EQ(err("#<_x> = 1\n"), "error: p.ngc:1:1: parameter #<_x> is read-only");
}

TEST(Modal, DwellsAddUp) {
  Program p = run("G4 P0.5\nG4 P1.25\n");
  EXPECT_DOUBLE_EQ(p.dwellSeconds, 1.75);
}

TEST(Modal, PredefinedParameters) {
  Program p = run("G20 G91 F10 G0 X1\nG90 G0 X#<_x> Y[#<_imperial> + #<_incremental> * 10 + #<_feed>]\n");
  ASSERT_EQ(p.moves.size(), 2u);
  // _x = 1 inch; _imperial = 1, _incremental = 1 (read before the block's G90
  // runs), _feed = 0.4 inch/min: F10 was read before G20, in mm/min.
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(25.4, (11 + 10 / 25.4) * 25.4, 0)));
}

}  // namespace
}  // namespace cl::gcode
