// Program flow: O-word subroutines (arguments, local scope, return values,
// files), branches, loops and their limits, and structure errors.
#include <filesystem>
#include <fstream>

#include "gcode_test_util.h"

namespace cl::gcode {
namespace {

using testing::err;
using testing::near3;
using testing::run;

std::vector<double> xs(const Program& p) {
  std::vector<double> v;
  for (const Move& m : p.moves) v.push_back(m.to.x());
  return v;
}

TEST(Flow, SubroutineArgumentsAndScope) {
  Program p = run(
      "o<go> sub\n"
      "  #<local> = [#1 * 10]\n"
      "  #<_global> = #2\n"
      "  G0 X#<local> Y#2\n"
      "o<go> endsub\n"
      "#1 = 7\n"
      "o<go> call [1] [2]\n"
      "G0 X#1 Y#<_global>\n"          // #1 is back to 7; the global survives
      "o<go> call [3]\n");            // #2 is 0 in the second call
  ASSERT_EQ(p.moves.size(), 3u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(10, 2, 0)));
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(7, 2, 0)));
  EXPECT_TRUE(near3(p.moves[2].to, Vec3(30, 0, 0)));
  EXPECT_EQ(p.moves[0].line, 4);
}

TEST(Flow, LocalsAreLocal) {
  EXPECT_EQ(err("o1 sub\n#<a> = 1\no1 endsub\no1 call\nG0 X#<a>\n"), "error: p.ngc:5:5: undefined parameter #<a>");
}

TEST(Flow, ReturnValues) {
  Program p = run(
      "o<sq> sub\n"
      "  o<sq> if [#1 LT 0]\n"
      "    o<sq> return [0]\n"
      "  o<sq> endif\n"
      "o<sq> endsub [#1 * #1]\n"
      "o<sq> call [3]\n"
      "G0 X#<_value> Y#<_value_returned>\n"
      "o<sq> call [-3]\n"
      "G0 X#<_value>\n");
  ASSERT_EQ(p.moves.size(), 2u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(9, 1, 0)));
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(0, 1, 0)));
}

TEST(Flow, IfElseifElse) {
  const char* prog =
      "o1 if [#1 EQ 1]\n  G0 X1\n"
      "o1 elseif [#1 EQ 2]\n  G0 X2\n"
      "o1 else\n  G0 X3\n"
      "o1 endif\n"
      "G0 Y1\n";
  for (int v = 1; v <= 3; ++v) {
    Program p = run("#1 = " + std::to_string(v) + "\n" + prog);
    ASSERT_EQ(p.moves.size(), 2u) << v;
    EXPECT_DOUBLE_EQ(p.moves[0].to.x(), v);
    EXPECT_DOUBLE_EQ(p.moves[1].to.y(), 1.0);
  }
}

TEST(Flow, BranchesNotTakenAreNotEvaluated) {
  // After a true if, the elseif condition (a division by zero) is never read.
  Program p = run("o1 if [1]\n  G0 X1\no1 elseif [1 / 0]\n  G0 X2\no1 endif\n");
  ASSERT_EQ(p.moves.size(), 1u);
  EXPECT_EQ(err("o1 if [0]\n  G0 X1\no1 elseif [1 / 0]\no1 endif\n"), "error: p.ngc:3:14: division by zero");
}

TEST(Flow, AutoRestoreOnReturn) {
  // M73 in a subroutine: its G20 and G91 are undone when it returns.
  Program p = run("o1 sub\n  M73\n  G20 G91\n  G0 X1\no1 endsub\no1 call\nG0 X5\n");
  ASSERT_EQ(p.moves.size(), 2u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(25.4, 0, 0)));
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(5, 0, 0)));  // mm and absolute again
}

TEST(Flow, MissingFile) {
  try {
    readGcodeFile("/nonexistent/dir/x.ngc");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: /nonexistent/dir/x.ngc: cannot open file");
  }
}

TEST(Flow, Loops) {
  Program w = run("#1 = 0\no1 while [#1 LT 3]\n  #1 = [#1 + 1]\n  G0 X#1\no1 endwhile\n");
  EXPECT_EQ(xs(w), (std::vector<double>{1, 2, 3}));
  Program d = run("#1 = 10\no2 do\n  #1 = [#1 + 1]\n  G0 X#1\no2 while [#1 LT 3]\n");
  EXPECT_EQ(xs(d), (std::vector<double>{11}));  // a do loop runs once
  Program r = run("o3 repeat [4]\n  G91 G0 X1\no3 endrepeat\n");
  EXPECT_EQ(xs(r), (std::vector<double>{1, 2, 3, 4}));
  Program z = run("o3 repeat [0]\n  G0 X1\no3 endrepeat\nG0 X9\n");
  EXPECT_EQ(xs(z), (std::vector<double>{9}));
}

