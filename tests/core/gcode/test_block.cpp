// Reading one block: words and their columns, modal groups, comments, block
// delete and deferred parameter assignments.
#include <gtest/gtest.h>

#include <string>

#include "gcode/block.h"

namespace cl::gcode {
namespace {

class NoParams : public ParamAccess {
 public:
  double numbered(int i) const override { return i == 1 ? 4.0 : 0.0; }
  bool named(std::string_view, double&) const override { return false; }
};

class BlockTest : public ::testing::Test {
 protected:
  Block read(const std::string& s, bool blockDelete = true) {
    text = s;
    Cursor c(text, &file, 3);
    Evaluator ev(params);
    Block b;
    readBlock(c, ev, blockDelete, b);
    return b;
  }
  std::string error(const std::string& s) {
    try {
      read(s);
    } catch (const InputError& e) {
      return e.formatted();
    }
    return "";
  }
  NoParams params;
  std::string file = "b.ngc";
  std::string text;
};

TEST_F(BlockTest, WordsGroupsAndColumns) {
  Block b = read("N10 g1 X1.5 y-2 F#1 (feed) M3 S1000");
  ASSERT_TRUE(b.any);
  EXPECT_EQ(b.gCodeOf(kGMotion), 10);
  EXPECT_EQ(b.g[kGMotion].col, 5);
  EXPECT_TRUE(b.has('x'));
  EXPECT_DOUBLE_EQ(b.get('x'), 1.5);
  EXPECT_EQ(b['x'].col, 8);
  EXPECT_DOUBLE_EQ(b.get('y'), -2.0);
  EXPECT_DOUBLE_EQ(b.get('f'), 4.0);
  EXPECT_EQ(b.m[kMSpindle].code, 3);
  EXPECT_DOUBLE_EQ(b.get('s'), 1000.0);
  EXPECT_FALSE(b.has('z'));
  EXPECT_TRUE(b.axisWords());
}

TEST_F(BlockTest, DecimalGCodes) {
  Block b = read("G59.3 G91.1 G17");
  EXPECT_EQ(b.gCodeOf(kGCoordSystem), 593);
  EXPECT_EQ(b.gCodeOf(kGArcDistance), 911);
  EXPECT_EQ(b.gCodeOf(kGPlane), 170);
  EXPECT_FALSE(b.axisWords());
}

TEST_F(BlockTest, CommentsAndBlanks) {
  EXPECT_FALSE(read("(only a comment)").any);
  EXPECT_FALSE(read("(MSG, hello) ; and more").any);
  EXPECT_FALSE(read("   ").any);
  EXPECT_FALSE(read("%").any);
  Block b = read("G 0 X 1 0 ; X20");
  EXPECT_DOUBLE_EQ(b.get('x'), 10.0);
}

TEST_F(BlockTest, BlockDelete) {
  EXPECT_FALSE(read("/G1 X5").any);
  Block b = read("/G1 X5", false);
  EXPECT_TRUE(b.any);
  EXPECT_DOUBLE_EQ(b.get('x'), 5.0);
}

TEST_F(BlockTest, AssignmentsAreKeptAside) {
  Block b = read("#2 = [#1 + 1] #<depth> = -3 G0");
  ASSERT_EQ(b.assigns.size(), 2u);
  EXPECT_EQ(b.assigns[0].number, 2);
  EXPECT_DOUBLE_EQ(b.assigns[0].value, 5.0);
  EXPECT_EQ(b.assigns[1].number, 0);
  EXPECT_EQ(b.name(b.assigns[1]), "depth");
  EXPECT_DOUBLE_EQ(b.assigns[1].value, -3.0);
  EXPECT_EQ(b.gCodeOf(kGMotion), 0);
}

TEST_F(BlockTest, Errors) {
  EXPECT_EQ(error("G1 G2 X1"), "error: b.ngc:3:4: two G codes of modal group 1 (motion) in one block: G1 and G2");
  EXPECT_EQ(error("G20 G21"), "error: b.ngc:3:5: two G codes of modal group 6 (units) in one block: G20 and G21");
  EXPECT_EQ(error("M3 M5"), "error: b.ngc:3:4: two M codes of modal group 7 (spindle) in one block: M3 and M5");
  EXPECT_EQ(error("X1 Y2 X3"), "error: b.ngc:3:7: two X words in one block");
  EXPECT_EQ(error("G12"), "error: b.ngc:3:1: unknown G code G12");
  EXPECT_EQ(error("G1.25"), "error: b.ngc:3:1: bad G code G1.25");
  EXPECT_EQ(error("M1000"), "error: b.ngc:3:1: unknown M code M1000");
  EXPECT_EQ(error("G1 (open"), "error: b.ngc:3:4: unterminated comment (missing ')')");
  EXPECT_EQ(error("G1 (a (b))"), "error: b.ngc:3:7: nested comment: '(' inside a comment");
  EXPECT_EQ(error("G1 N10"), "error: b.ngc:3:4: an N word must be the first word of a block");
  EXPECT_EQ(error("G1 X1 & Y2"), "error: b.ngc:3:7: unexpected character '&'");
  EXPECT_EQ(error("#1 X5"), "error: b.ngc:3:4: expected '=' in a parameter assignment");
  EXPECT_EQ(error("G1 X"), "error: b.ngc:3:5: a value is missing at the end of the line");
  EXPECT_EQ(error("G1 % X1"), "error: b.ngc:3:4: '%' must be alone on its line");
}

}  // namespace
}  // namespace cl::gcode
