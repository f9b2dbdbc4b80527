// One block, executed in the RS-274/NGC order of execution (LinuxCNC manual,
// "G-code Order of Execution"): comment, feed mode, F, S, T, tool change,
// spindle, modal state, coolant, overrides, user M-codes, dwell, plane, units,
// cutter compensation, tool length, coordinate system, path control, distance
// mode, retract mode, G10/G28/G30/G92 (non-modal), motion, stop.
#include <cmath>

#include "gcode/interp.h"

namespace cl::gcode {

namespace {

char upper(char c) { return static_cast<char>(c - 'a' + 'A'); }

bool usesAxisWords(int nonModal) {
  return nonModal == 100 || nonModal == 280 || nonModal == 300 || nonModal == 520 || nonModal == 920;
}

bool isCycle(int motion) {
  return motion == 730 || motion == 740 || (motion >= 810 && motion <= 890);
}

int firstAxisCol(const Block& b) {
  int col = 0;
  for (char l : {'x', 'y', 'z', 'a', 'b', 'c', 'u', 'v', 'w'})
    if (b.has(l) && (col == 0 || b[l].col < col)) col = b[l].col;
  for (const Word* w : {&b.polarRadius, &b.polarAngle})
    if (w->set && (col == 0 || w->col < col)) col = w->col;
  return col;
}

int wholeNumber(const Cursor& c, const Word& w, char letter, double min) {
  if (!Evaluator::nearInteger(w.v) || w.v < min)
    c.fail(w.col, std::string(1, upper(letter)) + " must be a whole number" +
                      (min > 0 ? " >= " + std::to_string(static_cast<int>(min)) : std::string(" >= 0")));
  return static_cast<int>(std::llround(w.v));
}

}  // namespace

void Interp::addWarning(int col, const std::string& message) {
  const Source& s = *sources_[static_cast<std::size_t>(src_)];
  out_.warnings.push_back(Warning{SourceLoc{s.name(), static_cast<int>(line_ + 1), col}, message});
}

void Interp::checkCodes(const Block& b, const Cursor& c) {
  for (std::uint32_t m = b.gMask; m; m &= m - 1) {
    const CodeWord& g = b.g[static_cast<std::size_t>(__builtin_ctz(m))];
    CodeInfo info = gCode(g.code);
    if (info.support == Support::Refused) c.fail(g.col, gName(g.code) + ": " + info.what);
    if (info.support == Support::Warn)
      warnOnce(gName(g.code), g.col, [&] { return gName(g.code) + ": " + info.what; });
  }
  for (std::uint32_t mm = b.mMask; mm; mm &= mm - 1) {
    const CodeWord& m = b.m[static_cast<std::size_t>(__builtin_ctz(mm))];
    CodeInfo info = mCode(m.code);
    if (info.support != Support::Warn) continue;
    std::string name = "M" + std::to_string(m.code);
    warnOnce(name, m.col, [&] { return name + ": " + info.what; });
  }
  constexpr std::uint32_t extra = Block::bit('a') | Block::bit('b') | Block::bit('c') | Block::bit('u') |
                                  Block::bit('v') | Block::bit('w') | Block::kSpindleBit;
  if (!(b.letterMask & extra)) return;
  for (char l : {'a', 'b', 'c', 'u', 'v', 'w'})
    if (b.has(l))
      warnOnce(std::string("axis ") + l, b[l].col,
               [&] { return std::string(1, upper(l)) + " words are ignored: the path has X, Y and Z only"; });
  if (b.spindleNumber.set) warnOnce("$", b.spindleNumber.col, [] { return std::string("$ (spindle number) is ignored"); });
}

void Interp::checkWordUse(const Block& b, int motion, const Cursor& c) const {
  bool arcMove = motion == 20 || motion == 30;
  bool g5 = motion == 50 || motion == 51;
  for (char l : {'i', 'j'})
    if (b.has(l) && !arcMove && !g5 && motion != 870)
      c.fail(b[l].col, std::string(1, upper(l)) + " word with no G2, G3, G5, G5.1 or G87 to use it");
  if (b.has('k') && !arcMove && motion != 870 && motion != 330 && motion != 331)
    c.fail(b['k'].col, "K word with no G2, G3, G33 or G87 to use it");
  if (b.has('r') && !arcMove && !isCycle(motion) && b.gCodeOf(kGNonModal) != 100)
    c.fail(b['r'].col, "R word with no G2, G3, G10 or canned cycle to use it");
}

void Interp::executeBlock(const Block& b, Cursor& c) {
  checkCodes(b, c);
  int motionCode = b.gCodeOf(kGMotion);
  int nonModalCode = b.gCodeOf(kGNonModal);
  bool axes = b.axisWords();
  // G43.1 (dynamic tool length) takes its Z from the line like G10/G92 do.
  bool nonModalAxes = usesAxisWords(nonModalCode) || b.gCodeOf(kGToolLength) == 431;
  if (nonModalAxes && motionCode >= 0 && axes)
    c.fail(b.g[kGMotion].col, gName(nonModalCode) + " and " + gName(motionCode) +
                                  " in one block both want the axis words");
  int motion = motionCode;
  int motionCol = motionCode >= 0 ? b.g[kGMotion].col : firstAxisCol(b);
  if (axes && !nonModalAxes) {
    if (motion < 0) motion = modal_.motion;
    if (motion == 800)
      c.fail(firstAxisCol(b), motionCode == 800 ? "G80 cannot take axis words"
                                                : "axis words with no motion mode to use them (G80 is active)");
  }
  if (nonModalCode == 530 && motion != 0 && motion != 10)
    c.fail(b.g[kGNonModal].col, "G53 needs G0 or G1");
  checkWordUse(b, motion, c);

  // 3-4: feed mode, then F in the units that are active before this block's G20/G21.
  if (b.hasG(kGFeedMode)) modal_.feedMode = b.gCodeOf(kGFeedMode);
  if (b.has('f')) {
    if (b.get('f') < 0) c.fail(b['f'].col, "F must not be negative");
    if (modal_.feedMode != 930) modal_.feed = b.get('f') * unit();
    if (b.hasG(kGUnits) && (b.gCodeOf(kGUnits) == 200) != modal_.inch)
      warnOnce("F-units", b['f'].col, [&] {
        return "F in the same block as " + gName(b.gCodeOf(kGUnits)) +
               " is read in the units before the change (LinuxCNC's order of execution)";
      });
  }
  // 5-6: spindle speed, tool selection.
  if (b.has('s')) {
    if (b.get('s') < 0) c.fail(b['s'].col, "S must not be negative");
    modal_.speed = b.get('s');
  }
  if (b.has('t')) selectedTool_ = wholeNumber(c, b['t'], 't', 0);
  // 7-13: M-codes (tool change, spindle, state, coolant, overrides).
  mCodes(b, c);
  // 14: dwell.
  if (nonModalCode == 40) {
    if (!b.has('p')) c.fail(b.g[kGNonModal].col, "G4 needs P (the dwell time in seconds)");
    if (b.get('p') < 0) c.fail(b['p'].col, "the dwell time P must not be negative");
    out_.dwellSeconds += b.get('p');
  }
  // 15-22: plane, units, compensation, coordinate system, modes.
  if (b.hasG(kGPlane)) {
    int g = b.gCodeOf(kGPlane);
    modal_.plane = g == 170 ? Plane::XY : g == 180 ? Plane::ZX : Plane::YZ;
  }
  if (b.hasG(kGUnits)) modal_.inch = b.gCodeOf(kGUnits) == 200;
  if (b.hasG(kGCoordSystem)) {
    int g = b.gCodeOf(kGCoordSystem);
    modal_.coordSystem = g <= 590 ? (g - 540) / 10 : 6 + (g - 591);
  }
  if (b.hasG(kGDistance)) modal_.incremental = b.gCodeOf(kGDistance) == 910;
  if (b.hasG(kGArcDistance)) modal_.arcAbsolute = b.gCodeOf(kGArcDistance) == 901;
  if (b.hasG(kGRetract)) modal_.retractToR = b.gCodeOf(kGRetract) == 990;
  // 23: reference points, coordinate data, axis offsets.
  nonModal(b, c);
  // 24: motion.
  if (motion >= 0) runMotion(motion, b, c, motionCol);
  // 25: stop.
  if (b.hasM(kMStop)) {
    int m = b.m[kMStop].code;
    if (m == 2 || m == 30) ended_ = true;
  }
}

void Interp::mCodes(const Block& b, const Cursor& c) {
  if (b.hasM(kMTool)) {
    if (b.m[kMTool].code == 6) {
      currentTool_ = selectedTool_;
    } else {  // M61 Q: set the tool number without a change
      if (!b.has('q')) c.fail(b.m[kMTool].col, "M61 needs Q (the tool number)");
      currentTool_ = wholeNumber(c, b['q'], 'q', 0);
    }
  }
  if (b.hasM(kMSpindle) && b.m[kMSpindle].code != 19) modal_.spindle = b.m[kMSpindle].code;
  if (b.hasM(kMState)) {
    LevelState& level = levels_.back();
    switch (b.m[kMState].code) {
      case 70: level = LevelState{true, false, modal_}; break;
      case 71: level.valid = false; break;
      case 72: {
        if (!level.valid) c.fail(b.m[kMState].col, "M72 without a state saved by M70 or M73");
        int motionMode = modal_.motion;
        modal_ = level.modal;
        modal_.motion = motionMode;
        break;
      }
      case 73: level = LevelState{true, true, modal_}; break;
      default: break;
    }
  }
}

void Interp::nonModal(const Block& b, const Cursor& c) {
  int code = b.gCodeOf(kGNonModal);
  double u = unit();
  switch (code) {
    case 100: g10(b, c); break;
    case 280: case 300: reference(code, b, c); break;
    case 281: home28_ = pos_; break;
    case 301: home30_ = pos_; break;
    case 920: {
      if (!(b.has('x') || b.has('y') || b.has('z')))
        c.fail(b.g[kGNonModal].col, "G92 needs at least one of X, Y, Z");
      Vec3 work = coord_[static_cast<std::size_t>(modal_.coordSystem)];
      for (int k = 0; k < 3; ++k) {
        char l = static_cast<char>('x' + k);
        if (b.has(l)) g92_[k] = pos_[k] - work[k] - b.get(l) * u;
      }
      g92Saved_ = g92_;
      g92Applied_ = true;
      break;
    }
    case 921: g92_ = g92Saved_ = Vec3::Zero(); g92Applied_ = false; break;
    case 922: g92_ = Vec3::Zero(); g92Applied_ = false; break;
    case 923: g92_ = g92Saved_; g92Applied_ = true; break;
    case 520:  // G52: a local offset of the current coordinate system (shares G92's registers)
      for (int k = 0; k < 3; ++k) {
        char l = static_cast<char>('x' + k);
        if (b.has(l)) g92_[k] = b.get(l) * u;
      }
      g92Saved_ = g92_;
      g92Applied_ = !g92_.isZero();
      break;
    default: break;
  }
}

void Interp::g10(const Block& b, const Cursor& c) {
  int col = b.g[kGNonModal].col;
  if (!b.has('l')) c.fail(col, "G10 needs an L word (L1, L2, L10, L11 or L20)");
  int l = wholeNumber(c, b['l'], 'l', 0);
  if (l == 1 || l == 10 || l == 11) {
    warnOnce("G10L" + std::to_string(l), col, [&] { return "G10 L" + std::to_string(l) + " (tool table) is ignored"; });
    return;
  }
  if (l != 2 && l != 20) c.fail(b['l'].col, "G10 L" + std::to_string(l) + " is not a G10 form (L1, L2, L10, L11, L20)");
  if (!b.has('p')) c.fail(col, "G10 L" + std::to_string(l) + " needs P0 to P9 (the coordinate system)");
  int p = wholeNumber(c, b['p'], 'p', 0);
  if (p > 9) c.fail(b['p'].col, "G10 P must be 0 to 9 (0 = the current coordinate system)");
  if (b.has('r') && b.get('r') != 0.0)
    c.fail(b['r'].col, "coordinate system rotation (G10 L2 R) is not supported");
  Vec3& sys = coord_[static_cast<std::size_t>(p == 0 ? modal_.coordSystem : p - 1)];
  double u = unit();
  for (int k = 0; k < 3; ++k) {
    char ax = static_cast<char>('x' + k);
    if (!b.has(ax)) continue;
    sys[k] = l == 2 ? b.get(ax) * u : pos_[k] - g92_[k] - b.get(ax) * u;
  }
}

}  // namespace cl::gcode
