#include "gcode/source.h"

#include <algorithm>
#include <cstring>

#include "gcode/cursor.h"

namespace cl::gcode {

const char* oKindName(OKind k) {
  switch (k) {
    case OKind::Sub: return "sub";
    case OKind::Endsub: return "endsub";
    case OKind::Call: return "call";
    case OKind::Return: return "return";
    case OKind::If: return "if";
    case OKind::Elseif: return "elseif";
    case OKind::Else: return "else";
    case OKind::Endif: return "endif";
    case OKind::While: return "while";
    case OKind::Endwhile: return "endwhile";
    case OKind::Do: return "do";
    case OKind::Break: return "break";
    case OKind::Continue: return "continue";
    case OKind::Repeat: return "repeat";
    case OKind::Endrepeat: return "endrepeat";
  }
  return "?";
}

namespace {

bool isPercentLine(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && Cursor::blank(s[i])) ++i;
  if (i >= s.size() || s[i] != '%') return false;
  for (++i; i < s.size(); ++i)
    if (!Cursor::blank(s[i])) return false;
  return true;
}

bool blankLine(std::string_view s) {
  for (char c : s)
    if (!Cursor::blank(c)) return false;
  return true;
}

bool parseKeyword(std::string_view w, OKind& k) {
  static const std::pair<const char*, OKind> table[] = {
      {"sub", OKind::Sub},         {"endsub", OKind::Endsub},     {"call", OKind::Call},
      {"return", OKind::Return},   {"if", OKind::If},             {"elseif", OKind::Elseif},
      {"else", OKind::Else},       {"endif", OKind::Endif},       {"while", OKind::While},
      {"endwhile", OKind::Endwhile}, {"do", OKind::Do},           {"break", OKind::Break},
      {"continue", OKind::Continue}, {"repeat", OKind::Repeat},   {"endrepeat", OKind::Endrepeat}};
  for (const auto& [name, kind] : table)
    if (w == name) {
      k = kind;
      return true;
    }
  return false;
}

// Reads "o<name> keyword" or "o123 keyword" at the cursor (which is at the 'o').
OLine parseOWord(Cursor& c) {
  OLine o;
  o.labelCol = c.col();
  c.next();  // 'o'
  if (c.peek() == '<') {
    int open = c.col();
    c.next();
    while (true) {
      char ch = c.peek();
      if (ch == '\0') c.fail(open, "unterminated O-word name (missing '>')");
      c.next();
      if (ch == '>') break;
      o.label += ch;
    }
    if (o.label.empty()) c.fail(open, "empty O-word name '<>'");
  } else if (c.peek() >= '0' && c.peek() <= '9') {
    while (c.peek() >= '0' && c.peek() <= '9') {
      char ch = c.peek();
      c.next();
      if (!(o.label.empty() && ch == '0')) o.label += ch;
    }
    if (o.label.empty()) o.label = "0";
  } else {
    c.fail(o.labelCol, "O-word needs a number or a <name>");
  }
  o.kwCol = c.col();
  char word[16];
  std::size_t n = 0;
  while (c.peek() >= 'a' && c.peek() <= 'z') {
    if (n < sizeof(word)) word[n] = c.peek();
    ++n;
    c.next();
  }
  std::string_view kw(word, std::min(n, sizeof(word)));
  if (n == 0) c.fail(o.kwCol, "O-word o" + o.label + " needs a keyword (sub, call, if, while, do, repeat, ...)");
  if (n > sizeof(word) || !parseKeyword(kw, o.kind))
    c.fail(o.kwCol, "unknown O-word keyword '" + std::string(kw) + "'");
  o.argPos = c.pos();
  return o;
}

}  // namespace

Source::Source(std::string name, std::string text, bool blockDelete)
    : name_(std::move(name)), text_(std::move(text)) {
  splitLines();
  indexOWords(blockDelete);
  matchStructures();
}

void Source::splitLines() {
  // One pass with memchr; about one vector slot per line.
  starts_.reserve(text_.size() / 16 + 2);
  const char* base = text_.data();
  std::size_t n = text_.size();
  std::size_t p = 0;
  starts_.push_back(0);
  while (p < n) {
    const void* hit = std::memchr(base + p, '\n', n - p);
    if (!hit) break;
    p = static_cast<std::size_t>(static_cast<const char*>(hit) - base) + 1;
    starts_.push_back(p);
  }
  // Each start after the first doubles as the end (+1) of the line before it. A
  // final line without '\n' gets the sentinel n + 1; a trailing '\n' opens no line.
  if (starts_.back() < n) starts_.push_back(n + 1);
  count_ = starts_.size() - 1;
}

