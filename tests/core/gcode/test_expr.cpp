// The expression evaluator on its own: numbers, operators and their
// precedence, functions, parameters, and every error with its column.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "gcode/expr.h"

namespace cl::gcode {
namespace {

class FakeParams : public ParamAccess {
 public:
  std::map<int, double> num;
  std::map<std::string, double, std::less<>> named_;
  double numbered(int i) const override {
    auto it = num.find(i);
    return it == num.end() ? 0.0 : it->second;
  }
  bool named(std::string_view n, double& v) const override {
    auto it = named_.find(n);
    if (it == named_.end()) return false;
    v = it->second;
    return true;
  }
};

class ExprTest : public ::testing::Test {
 protected:
  FakeParams params;
  double eval(const std::string& s) {
    text = s;
    Cursor c(text, &file, 7);
    Evaluator ev(params);
    double v = ev.real(c);
    rest = c.peek();
    return v;
  }
  // The formatted error of evaluating s, or "" if it evaluates.
  std::string error(const std::string& s) {
    try {
      eval(s);
    } catch (const InputError& e) {
      return e.formatted();
    }
    return "";
  }
  std::string file = "t.ngc";
  std::string text;
  char rest = 0;
};

TEST_F(ExprTest, Numbers) {
  EXPECT_DOUBLE_EQ(eval("12.5"), 12.5);
  EXPECT_DOUBLE_EQ(eval(".5"), 0.5);
  EXPECT_DOUBLE_EQ(eval("5."), 5.0);
  EXPECT_DOUBLE_EQ(eval("-2.25"), -2.25);
  EXPECT_DOUBLE_EQ(eval("+3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("1 0.5"), 10.5);  // blanks are ignored, as LinuxCNC does
  EXPECT_DOUBLE_EQ(eval("--4"), 4.0);
}

TEST_F(ExprTest, StopsAfterTheValue) {
  EXPECT_DOUBLE_EQ(eval("[1+2]x5"), 3.0);
  EXPECT_EQ(rest, 'x');
  EXPECT_DOUBLE_EQ(eval("3y"), 3.0);
  EXPECT_EQ(rest, 'y');
}

TEST_F(ExprTest, PrecedenceAndAssociativity) {
  EXPECT_DOUBLE_EQ(eval("[1 + 2 * 3]"), 7.0);
  EXPECT_DOUBLE_EQ(eval("[[1 + 2] * 3]"), 9.0);
  EXPECT_DOUBLE_EQ(eval("[10 - 4 - 3]"), 3.0);       // left to right
  EXPECT_DOUBLE_EQ(eval("[12 / 3 / 2]"), 2.0);
  EXPECT_DOUBLE_EQ(eval("[2 ** 3 ** 2]"), 64.0);     // (2**3)**2, equal precedence left to right
  EXPECT_DOUBLE_EQ(eval("[2 * 3 ** 2]"), 18.0);      // ** binds tighter than *
  EXPECT_DOUBLE_EQ(eval("[1 + 2 EQ 3]"), 1.0);       // + binds tighter than EQ
  EXPECT_DOUBLE_EQ(eval("[1 LT 2 AND 2 LT 1]"), 0.0);
  EXPECT_DOUBLE_EQ(eval("[0 OR 1 XOR 1]"), 0.0);     // (0 OR 1) XOR 1
  EXPECT_DOUBLE_EQ(eval("[-2 ** 2]"), 4.0);          // the sign belongs to the number
  EXPECT_DOUBLE_EQ(eval("[2 - -3]"), 5.0);
}

TEST_F(ExprTest, Comparisons) {
  EXPECT_EQ(eval("[1 EQ 1.0000001]"), 1.0);  // within LinuxCNC's 1e-6
  EXPECT_EQ(eval("[1 EQ 1.00001]"), 0.0);
  EXPECT_EQ(eval("[1 NE 1.00001]"), 1.0);
  EXPECT_EQ(eval("[2 GT 1]"), 1.0);
  EXPECT_EQ(eval("[2 GE 2]"), 1.0);
  EXPECT_EQ(eval("[2 LT 2]"), 0.0);
  EXPECT_EQ(eval("[2 LE 2]"), 1.0);
  EXPECT_EQ(eval("[3 and 0]"), 0.0);  // any case
  EXPECT_EQ(eval("[0 Or 2]"), 1.0);
  EXPECT_EQ(eval("[1 xor 1]"), 0.0);
}

TEST_F(ExprTest, Modulo) {
  EXPECT_DOUBLE_EQ(eval("[7 MOD 3]"), 1.0);
  EXPECT_DOUBLE_EQ(eval("[-7 MOD 3]"), 2.0);  // LinuxCNC: fmod, then made non-negative
  EXPECT_DOUBLE_EQ(eval("[7.5 MOD 2]"), 1.5);
  EXPECT_DOUBLE_EQ(eval("[1 m o d 2]"), 1.0);  // blanks inside the operator
}

TEST_F(ExprTest, Functions) {
  EXPECT_NEAR(eval("SIN[30]"), 0.5, 1e-15);  // degrees
  EXPECT_NEAR(eval("COS[60]"), 0.5, 1e-15);
  EXPECT_NEAR(eval("TAN[45]"), 1.0, 1e-15);
  EXPECT_NEAR(eval("ASIN[1]"), 90.0, 1e-12);
  EXPECT_NEAR(eval("ACOS[0]"), 90.0, 1e-12);
  EXPECT_NEAR(eval("ATAN[1]/[1]"), 45.0, 1e-12);
  EXPECT_NEAR(eval("ATAN[1]/[-1]"), 135.0, 1e-12);  // two-argument arctangent
  EXPECT_NEAR(eval("ATAN[-1]/[-1]"), -135.0, 1e-12);
  EXPECT_DOUBLE_EQ(eval("SQRT[16]"), 4.0);
  EXPECT_DOUBLE_EQ(eval("ABS[-3.5]"), 3.5);
  EXPECT_DOUBLE_EQ(eval("FIX[-2.5]"), -3.0);  // round down
  EXPECT_DOUBLE_EQ(eval("FUP[-2.5]"), -2.0);  // round up
  EXPECT_DOUBLE_EQ(eval("FIX[2.7]"), 2.0);
  EXPECT_DOUBLE_EQ(eval("ROUND[2.5]"), 3.0);
  EXPECT_DOUBLE_EQ(eval("ROUND[-2.5]"), -3.0);
  EXPECT_DOUBLE_EQ(eval("EXP[0]"), 1.0);
  EXPECT_NEAR(eval("LN[EXP[2]]"), 2.0, 1e-15);
  EXPECT_DOUBLE_EQ(eval("sqrt[abs[-9]]"), 3.0);
  EXPECT_DOUBLE_EQ(eval("[2 * SQRT[4] + 1]"), 5.0);
}

TEST_F(ExprTest, Parameters) {
  params.num[1] = 2.0;
  params.num[2] = 1.0;
  params.num[5] = 7.0;
  params.named_["depth"] = -3.0;
  EXPECT_DOUBLE_EQ(eval("#1"), 2.0);
  EXPECT_DOUBLE_EQ(eval("##2"), 2.0);       // #[#2] = #1
  EXPECT_DOUBLE_EQ(eval("#[2 + 3]"), 7.0);
  EXPECT_DOUBLE_EQ(eval("-#1"), -2.0);
  EXPECT_DOUBLE_EQ(eval("#<depth>"), -3.0);
  EXPECT_DOUBLE_EQ(eval("#<De pth>"), -3.0);  // names ignore case and blanks
  EXPECT_DOUBLE_EQ(eval("[#1 * #<depth>]"), -6.0);
  EXPECT_DOUBLE_EQ(eval("EXISTS[#<depth>]"), 1.0);
  EXPECT_DOUBLE_EQ(eval("EXISTS[#<nothing>]"), 0.0);
}

TEST_F(ExprTest, Errors) {
  EXPECT_EQ(error("[1 / 0]"), "error: t.ngc:7:4: division by zero");
  EXPECT_EQ(error("[1 MOD 0]"), "error: t.ngc:7:4: division by zero in MOD");
  EXPECT_EQ(error("[1 + ]"), "error: t.ngc:7:6: expected a value, found ']'");
  EXPECT_EQ(error("[1 + 2"), "error: t.ngc:7:7: unclosed '[' in expression (missing ']')");
  EXPECT_EQ(error("[1 2 x]"), "error: t.ngc:7:6: expected an operator or ']' in expression, found 'x'");
  EXPECT_EQ(error("SQRT[-1]"), "error: t.ngc:7:5: SQRT of a negative number");
  EXPECT_EQ(error("LN[0]"), "error: t.ngc:7:3: LN of a number that is not positive");
  EXPECT_EQ(error("ACOS[2]"), "error: t.ngc:7:5: ACOS argument is outside [-1, 1]");
  EXPECT_EQ(error("ATAN[1]"), "error: t.ngc:7:8: ATAN needs two arguments: ATAN[y]/[x]");
  EXPECT_EQ(error("[-8 ** 0.5]"), "error: t.ngc:7:5: negative number raised to a non-integer power");
  EXPECT_EQ(error("#<nothing>"), "error: t.ngc:7:1: undefined parameter #<nothing>");
  EXPECT_EQ(error("[1 + #<nothing>]"), "error: t.ngc:7:6: undefined parameter #<nothing>");
  EXPECT_EQ(error("#6000"), "error: t.ngc:7:2: parameter number 6000 is out of range (1 to 5601)");
  EXPECT_EQ(error("#1.5"), "error: t.ngc:7:2: parameter number must be an integer");
  EXPECT_EQ(error("#<abc"), "error: t.ngc:7:2: unterminated parameter name (missing '>')");
  EXPECT_EQ(error("FOO[1]"), "error: t.ngc:7:1: unknown function or word 'FOO' in a value");
  EXPECT_EQ(error("1..2"), "error: t.ngc:7:3: bad number: a second '.'");
  EXPECT_EQ(error(""), "error: t.ngc:7:1: a value is missing at the end of the line");
  EXPECT_EQ(error(std::string(100, '[') + "1" + std::string(100, ']')),
            "error: t.ngc:7:34: expression nested too deeply");
}

// Indirect parameters recurse too (each '#' reads the number of the next): 30,000
// of them overflowed the C++ stack before they shared the depth limit.
TEST_F(ExprTest, IndirectParametersShareTheDepthLimit) {
  params.num[1] = 1.0;
  EXPECT_EQ(eval("###1"), 1.0);
  EXPECT_EQ(error(std::string(30000, '#') + "1"), "error: t.ngc:7:34: expression nested too deeply");
  EXPECT_EQ(error("[" + std::string(30000, '#') + "1]"), "error: t.ngc:7:34: expression nested too deeply");
  EXPECT_EQ(error(std::string(30000, '-') + "1"), "error: t.ngc:7:66: expression nested too deeply");
}

}  // namespace
}  // namespace cl::gcode
