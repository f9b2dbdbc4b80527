// One G-code file in memory: its lines (found once, O(N)) and an index of its
// O-word lines with every control structure matched, so that calls, loops and
// branches jump in O(log N) and no line is ever scanned twice to find a label.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace cl::gcode {

enum class OKind {
  Sub, Endsub, Call, Return, If, Elseif, Else, Endif,
  While, Endwhile, Do, Break, Continue, Repeat, Endrepeat
};
const char* oKindName(OKind k);

struct OLine {
  std::size_t line = 0;  // 0-based line index
  OKind kind = OKind::Call;
  std::string label;     // "100" for o100, "name" for o<name> (lower case)
  int labelCol = 0;      // 1-based column of the 'o'
  int kwCol = 0;         // 1-based column of the keyword
  std::size_t argPos = 0;  // byte offset in the line just after the keyword
  // Links, as indices into Source::olines() (-1 = none):
  //  sub <-> endsub; if/elseif/else -> next member of the chain, last -> endif;
  //  while <-> endwhile; do <-> closing while; repeat <-> endrepeat;
  //  break/continue -> the loop head (while, do or repeat); return -> its sub.
  int partner = -1;
  int end = -1;          // if-chain members: the endif; loop heads: the loop end
  bool closesDo = false; // a 'while' that closes a 'do'
};

// The longest line accepted, in bytes without the line end: LinuxCNC's LINELEN
// (rs274ngc's read_text refuses longer lines). It bounds the work one line can
// cause (expression depth, words) and keeps us compatible both ways.
constexpr std::size_t kMaxLineLength = 256;

class Source {
 public:
  // Splits `text` into lines and indexes its O-words. Structure errors (an
  // endif without if, a loop that is never closed, ...) are InputError at the
  // offending word; a line longer than kMaxLineLength is an error at its first
  // extra column. With blockDelete, lines starting with '/' are skipped.
  Source(std::string name, std::string text, bool blockDelete);

  const std::string& name() const { return name_; }
  // Lines that belong to the program (up to a closing '%').
  std::size_t lineCount() const { return count_; }
  std::string_view line(std::size_t i) const;
  // True when the first line was '%' and no closing '%' followed.
  bool unclosedPercent() const { return unclosedPercent_; }
  std::size_t percentLine() const { return percentLine_; }

  const std::vector<OLine>& olines() const { return olines_; }
  // Index of the O-word on line i, or -1.
  int olineAt(std::size_t i) const;
  // Index of the 'sub' with this label, or -1.
  int findSub(std::string_view label) const;

 private:
  void splitLines();
  void indexOWords(bool blockDelete);
  void matchStructures();

  std::string name_;
  std::string text_;
  std::vector<std::size_t> starts_;  // start offset of each line, plus a sentinel
  std::size_t count_ = 0;
  bool unclosedPercent_ = false;
  std::size_t percentLine_ = 0;
  std::vector<OLine> olines_;
  std::unordered_map<std::string, int> subs_;
};

}  // namespace cl::gcode
