// Real values of RS-274/NGC as LinuxCNC reads them: numbers, parameters
// (#12, ##2, #[1+2], #<name>, #<_global>), bracketed expressions with the
// binary operators ** * / MOD + - EQ NE GT GE LT LE AND OR XOR and the functions
// ABS ACOS ASIN ATAN[y]/[x] COS EXP FIX FUP ROUND LN SIN SQRT TAN EXISTS.
// Angles are in degrees. Every error is an InputError at the offending column.
#pragma once

#include <string>
#include <string_view>

#include "gcode/cursor.h"

namespace cl::gcode {

// Where the evaluator reads parameter values from (the interpreter's state).
class ParamAccess {
 public:
  virtual ~ParamAccess() = default;
  // Value of numbered parameter `index` (1 .. kMaxParam - 1, already checked).
  virtual double numbered(int index) const = 0;
  // Value of a named parameter (lower case, no blanks); false when undefined.
  virtual bool named(std::string_view name, double& value) const = 0;
};

constexpr int kMaxParam = 5602;   // numbered parameters #1 .. #5601, as in LinuxCNC
constexpr double kEqualTol = 1e-6;  // EQ/NE tolerance (LinuxCNC's TOLERANCE_EQUAL)

class Evaluator {
 public:
  explicit Evaluator(const ParamAccess& params) : params_(params) {}

  // One real value at the cursor: a number, [expression], #parameter, a unary
  // function or a signed real value.
  double real(Cursor& c) { return value(c, 0); }
  // After a '#' that starts a numbered reference: the parameter number.
  int paramNumber(Cursor& c) { return paramNumber(c, 0); }
  // At '<' after a '#': reads the name up to '>' (lower case, blanks removed).
  // The view stays valid until the next call.
  std::string_view paramName(Cursor& c);
  // Reads an integer-valued real value (G and M numbers, L counts, ...).
  static bool nearInteger(double v, double tol = 1e-4);

 private:
  double value(Cursor& c, int depth);
  double bracket(Cursor& c, int depth);  // at '['
  double binary(Cursor& c, int minPrec, int depth);
  double function(Cursor& c, int depth);
  double number(Cursor& c);
  double parameter(Cursor& c, int hashCol, int depth);  // after the '#' at hashCol
  int paramNumber(Cursor& c, int depth);

  const ParamAccess& params_;
  std::string name_;
};

}  // namespace cl::gcode
