// Program flow of the interpreter: the line loop, O-word subroutines, branches
// and loops (the parameter store is in interp_params.cpp).
#include "gcode/interp.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace cl::gcode {

namespace {

std::string oName(const std::string& label) {
  bool digits = !label.empty() && std::all_of(label.begin(), label.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  return digits ? "o" + label : "o<" + label + ">";
}

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot open file");
  std::streamoff n = in.tellg();
  std::string text;
  if (n > 0) {
    text.resize(static_cast<std::size_t>(n));
    in.seekg(0);
    in.read(text.data(), n);
    if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot read file");
  }
  return text;
}

}  // namespace

Interp::Interp(const GcodeOptions& options, Program& out)
    : opt_(options), out_(out), ev_(*this), num_(kMaxParam, 0.0) {
  modal_.inch = options.inch;
  coord_.fill(Vec3::Zero());  // Eigen leaves vectors uninitialised
  globals_.emplace("_value", 0.0);
  globals_.emplace("_value_returned", 0.0);
}

void Interp::jumpTo(int src, std::size_t line) {
  src_ = src;
  line_ = line;
  const auto& ol = sources_[static_cast<std::size_t>(src)]->olines();
  nextO_ = static_cast<std::size_t>(
      std::lower_bound(ol.begin(), ol.end(), line, [](const OLine& o, std::size_t l) { return o.line < l; }) -
      ol.begin());
  jumped_ = true;
}

void Interp::run(std::unique_ptr<Source> main) {
  sources_.push_back(std::move(main));
  out_.files.push_back(sources_[0]->name());
  // Most lines of a program are moves; reserving avoids regrowing (and copying)
  // the move list, which dominates the memory traffic of big files.
  out_.moves.reserve(sources_[0]->lineCount());
  locals_.resize(1);
  levels_.resize(1);
  jumpTo(0, 0);
  while (!ended_) {
    const Source& s = *sources_[static_cast<std::size_t>(src_)];
    if (line_ >= s.lineCount()) break;
    const auto& ol = s.olines();
    if (nextO_ < ol.size() && ol[nextO_].line == line_) {
      jumped_ = false;
      int oi = static_cast<int>(nextO_);
      execOWord(oi);
      if (!jumped_) {
        ++line_;
        ++nextO_;
      }
      continue;
    }
    Cursor c(s.line(line_), &s.name(), static_cast<int>(line_ + 1));
    readBlock(c, ev_, opt_.blockDelete, block_);
    if (block_.any) {
      ++out_.blocks;
      applyAssignments(block_, c);
      executeBlock(block_, c);
    }
    ++line_;
  }
  const Source& main0 = *sources_[0];
  if (nurbsOpen_)
    throw InputError(SourceLoc{out_.files[0], nurbsLine_, nurbsCol_}, "G5.2 NURBS is never closed with G5.3");
  if (main0.unclosedPercent())
    out_.warnings.push_back({SourceLoc{main0.name(), static_cast<int>(main0.percentLine() + 1), 1},
                             "the program opens with '%' but has no closing '%'"});
}

// ------------------------------------------------------------------ O-words

double Interp::oArgument(const OLine& o, bool required, bool& present) {
  const Source& s = *sources_[static_cast<std::size_t>(src_)];
  Cursor c(s.line(o.line), &s.name(), static_cast<int>(o.line + 1));
  c.setPos(o.argPos);
  char ch = c.peek();
  present = ch != '\0' && ch != '(' && ch != ';';
  double v = 0.0;
  if (present) v = ev_.real(c);
  else if (required)
    c.fail(c.col(), oName(o.label) + " " + oKindName(o.kind) + " needs a value, e.g. [#1 LT 10]");
  expectOnlyComments(c, "an O-word");
  return v;
}

void Interp::countIteration(const OLine& o) {
  if (++iterations_ > opt_.maxLoopIterations) {
    const Source& s = *sources_[static_cast<std::size_t>(src_)];
    throw InputError(SourceLoc{s.name(), static_cast<int>(o.line + 1), o.labelCol},
                     "runaway loop: more than " + std::to_string(opt_.maxLoopIterations) +
                         " loop iterations (at " + oName(o.label) + " " + oKindName(o.kind) +
                         "); raise max_loop_iterations if the program needs them");
  }
}

