#include "gcode/expr.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace cl::gcode {

namespace {

// Nesting of brackets, functions, signs and indirect parameters (##1 is one level
// per '#'). Every recursive call below passes depth + 1 on, so the C++ stack used
// by one value is bounded by this, whatever the line holds (docs/gcode.md).
constexpr int kMaxDepth = 64;

enum class Op { None, Pow, Mul, Div, Mod, Add, Sub, Eq, Ne, Gt, Ge, Lt, Le, And, Or, Xor };

// LinuxCNC's precedence: ** binds tightest, then * / MOD, then + -, then the
// comparisons, then AND OR XOR; equal precedence evaluates left to right.
int precedence(Op op) {
  switch (op) {
    case Op::Pow: return 6;
    case Op::Mul: case Op::Div: case Op::Mod: return 5;
    case Op::Add: case Op::Sub: return 4;
    case Op::Eq: case Op::Ne: case Op::Gt: case Op::Ge: case Op::Lt: case Op::Le: return 3;
    case Op::And: case Op::Or: case Op::Xor: return 2;
    case Op::None: return 0;
  }
  return 0;
}

// Reads the operator at the cursor (or None at ']'); throws on anything else.
Op readOp(Cursor& c) {
  char ch = c.peek();
  int col = c.col();
  switch (ch) {
    case ']': return Op::None;
    case '*':
      c.next();
      if (c.peek() == '*') {
        c.next();
        return Op::Pow;
      }
      return Op::Mul;
    case '/': c.next(); return Op::Div;
    case '+': c.next(); return Op::Add;
    case '-': c.next(); return Op::Sub;
    case '\0': c.fail(col, "unclosed '[' in expression (missing ']')");
    default: break;
  }
  static const std::pair<const char*, Op> words[] = {
      {"mod", Op::Mod}, {"eq", Op::Eq}, {"ne", Op::Ne}, {"gt", Op::Gt}, {"ge", Op::Ge},
      {"lt", Op::Lt},   {"le", Op::Le}, {"and", Op::And}, {"or", Op::Or}, {"xor", Op::Xor}};
  for (const auto& [w, op] : words)
    if (c.match(w)) return op;
  c.fail(col, std::string("expected an operator or ']' in expression, found '") + c.rawAt(c.pos()) + "'");
}

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

bool Evaluator::nearInteger(double v, double tol) { return std::fabs(v - std::nearbyint(v)) <= tol; }

double Evaluator::number(Cursor& c) {
  // Digits and at most one '.', blanks allowed in between (LinuxCNC drops blanks).
  // Up to 15 digits the value is mantissa / 10^decimals, both exact doubles, so
  // the one division rounds correctly; longer numbers go through from_chars.
  int col = c.col();
  std::string_view t = c.text();
  std::size_t p = c.pos(), end = p;
  std::uint64_t mant = 0;
  int digits = 0, decimals = 0;
  bool dot = false;
  for (; p < t.size(); ++p) {
    char ch = t[p];
    if (ch >= '0' && ch <= '9') {
      if (digits < 19) mant = mant * 10 + static_cast<std::uint64_t>(ch - '0');
      ++digits;
      if (dot) ++decimals;
      end = p + 1;
    } else if (ch == '.') {
      if (dot) c.fail(static_cast<int>(p) + 1, "bad number: a second '.'");
      dot = true;
      end = p + 1;
    } else if (!Cursor::blank(ch)) {
      break;
    }
  }
  if (digits == 0) {
    c.setPos(end);
    char ch = c.peek();
    if (ch == '\0') c.fail(col, "a value is missing at the end of the line");
    c.fail(col, std::string("expected a value, found '") + c.rawAt(c.pos()) + "'");
  }
  c.setPos(end);
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (digits <= 15) return static_cast<double>(mant) / kPow10[decimals];
  char buf[80];
  std::size_t n = 0;
  for (std::size_t q = static_cast<std::size_t>(col - 1); q < end; ++q)
    if (!Cursor::blank(t[q])) {
      if (n >= sizeof(buf)) c.fail(col, "number too long");
      buf[n++] = t[q];
    }
  double v = 0.0;
  auto res = std::from_chars(buf, buf + n, v);
  if (res.ec != std::errc()) c.fail(col, "bad number");
  return v;
}

double Evaluator::value(Cursor& c, int depth) {
  if (depth > kMaxDepth) c.fail(c.col(), "expression nested too deeply");
  char ch = c.peek();
  switch (ch) {
    case '[': return bracket(c, depth + 1);
    case '#': {
      int col = c.col();
      c.next();
      return parameter(c, col, depth + 1);
    }
    case '-': c.next(); return -value(c, depth + 1);
    case '+': c.next(); return value(c, depth + 1);
    default: break;
  }
  if (ch >= 'a' && ch <= 'z') return function(c, depth + 1);
  return number(c);
}

double Evaluator::bracket(Cursor& c, int depth) {
  c.next();  // '['
  double v = binary(c, 1, depth);
  c.peek();
  c.next();  // ']' (binary stops only there)
  return v;
}

double Evaluator::binary(Cursor& c, int minPrec, int depth) {
  double lhs = value(c, depth + 1);
  while (true) {
    std::size_t save = c.pos();
    int col = c.col();
    Op op = readOp(c);
    if (op == Op::None || precedence(op) < minPrec) {
      c.setPos(save);
      return lhs;
    }
    double rhs = binary(c, precedence(op) + 1, depth + 1);
    switch (op) {
      case Op::Pow:
        if (lhs < 0.0 && !nearInteger(rhs, 0.0))
          c.fail(col, "negative number raised to a non-integer power");
        lhs = std::pow(lhs, rhs);
        break;
      case Op::Mul: lhs *= rhs; break;
      case Op::Div:
        if (rhs == 0.0) c.fail(col, "division by zero");
        lhs /= rhs;
        break;
      case Op::Mod:
        if (rhs == 0.0) c.fail(col, "division by zero in MOD");
        // LinuxCNC: fmod, then made non-negative.
        lhs = std::fmod(lhs, rhs);
        if (lhs < 0.0) lhs += std::fabs(rhs);
        break;
      case Op::Add: lhs += rhs; break;
      case Op::Sub: lhs -= rhs; break;
      case Op::Eq: lhs = std::fabs(lhs - rhs) < kEqualTol ? 1.0 : 0.0; break;
      case Op::Ne: lhs = std::fabs(lhs - rhs) >= kEqualTol ? 1.0 : 0.0; break;
      case Op::Gt: lhs = lhs > rhs ? 1.0 : 0.0; break;
      case Op::Ge: lhs = lhs >= rhs ? 1.0 : 0.0; break;
      case Op::Lt: lhs = lhs < rhs ? 1.0 : 0.0; break;
      case Op::Le: lhs = lhs <= rhs ? 1.0 : 0.0; break;
      case Op::And: lhs = (lhs != 0.0 && rhs != 0.0) ? 1.0 : 0.0; break;
      case Op::Or: lhs = (lhs != 0.0 || rhs != 0.0) ? 1.0 : 0.0; break;
      case Op::Xor: lhs = ((lhs != 0.0) != (rhs != 0.0)) ? 1.0 : 0.0; break;
      case Op::None: break;
    }
    if (!std::isfinite(lhs)) c.fail(col, "the expression overflows");
  }
}

double Evaluator::function(Cursor& c, int depth) {
  int col = c.col();
  char name[8];
  std::size_t n = 0;
  while (c.peek() >= 'a' && c.peek() <= 'z') {
    if (n < sizeof(name)) name[n] = c.peek();
    ++n;
    c.next();
  }
  std::string_view f(name, n < sizeof(name) ? n : sizeof(name));
  if (n > sizeof(name)) f = std::string_view();
  auto argument = [&](const char* fname) {
    if (c.peek() != '[') c.fail(c.col(), std::string(fname) + " needs its argument in [ ]");
    return bracket(c, depth + 1);
  };
  if (f == "exists") {
    if (c.peek() != '[') c.fail(c.col(), "EXISTS needs [#<name>]");
    c.next();
    if (c.peek() != '#') c.fail(c.col(), "EXISTS needs a named parameter: EXISTS[#<name>]");
    c.next();
    if (c.peek() != '<') c.fail(c.col(), "EXISTS needs a named parameter: EXISTS[#<name>]");
    std::string_view nm = paramName(c);
    if (c.peek() != ']') c.fail(c.col(), "expected ']' after EXISTS[#<name>");
    c.next();
    double dummy = 0.0;
    return params_.named(nm, dummy) ? 1.0 : 0.0;
  }
  if (f == "atan") {
    double y = argument("ATAN");
    if (c.peek() != '/') c.fail(c.col(), "ATAN needs two arguments: ATAN[y]/[x]");
    c.next();
    if (c.peek() != '[') c.fail(c.col(), "ATAN needs two arguments: ATAN[y]/[x]");
    double x = bracket(c, depth + 1);
    return std::atan2(y, x) / kDeg;
  }
  if (f == "abs") return std::fabs(argument("ABS"));
  if (f == "acos" || f == "asin") {
    int acol = c.col();
    double a = argument(f == "acos" ? "ACOS" : "ASIN");
    if (a < -1.0 || a > 1.0)
      c.fail(acol, std::string(f == "acos" ? "ACOS" : "ASIN") + " argument is outside [-1, 1]");
    return (f == "acos" ? std::acos(a) : std::asin(a)) / kDeg;
  }
  if (f == "cos") return std::cos(argument("COS") * kDeg);
  if (f == "sin") return std::sin(argument("SIN") * kDeg);
  if (f == "tan") return std::tan(argument("TAN") * kDeg);
  if (f == "exp") {
    double v = std::exp(argument("EXP"));
    if (!std::isfinite(v)) c.fail(col, "EXP overflows");
    return v;
  }
  if (f == "fix") return std::floor(argument("FIX"));
  if (f == "fup") return std::ceil(argument("FUP"));
  if (f == "round") return std::round(argument("ROUND"));  // halves away from zero, as LinuxCNC
  if (f == "ln") {
    int acol = c.col();
    double a = argument("LN");
    if (a <= 0.0) c.fail(acol, "LN of a number that is not positive");
    return std::log(a);
  }
  if (f == "sqrt") {
    int acol = c.col();
    double a = argument("SQRT");
    if (a < 0.0) c.fail(acol, "SQRT of a negative number");
    return std::sqrt(a);
  }
  std::string shown(c.text().substr(static_cast<std::size_t>(col - 1), n));
  c.fail(col, "unknown function or word '" + shown + "' in a value");
}

int Evaluator::paramNumber(Cursor& c, int depth) {
  int col = c.col();
  double v = value(c, depth + 1);
  if (!nearInteger(v)) c.fail(col, "parameter number must be an integer");
  long long i = std::llround(v);
  if (i < 1 || i >= kMaxParam)
    c.fail(col, "parameter number " + std::to_string(i) + " is out of range (1 to " +
                    std::to_string(kMaxParam - 1) + ")");
  return static_cast<int>(i);
}

std::string_view Evaluator::paramName(Cursor& c) {
  int open = c.col();
  c.next();  // '<'
  name_.clear();
  while (true) {
    char ch = c.peek();
    if (ch == '\0') c.fail(open, "unterminated parameter name (missing '>')");
    c.next();
    if (ch == '>') break;
    name_ += ch;
  }
  if (name_.empty()) c.fail(open, "empty parameter name '#<>'");
  return name_;
}

double Evaluator::parameter(Cursor& c, int hashCol, int depth) {
  if (c.peek() == '<') {
    std::string_view nm = paramName(c);
    double v = 0.0;
    if (!params_.named(nm, v)) c.fail(hashCol, "undefined parameter #<" + std::string(nm) + ">");
    return v;
  }
  return params_.numbered(paramNumber(c, depth));
}

}  // namespace cl::gcode