TEST(Flow, BreakAndContinue) {
  Program p = run(
      "#1 = 0\n"
      "o1 while [1]\n"
      "  #1 = [#1 + 1]\n"
      "  o2 if [#1 EQ 2]\n"
      "    o1 continue\n"
      "  o2 endif\n"
      "  o3 if [#1 GT 4]\n"
      "    o1 break\n"
      "  o3 endif\n"
      "  G0 X#1\n"
      "o1 endwhile\n"
      "o4 repeat [5]\n"
      "  o4 repeat [2]\n"   // a nested repeat with the same label is a different loop level
      "    G91 G0 Y1\n"
      "  o4 endrepeat\n"
      "  o5 if [1]\n    o4 break\n  o5 endif\n"
      "o4 endrepeat\n");
  std::vector<double> x;
  for (const Move& m : p.moves)
    if (m.to.y() == 0) x.push_back(m.to.x());
  EXPECT_EQ(x, (std::vector<double>{1, 3, 4}));
}

TEST(Flow, NestedCallsAndRecursionLimit) {
  Program p = run(
      "o<f> sub\n"
      "  o<f> if [#1 GT 0]\n"
      "    G91 G0 X1\n"
      "    o<f> call [#1 - 1]\n"
      "  o<f> endif\n"
      "o<f> endsub\n"
      "o<f> call [9]\n");  // ten nested calls: LinuxCNC's limit
  EXPECT_EQ(p.moves.size(), 9u);
  EXPECT_EQ(err("o<f> sub\n  o<f> call [#1 + 1]\no<f> endsub\no<f> call [0]\n"),
            "error: p.ngc:2:3: subroutine calls nested deeper than 10 levels (calling o<f>)");
}

TEST(Flow, RunawayLoop) {
  GcodeOptions o;
  o.maxLoopIterations = 1000;
  EXPECT_EQ(err("o1 while [1]\no1 endwhile\n", o),
            "error: p.ngc:2:1: runaway loop: more than 1000 loop iterations (at o1 endwhile); "
            "raise max_loop_iterations if the program needs them");
  EXPECT_EQ(err("o2 do\no2 while [1]\n", o),
            "error: p.ngc:2:1: runaway loop: more than 1000 loop iterations (at o2 while); "
            "raise max_loop_iterations if the program needs them");
  EXPECT_EQ(run("o3 repeat [1000]\no3 endrepeat\n", o).moves.size(), 0u);  // 999 jumps back
}

TEST(Flow, StructureErrors) {
  EXPECT_EQ(err("o1 endif\n"), "error: p.ngc:1:1: o1 endif without an open if");
  EXPECT_EQ(err("o1 if [1]\no2 endif\n"), "error: p.ngc:2:1: o2 endif does not match the open o1 if (line 1)");
  EXPECT_EQ(err("o1 while [1]\n"), "error: p.ngc:1:1: o1 while has no matching o1 endwhile");
  EXPECT_EQ(err("o1 sub\no1 sub\n"), "error: p.ngc:2:1: subroutine o1 is defined inside o1 sub (line 1)");
  EXPECT_EQ(err("o1 break\n"), "error: p.ngc:1:1: o1 break is not inside a loop o1");
  EXPECT_EQ(err("o1 return\n"), "error: p.ngc:1:1: o1 return is not inside subroutine o1");
  EXPECT_EQ(err("o1 frobnicate\n"), "error: p.ngc:1:4: unknown O-word keyword 'frobnicate'");
  EXPECT_EQ(err("o<x> call\n"),
            "error: p.ngc:1:1: unknown subroutine o<x> (no o<x> sub in this program and no x.ngc beside it)");
  EXPECT_EQ(err("o1 if [1] G0 X1\no1 endif\n"), "error: p.ngc:1:11: only a comment may follow an O-word");
  EXPECT_EQ(err("o1 if\no1 endif\n"), "error: p.ngc:1:6: o1 if needs a value, e.g. [#1 LT 10]");
  EXPECT_EQ(err("G0 o1 call\n"), "error: p.ngc:1:4: an O-word must start its block");
}

TEST(Flow, SubroutineFromFile) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "contourlab_gcode_sub_test";
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "shift.ngc");
    f << "o<shift> sub\nG0 X[#1 + 100]\no<shift> endsub\n";
  }
  {
    std::ofstream f(dir / "main.ngc");
    f << "o<shift> call [5]\nG0 Y1\n";
  }
  Program p = readGcodeFile((dir / "main.ngc").string());
  ASSERT_EQ(p.moves.size(), 2u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(105, 0, 0)));
  EXPECT_EQ(p.moves[0].file, 1);
  EXPECT_EQ(p.files[1], (dir / "shift.ngc").string());
  EXPECT_EQ(p.moves[1].file, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cl::gcode