std::string_view Source::line(std::size_t i) const {
  std::size_t b = starts_[i];
  std::size_t e = starts_[i + 1] - 1;  // the '\n' (or end of text)
  if (e > text_.size()) e = text_.size();
  if (e > b && text_[e - 1] == '\r') --e;
  if (b > e) b = e;
  return std::string_view(text_).substr(b, e - b);
}

void Source::indexOWords(bool blockDelete) {
  bool seenCode = false, opened = false;
  std::size_t total = count_;
  for (std::size_t i = 0; i < total; ++i) {
    std::string_view s = line(i);
    if (isPercentLine(s)) {
      if (!seenCode && !opened) {
        opened = true;
        percentLine_ = i;
        continue;
      }
      count_ = i;  // a closing '%' ends the program
      return;
    }
    if (s.size() > kMaxLineLength)
      throw InputError(SourceLoc{name_, static_cast<int>(i + 1), static_cast<int>(kMaxLineLength) + 1},
                       "the line is " + std::to_string(s.size()) + " characters long; at most " +
                           std::to_string(kMaxLineLength) + " are allowed (LinuxCNC's limit)");
    if (!blankLine(s)) seenCode = true;
    Cursor c(s, &name_, static_cast<int>(i + 1));
    char ch = c.peek();
    if (ch == '/') {
      if (blockDelete) continue;
      c.next();
      ch = c.peek();
    }
    if (ch == 'n') {
      c.next();
      while ((c.peek() >= '0' && c.peek() <= '9') || c.peek() == '.') c.next();
      ch = c.peek();
    }
    if (ch != 'o') continue;
    OLine o = parseOWord(c);
    o.line = i;
    olines_.push_back(std::move(o));
  }
  unclosedPercent_ = opened;
}

int Source::olineAt(std::size_t i) const {
  auto it = std::lower_bound(olines_.begin(), olines_.end(), i,
                             [](const OLine& o, std::size_t l) { return o.line < l; });
  if (it == olines_.end() || it->line != i) return -1;
  return static_cast<int>(it - olines_.begin());
}

int Source::findSub(std::string_view label) const {
  auto it = subs_.find(std::string(label));
  return it == subs_.end() ? -1 : it->second;
}

