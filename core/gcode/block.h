// One block (line) of G-code read into words: at most one code per modal group,
// each letter at most once, parameter assignments kept aside (they take effect
// after the whole block is read, as RS-274/NGC demands). A Block is reused from
// line to line so reading allocates nothing once its buffers have grown.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gcode/codes.h"
#include "gcode/cursor.h"
#include "gcode/expr.h"

namespace cl::gcode {

struct Word {
  double v = 0.0;
  int col = 0;
  bool set = false;
};

struct CodeWord {
  int code = -1;  // G: ten times the value; M: the value; -1 = none
  int col = 0;
};

struct Assignment {
  int number = 0;               // numbered parameter; 0 = named
  std::uint32_t nameOff = 0;    // named: slice of Block::names
  std::uint32_t nameLen = 0;
  double value = 0.0;
  int col = 0;                  // the '#'
};

struct Block {
  std::array<Word, 26> words{};  // a..z (G, M, N and O are not stored here)
  Word polarRadius, polarAngle;  // '@' and '^'
  Word spindleNumber;            // '$'
  std::array<CodeWord, kGGroups> g{};
  std::array<CodeWord, kMGroups> m{};
  int gCount = 0, mCount = 0;
  // Bits of what is set (letters a..z = bits 0..25, '@' 26, '^' 27, '$' 28; groups)
  // so that reset() and the checks touch only what the line used.
  std::uint32_t letterMask = 0, gMask = 0, mMask = 0;
  static constexpr std::uint32_t kPolarRadiusBit = 1u << 26, kPolarAngleBit = 1u << 27, kSpindleBit = 1u << 28;
  static constexpr std::uint32_t bit(char letter) { return 1u << (letter - 'a'); }
  std::vector<Assignment> assigns;
  std::string names;
  bool any = false;  // any word or assignment at all

  void reset();
  const Word& operator[](char letter) const { return words[static_cast<std::size_t>(letter - 'a')]; }
  Word& operator[](char letter) { return words[static_cast<std::size_t>(letter - 'a')]; }
  bool has(char letter) const { return (*this)[letter].set; }
  double get(char letter) const { return (*this)[letter].v; }
  bool hasG(int group) const { return g[static_cast<std::size_t>(group)].code >= 0; }
  int gCodeOf(int group) const { return g[static_cast<std::size_t>(group)].code; }
  bool hasM(int group) const { return m[static_cast<std::size_t>(group)].code >= 0; }
  // X, Y, Z, A, B, C, U, V, W, @ or ^ present.
  bool axisWords() const;
  std::string_view name(const Assignment& a) const { return std::string_view(names).substr(a.nameOff, a.nameLen); }
};

// Reads the words of a non-O-word line into `b`. With blockDelete, a line that
// starts with '/' is left empty. Comments, including (MSG,...) and (DEBUG,...),
// are skipped; an unterminated or nested comment is an error.
void readBlock(Cursor& c, Evaluator& ev, bool blockDelete, Block& b);

// Skips blanks and comments; throws if anything else remains on the line.
void expectOnlyComments(Cursor& c, const char* what);

}  // namespace cl::gcode