void Interp::popRepeatsInside(int oline) {
  while (!repeats_.empty() && repeats_.back().frame == frames_.size() && repeats_.back().src == src_ &&
         repeats_.back().oline >= oline)
    repeats_.pop_back();
}

void Interp::execOWord(int oi) {
  const Source& s = *sources_[static_cast<std::size_t>(src_)];
  const auto& ol = s.olines();
  const OLine& o = ol[static_cast<std::size_t>(oi)];
  auto at = [&](int k) -> const OLine& { return ol[static_cast<std::size_t>(k)]; };
  bool present = false;
  switch (o.kind) {
    case OKind::Sub:  // a definition met in sequence: skip its body
      jumpTo(src_, at(o.partner).line + 1);
      return;
    case OKind::Endsub:
    case OKind::Return: {
      Cursor c(s.line(o.line), &s.name(), static_cast<int>(o.line + 1));
      c.setPos(o.argPos);
      leaveSub(o, c);
      return;
    }
    case OKind::Call: {
      Cursor c(s.line(o.line), &s.name(), static_cast<int>(o.line + 1));
      c.setPos(o.argPos);
      call(o, c);
      return;
    }
    case OKind::If: {
      if (oArgument(o, true, present) != 0.0) return;
      int m = o.partner;
      while (true) {
        const OLine& x = at(m);
        if (x.kind == OKind::Elseif) {
          if (oArgument(x, true, present) != 0.0) break;
          m = x.partner;
          continue;
        }
        break;  // else or endif: continue after it
      }
      jumpTo(src_, at(m).line + 1);
      return;
    }
    case OKind::Elseif:
    case OKind::Else:  // reached after a branch that ran: skip to the endif
      jumpTo(src_, at(o.end).line + 1);
      return;
    case OKind::Endif:
    case OKind::Do:
      oArgument(o, false, present);
      return;
    case OKind::While: {
      bool cond = oArgument(o, true, present) != 0.0;
      if (o.closesDo) {
        if (cond) {
          countIteration(o);
          jumpTo(src_, at(o.partner).line + 1);
        }
      } else if (!cond) {
        jumpTo(src_, at(o.end).line + 1);
      }
      return;
    }
    case OKind::Endwhile:
      countIteration(o);
      jumpTo(src_, at(o.partner).line);
      return;
    case OKind::Repeat: {
      double n = oArgument(o, true, present);
      if (!Evaluator::nearInteger(n) || n < 0) {
        Cursor c(s.line(o.line), &s.name(), static_cast<int>(o.line + 1));
        c.setPos(o.argPos);
        c.fail(c.col(), "repeat count must be a whole number >= 0");
      }
      long long count = std::llround(n);
      if (count == 0) {
        jumpTo(src_, at(o.end).line + 1);
        return;
      }
      repeats_.push_back(RepeatState{src_, oi, count, frames_.size()});
      return;
    }
    case OKind::Endrepeat: {
      oArgument(o, false, present);
      if (repeats_.empty() || repeats_.back().oline != o.partner)
        throw InputError(SourceLoc{s.name(), static_cast<int>(o.line + 1), o.labelCol},
                         oName(o.label) + " endrepeat reached without its repeat running");
      RepeatState& r = repeats_.back();
      if (--r.remaining > 0) {
        countIteration(o);
        jumpTo(src_, at(o.partner).line + 1);
      } else {
        repeats_.pop_back();
      }
      return;
    }
    case OKind::Break: {
      oArgument(o, false, present);
      popRepeatsInside(o.partner);
      jumpTo(src_, at(at(o.partner).end).line + 1);
      return;
    }
    case OKind::Continue: {
      oArgument(o, false, present);
      const OLine& h = at(o.partner);
      popRepeatsInside(o.partner + 1);
      if (h.kind == OKind::While) {
        countIteration(o);
        jumpTo(src_, h.line);
      } else {
        jumpTo(src_, at(h.end).line);  // the closing while or the endrepeat decides
      }
      return;
    }
  }
}

