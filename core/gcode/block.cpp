#include "gcode/block.h"

#include <cmath>

namespace cl::gcode {

void Block::reset() {
  for (std::uint32_t bits = letterMask & ((1u << 26) - 1); bits; bits &= bits - 1)
    words[static_cast<std::size_t>(__builtin_ctz(bits))] = Word{};
  if (letterMask & kPolarRadiusBit) polarRadius = Word{};
  if (letterMask & kPolarAngleBit) polarAngle = Word{};
  if (letterMask & kSpindleBit) spindleNumber = Word{};
  for (std::uint32_t bits = gMask; bits; bits &= bits - 1) g[static_cast<std::size_t>(__builtin_ctz(bits))] = CodeWord{};
  for (std::uint32_t bits = mMask; bits; bits &= bits - 1) m[static_cast<std::size_t>(__builtin_ctz(bits))] = CodeWord{};
  letterMask = gMask = mMask = 0;
  gCount = mCount = 0;
  assigns.clear();
  names.clear();
  any = false;
}

bool Block::axisWords() const {
  constexpr std::uint32_t axes = bit('x') | bit('y') | bit('z') | bit('a') | bit('b') | bit('c') | bit('u') |
                                 bit('v') | bit('w') | kPolarRadiusBit | kPolarAngleBit;
  return (letterMask & axes) != 0;
}

namespace {

// At '(' : skips to the matching ')'. LinuxCNC forbids '(' inside a comment.
void skipComment(Cursor& c) {
  int open = c.col();
  std::string_view t = c.text();
  for (std::size_t p = c.pos() + 1; p < t.size(); ++p) {
    if (t[p] == ')') {
      c.setPos(p + 1);
      return;
    }
    if (t[p] == '(') c.fail(static_cast<int>(p) + 1, "nested comment: '(' inside a comment");
  }
  c.fail(open, "unterminated comment (missing ')')");
}

void setWord(Cursor& c, Block& b, Word& w, std::uint32_t bit, char shown, int col, double v) {
  if (w.set) c.fail(col, std::string("two ") + shown + " words in one block");
  b.letterMask |= bit;
  w.set = true;
  w.v = v;
  w.col = col;
}

char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

std::string numText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void readG(Cursor& c, Evaluator& ev, Block& b, int col) {
  double v = ev.real(c);
  double t = v * 10.0;
  long long code = std::llround(t);
  if (std::fabs(t - static_cast<double>(code)) > 1e-3 || code < 0 || code > 9999)
    c.fail(col, "bad G code G" + numText(v));
  int g = static_cast<int>(code);
  CodeInfo info = gCode(g);
  if (info.support == Support::Unknown) c.fail(col, "unknown G code " + gName(g));
  CodeWord& slot = b.g[static_cast<std::size_t>(info.group)];
  if (slot.code >= 0)
    c.fail(col, "two G codes of modal group " + std::to_string(info.group) + " (" + gGroupName(info.group) +
                    ") in one block: " + gName(slot.code) + " and " + gName(g));
  slot = CodeWord{g, col};
  b.gMask |= 1u << info.group;
  ++b.gCount;
}

void readM(Cursor& c, Evaluator& ev, Block& b, int col) {
  double v = ev.real(c);
  if (!Evaluator::nearInteger(v) || v < 0) c.fail(col, "bad M code M" + numText(v));
  int m = static_cast<int>(std::llround(v));
  CodeInfo info = mCode(m);
  if (info.support == Support::Unknown) c.fail(col, "unknown M code M" + std::to_string(m));
  CodeWord& slot = b.m[static_cast<std::size_t>(info.group)];
  if (slot.code >= 0)
    c.fail(col, "two M codes of modal group " + std::to_string(info.group) + " (" + mGroupName(info.group) +
                    ") in one block: M" + std::to_string(slot.code) + " and M" + std::to_string(m));
  slot = CodeWord{m, col};
  b.mMask |= 1u << info.group;
  ++b.mCount;
}

void readAssignment(Cursor& c, Evaluator& ev, Block& b) {
  Assignment a;
  a.col = c.col();
  c.next();  // '#'
  if (c.peek() == '<') {
    std::string_view nm = ev.paramName(c);
    a.nameOff = static_cast<std::uint32_t>(b.names.size());
    a.nameLen = static_cast<std::uint32_t>(nm.size());
    b.names.append(nm);
  } else {
    a.number = ev.paramNumber(c);
  }
  if (c.peek() != '=') c.fail(c.col(), "expected '=' in a parameter assignment");
  c.next();
  a.value = ev.real(c);
  b.assigns.push_back(a);
}

}  // namespace

void expectOnlyComments(Cursor& c, const char* what) {
  while (true) {
    char ch = c.peek();
    if (ch == '\0' || ch == ';') return;
    if (ch == '(') {
      skipComment(c);
      continue;
    }
    c.fail(c.col(), std::string("only a comment may follow ") + what);
  }
}

void readBlock(Cursor& c, Evaluator& ev, bool blockDelete, Block& b) {
  b.reset();
  char ch = c.peek();
  if (ch == '/') {
    if (blockDelete) return;
    c.next();
  }
  if (ch == '%') {
    c.next();
    expectOnlyComments(c, "'%'");
    return;
  }
  bool first = true;
  while (true) {
    ch = c.peek();
    if (ch == '\0' || ch == ';') return;
    int col = c.col();
    if (ch == '(') {
      skipComment(c);
      continue;
    }
    if (ch == '#') {
      readAssignment(c, ev, b);
      b.any = true;
      first = false;
      continue;
    }
    c.next();
    switch (ch) {
      case 'g': readG(c, ev, b, col); break;
      case 'm': readM(c, ev, b, col); break;
      case 'n':
        // A line number: only as the first word, and its value is not used.
        if (!first) c.fail(col, "an N word must be the first word of a block");
        while ((c.peek() >= '0' && c.peek() <= '9') || c.peek() == '.') c.next();
        first = false;
        continue;
      case 'o': c.fail(col, "an O-word must start its block");
      case '@': setWord(c, b, b.polarRadius, Block::kPolarRadiusBit, '@', col, ev.real(c)); break;
      case '^': setWord(c, b, b.polarAngle, Block::kPolarAngleBit, '^', col, ev.real(c)); break;
      case '$': setWord(c, b, b.spindleNumber, Block::kSpindleBit, '$', col, ev.real(c)); break;
      default:
        if (ch >= 'a' && ch <= 'z') {
          setWord(c, b, b[ch], Block::bit(ch), upper(ch), col, ev.real(c));
          break;
        }
        if (ch == '%') c.fail(col, "'%' must be alone on its line");
        c.fail(col, std::string("unexpected character '") + c.rawAt(static_cast<std::size_t>(col - 1)) + "'");
    }
    b.any = true;
    first = false;
  }
}

}  // namespace cl::gcode