void Source::matchStructures() {
  // One pass with a stack of the open structures: sub, if chain (its latest
  // member), while, do, repeat. Every question below is answered in O(1) (plus a
  // hash of the label), so the pass is linear in the number of O-words however
  // deep they nest: the subs and the loops of each label have their own stacks of
  // stack positions, and an endif reaches its chain through the chain's head.
  struct Open {
    int k;     // index into olines_
    int head;  // if-chain members: the chain's 'if'
  };
  std::vector<Open> stack;
  std::vector<std::size_t> subAt;  // stack positions of the open subs
  std::unordered_map<std::string, std::vector<std::size_t>> loopAt;  // label -> stack positions of open loops
  auto where = [&](int k) {
    const OLine& o = olines_[static_cast<std::size_t>(k)];
    return "o" + o.label + " " + oKindName(o.kind) + " (line " + std::to_string(o.line + 1) + ")";
  };
  auto fail = [&](int k, const std::string& msg) {
    const OLine& o = olines_[static_cast<std::size_t>(k)];
    throw InputError(SourceLoc{name_, static_cast<int>(o.line + 1), o.labelCol}, msg);
  };
  auto push = [&](int k, int head = -1) {
    const OLine& o = olines_[static_cast<std::size_t>(k)];
    if (o.kind == OKind::Sub) subAt.push_back(stack.size());
    if (o.kind == OKind::While || o.kind == OKind::Do || o.kind == OKind::Repeat)
      loopAt[o.label].push_back(stack.size());
    stack.push_back(Open{k, head});
  };
  auto pop = [&]() {
    const OLine& o = olines_[static_cast<std::size_t>(stack.back().k)];
    if (o.kind == OKind::Sub) subAt.pop_back();
    if (o.kind == OKind::While || o.kind == OKind::Do || o.kind == OKind::Repeat) loopAt[o.label].pop_back();
    Open t = stack.back();
    stack.pop_back();
    return t;
  };
  auto closeTop = [&](int k, std::initializer_list<OKind> opens, const char* what) {
    OLine& o = olines_[static_cast<std::size_t>(k)];
    if (stack.empty()) fail(k, "o" + o.label + " " + oKindName(o.kind) + " without " + what);
    int t = stack.back().k;
    OLine& top = olines_[static_cast<std::size_t>(t)];
    bool kindOk = std::find(opens.begin(), opens.end(), top.kind) != opens.end();
    if (!kindOk || top.label != o.label)
      fail(k, "o" + o.label + " " + oKindName(o.kind) + " does not match the open " + where(t));
    return pop();
  };

  for (int k = 0; k < static_cast<int>(olines_.size()); ++k) {
    OLine& o = olines_[static_cast<std::size_t>(k)];
    switch (o.kind) {
      case OKind::Sub: {
        if (!subAt.empty()) fail(k, "subroutine o" + o.label + " is defined inside " + where(stack[subAt.back()].k));
        if (!subs_.emplace(o.label, k).second)
          fail(k, "subroutine o" + o.label + " is defined twice (first at line " +
                      std::to_string(olines_[static_cast<std::size_t>(subs_[o.label])].line + 1) + ")");
        push(k);
        break;
      }
      case OKind::Endsub: {
        int s = closeTop(k, {OKind::Sub}, "a matching sub").k;
        olines_[static_cast<std::size_t>(s)].partner = k;
        olines_[static_cast<std::size_t>(s)].end = k;
        o.partner = s;
        break;
      }
      case OKind::If:
        push(k, k);
        break;
      case OKind::Do:
      case OKind::Repeat:
        push(k);
        break;
      case OKind::While: {
        if (!stack.empty()) {
          OLine& top = olines_[static_cast<std::size_t>(stack.back().k)];
          if (top.kind == OKind::Do && top.label == o.label) {
            int d = pop().k;
            o.closesDo = true;
            o.partner = d;
            top.partner = k;
            top.end = k;
            break;
          }
        }
        push(k);
        break;
      }
      case OKind::Elseif:
      case OKind::Else: {
        Open prev = closeTop(k, {OKind::If, OKind::Elseif}, "an open if");
        olines_[static_cast<std::size_t>(prev.k)].partner = k;
        push(k, prev.head);
        break;
      }
      case OKind::Endif: {
        Open prev = closeTop(k, {OKind::If, OKind::Elseif, OKind::Else}, "an open if");
        olines_[static_cast<std::size_t>(prev.k)].partner = k;
        // Give every chain member its endif, following the chain from its 'if'.
        for (int m = prev.head; m != k;) {
          OLine& x = olines_[static_cast<std::size_t>(m)];
          x.end = k;
          m = x.partner;
        }
        break;
      }
      case OKind::Endwhile: {
        int w = closeTop(k, {OKind::While}, "an open while").k;
        olines_[static_cast<std::size_t>(w)].partner = k;
        olines_[static_cast<std::size_t>(w)].end = k;
        o.partner = w;
        break;
      }
      case OKind::Endrepeat: {
        int r = closeTop(k, {OKind::Repeat}, "an open repeat").k;
        olines_[static_cast<std::size_t>(r)].partner = k;
        olines_[static_cast<std::size_t>(r)].end = k;
        o.partner = r;
        break;
      }
      case OKind::Break:
      case OKind::Continue: {
        // The innermost open loop of this label, unless a sub opened after it.
        auto it = loopAt.find(o.label);
        if (it != loopAt.end() && !it->second.empty() && (subAt.empty() || it->second.back() > subAt.back()))
          o.partner = stack[it->second.back()].k;
        if (o.partner < 0)
          fail(k, "o" + o.label + " " + oKindName(o.kind) + " is not inside a loop o" + o.label);
        break;
      }
      case OKind::Return: {
        if (!subAt.empty()) {
          int s = stack[subAt.back()].k;
          if (olines_[static_cast<std::size_t>(s)].label == o.label) o.partner = s;
        }
        if (o.partner < 0) fail(k, "o" + o.label + " return is not inside subroutine o" + o.label);
        break;
      }
      case OKind::Call:
        break;
    }
  }
  if (!stack.empty()) {
    int k = stack.back().k;
    const OLine& o = olines_[static_cast<std::size_t>(k)];
    const char* closer = "end";
    switch (o.kind) {
      case OKind::Sub: closer = "endsub"; break;
      case OKind::If: case OKind::Elseif: case OKind::Else: closer = "endif"; break;
      case OKind::While: closer = "endwhile"; break;
      case OKind::Do: closer = "while"; break;
      case OKind::Repeat: closer = "endrepeat"; break;
      default: break;
    }
    fail(k, "o" + o.label + " " + oKindName(o.kind) + " has no matching o" + o.label + " " + closer);
  }
}

}  // namespace cl::gcode