int Interp::findSubroutine(const std::string& label, int& src) {
  int k = sources_[static_cast<std::size_t>(src_)]->findSub(label);
  if (k >= 0) {
    src = src_;
    return k;
  }
  k = sources_[0]->findSub(label);
  if (k >= 0) {
    src = 0;
    return k;
  }
  auto it = fileSubs_.find(label);
  if (it == fileSubs_.end()) {
    namespace fs = std::filesystem;
    fs::path dir = opt_.subroutineDir.empty() ? fs::path(out_.files[0]).parent_path() : fs::path(opt_.subroutineDir);
    fs::path file = dir / (label + ".ngc");
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return -1;
    if (sources_.size() >= 65535) return -1;
    auto source = std::make_unique<Source>(file.string(), readWholeFile(file.string()), opt_.blockDelete);
    if (source->findSub(label) < 0)
      throw InputError(SourceLoc{file.string(), 1, 1}, "subroutine file has no " + oName(label) + " sub");
    sources_.push_back(std::move(source));
    out_.files.push_back(file.string());
    it = fileSubs_.emplace(label, static_cast<int>(sources_.size() - 1)).first;
  }
  src = it->second;
  return sources_[static_cast<std::size_t>(src)]->findSub(label);
}

void Interp::call(const OLine& o, Cursor& c) {
  std::array<double, 30> args{};
  std::size_t n = 0;
  while (true) {
    char ch = c.peek();
    if (ch == '\0' || ch == '(' || ch == ';') break;
    if (n == args.size()) c.fail(c.col(), "a subroutine takes at most 30 arguments");
    args[n++] = ev_.real(c);
  }
  expectOnlyComments(c, "an O-word");
  int subSrc = 0;
  int soi = findSubroutine(o.label, subSrc);
  if (soi < 0)
    c.fail(o.labelCol, "unknown subroutine " + oName(o.label) + " (no " + oName(o.label) +
                           " sub in this program and no " + o.label + ".ngc beside it)");
  if (frames_.size() >= 10)
    c.fail(o.labelCol, "subroutine calls nested deeper than 10 levels (calling " + oName(o.label) + ")");
  Frame f;
  f.src = src_;
  f.returnLine = line_ + 1;
  f.subSrc = subSrc;
  f.subOline = soi;
  for (std::size_t i = 0; i < 30; ++i) {
    f.saved[i] = num_[i + 1];
    num_[i + 1] = args[i];
  }
  f.repeatDepth = repeats_.size();
  frames_.push_back(f);
  locals_.emplace_back();
  levels_.emplace_back();
  globals_["_value_returned"] = 0.0;
  const Source& target = *sources_[static_cast<std::size_t>(subSrc)];
  jumpTo(subSrc, target.olines()[static_cast<std::size_t>(soi)].line + 1);
}

void Interp::leaveSub(const OLine& o, Cursor& c) {
  char ch = c.peek();
  bool present = ch != '\0' && ch != '(' && ch != ';';
  double v = present ? ev_.real(c) : 0.0;
  expectOnlyComments(c, "an O-word");
  if (frames_.empty())
    c.fail(o.labelCol, oName(o.label) + " " + oKindName(o.kind) + " reached outside a subroutine call");
  Frame f = frames_.back();
  if (present) {
    globals_["_value"] = v;
    globals_["_value_returned"] = 1.0;
  }
  for (std::size_t i = 0; i < 30; ++i) num_[i + 1] = f.saved[i];
  repeats_.resize(f.repeatDepth);
  if (levels_.back().valid && levels_.back().autoRestore) {
    int motionMode = modal_.motion;
    modal_ = levels_.back().modal;
    modal_.motion = motionMode;
  }
  frames_.pop_back();
  locals_.pop_back();
  levels_.pop_back();
  jumpTo(f.src, f.returnLine);
}

// ------------------------------------------------------------------ entry points

Program readGcode(std::string text, const std::string& fileName, const GcodeOptions& options) {
  Program out;
  Interp interp(options, out);
  interp.run(std::make_unique<Source>(fileName, std::move(text), options.blockDelete));
  return out;
}

Program readGcodeFile(const std::string& path, const GcodeOptions& options) {
  return readGcode(readWholeFile(path), path, options);
}

}  // namespace cl::gcode
