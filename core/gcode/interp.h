// The interpreter behind readGcode (internal header). Its work is split over
// interp.cpp (program flow, O-words), interp_params.cpp (parameters),
// execute.cpp (one block in the RS-274/NGC order of execution), motion.cpp
// (lines, arcs, splines) and cycles.cpp (canned cycles).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "gcode/block.h"
#include "gcode/expr.h"
#include "gcode/gcode.h"
#include "gcode/source.h"

namespace cl::gcode {

// Transparent hashing so named parameters are found by string_view without a
// temporary std::string.
struct NameHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
struct NameEq {
  using is_transparent = void;
  bool operator()(std::string_view a, std::string_view b) const { return a == b; }
};
using NamedParams = std::unordered_map<std::string, double, NameHash, NameEq>;

// What M70 saves and M72 restores: the modal settings, not the position.
struct Modal {
  int motion = 800;            // G80
  Plane plane = Plane::XY;     // G17
  bool inch = false;           // G20 / G21
  bool incremental = false;    // G91 / G90
  bool arcAbsolute = false;    // G90.1 / G91.1
  int feedMode = 940;          // G93 / G94 / G95
  bool retractToR = false;     // G99 / G98
  int coordSystem = 0;         // 0..8 = G54..G59.3
  double feed = 0.0;           // mm/min (G94) or mm/rev (G95), physical
  double speed = 0.0;          // rpm
  int spindle = 5;             // M3 / M4 / M5
};

class Interp final : public ParamAccess {
 public:
  Interp(const GcodeOptions& options, Program& out);
  void run(std::unique_ptr<Source> main);

  double numbered(int index) const override;
  bool named(std::string_view name, double& value) const override;

 private:
  // ---- program flow (interp.cpp)
  struct Frame {
    int src = 0;                  // source of the caller
    std::size_t returnLine = 0;   // line after the call
    int subSrc = 0, subOline = -1;
    std::array<double, 30> saved{};  // the caller's #1..#30
    std::size_t repeatDepth = 0;
  };
  struct RepeatState {
    int src, oline;
    long long remaining;
    std::size_t frame;
  };
  struct LevelState {  // M70..M73 per call level
    bool valid = false, autoRestore = false;
    Modal modal;
  };
  void execOWord(int oi);
  void jumpTo(int src, std::size_t line);
  double oArgument(const OLine& o, bool required, bool& present);
  void call(const OLine& o, Cursor& c);
  void leaveSub(const OLine& o, Cursor& c);
  void countIteration(const OLine& o);
  int findSubroutine(const std::string& label, int& src);
  void popRepeatsInside(int oline);
  void setNumbered(int index, double v, const Cursor& c, int col);
  void setNamed(std::string_view name, double v, const Cursor& c, int col);
  bool predefined(std::string_view name, double& v) const;

  // ---- one block (execute.cpp)
  void executeBlock(const Block& b, Cursor& c);
  void applyAssignments(const Block& b, const Cursor& c);
  void checkCodes(const Block& b, const Cursor& c);
  void checkWordUse(const Block& b, int motion, const Cursor& c) const;
  void mCodes(const Block& b, const Cursor& c);
  void nonModal(const Block& b, const Cursor& c);
  void g10(const Block& b, const Cursor& c);
  // Warns once per key; the message is only built the first time.
  template <class MakeMessage>
  void warnOnce(const std::string& key, int col, const MakeMessage& message) {
    if (warned_.insert(key).second) addWarning(col, message());
  }
  void addWarning(int col, const std::string& message);

  // ---- motion (motion.cpp)
  void runMotion(int code, const Block& b, const Cursor& c, int codeCol);
  Vec3 endPoint(const Block& b, bool machine, const Cursor& c) const;
  Vec3 programPos() const;   // current position in program coordinates and units
  Vec3 offsets() const;      // work + G92 offsets (mm)
  double feedFor(const Block& b, const Cursor& c, int col, const char* what, double lengthMm) const;
  void addLine(MoveKind kind, const Vec3& to, double feed);
  void arc(bool ccw, const Block& b, const Cursor& c, int col);
  void spline(int code, const Block& b, const Cursor& c, int col);
  void nurbs(int code, const Block& b, const Cursor& c, int col);
  void reference(int code, const Block& b, const Cursor& c);

  // ---- canned cycles (cycles.cpp)
  void runCycle(int code, const Block& b, const Cursor& c, int col);

  double unit() const { return modal_.inch ? 25.4 : 1.0; }

  const GcodeOptions& opt_;
  Program& out_;
  std::vector<std::unique_ptr<Source>> sources_;
  std::unordered_map<std::string, int> fileSubs_;  // label -> source of a loaded name.ngc
  Evaluator ev_;
  Block block_;

  // program counter
  int src_ = 0;
  std::size_t line_ = 0;
  std::size_t nextO_ = 0;  // index of the first O-line at or after line_
  bool ended_ = false;
  bool jumped_ = false;
  long long iterations_ = 0;
  std::vector<Frame> frames_;
  std::vector<RepeatState> repeats_;
  std::vector<LevelState> levels_;

  // parameters
  std::vector<double> num_;
  NamedParams globals_;
  std::vector<NamedParams> locals_;  // [0] = main program, then one per call

  // machine state
  Modal modal_;
  Vec3 pos_ = Vec3::Zero();               // machine coordinates, mm
  std::array<Vec3, 9> coord_{};            // G54..G59.3 origins, mm
  Vec3 g92_ = Vec3::Zero(), g92Saved_ = Vec3::Zero();
  bool g92Applied_ = false;
  Vec3 home28_ = Vec3::Zero(), home30_ = Vec3::Zero();
  int selectedTool_ = 0, currentTool_ = 0;

  // canned cycle memory (program units, as LinuxCNC keeps them)
  double cycleR_ = 0, cycleCC_ = 0, cycleP_ = 0, cycleQ_ = 0, cycleI_ = 0, cycleJ_ = 0, cycleK_ = 0;
  bool cycleIlValid_ = false;
  double cycleIl_ = 0;

  // splines
  bool g5Valid_ = false;      // the previous move was a G5 (I, J may be left out)
  double g5I_ = 0, g5J_ = 0;  // mm
  bool nurbsOpen_ = false;
  int nurbsOrder_ = 3, nurbsLine_ = 0, nurbsCol_ = 0;
  std::vector<Vec3> nurbsPts_;
  std::vector<double> nurbsW_;

  std::unordered_set<std::string> warned_;
};

}  // namespace cl::gcode
