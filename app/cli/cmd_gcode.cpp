// contourlab-cli gcode FILE --segments | --summary
// Reads a G-code program (or a .dxf drawing / .csv point list) and prints its
// moves in mm as JSON (SPEC section 9) or a summary with the cycle time.
// Warnings go to stderr; nothing reaches stdout unless the whole file was read.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "gcode/chain.h"
#include "gcode/csv_reader.h"
#include "gcode/dxf_reader.h"
#include "gcode/gcode.h"
#include "gcode/path_build.h"
#include "gcode/path_import.h"
#include "gcode/segments_json.h"
#include "gcode/spline_math.h"
#include "gcode/summary.h"
#include "motion/feed_profile.h"
#include "util/error.h"

namespace cl::cli {

namespace {

const char* kUsage =
    "usage: contourlab-cli gcode FILE (--segments | --summary) [options]\n"
    "  FILE                 a G-code program (.ngc, .nc, ...), a .dxf drawing or a .csv point list\n"
    "  --segments           JSON array of the moves in mm\n"
    "  --summary            moves, lengths, bounding box and cycle time (constant feed)\n"
    "  --inch               start in G20 (inch) instead of G21\n"
    "  --no-block-delete    run lines that start with '/'\n"
    "  --rapid-mm-s V       rapid speed for the cycle time (default 100 mm/s)\n"
    "  --feed-mm-s V        feed for moves without one (DXF, CSV) in the cycle time\n"
    "  --profile P          constant (default), trapezoid or scurve: the speed profile of the cycle time\n"
    "  --accel-mm-s2 A      acceleration limit of trapezoid/scurve (default 500)\n"
    "  --jerk-mm-s3 J       jerk limit of scurve (default 10000)\n"
    "  --max-loop-iterations N  runaway-loop limit (default 1000000)\n"
    "  --layer NAME         DXF: only this layer\n"
    "  --tolerance-mm V     DXF: join entity ends closer than this (default 0.001)\n"
    "  --spline             CSV: interpolating cubic B-spline instead of a polyline\n";

double numberOption(const ParsedArgs& a, const std::string& name, double fallback, double min) {
  if (!a.has(name)) return fallback;
  std::string s = a.value(name);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !(v > min)) throw InputError({}, "option " + name + " needs a number above " + gcode::jsonNumber(min));
  return v;
}

// Unit tangent of a move at its start or end, from the move's own geometry.
gcode::Vec3 moveTangent(const gcode::Program& p, const gcode::Move& m, bool atEnd) {
  using gcode::MoveKind;
  using gcode::Vec3;
  if (m.kind == MoveKind::Arc) {
    int a1 = m.plane == gcode::Plane::XY ? 0 : m.plane == gcode::Plane::ZX ? 2 : 1;
    int a2 = m.plane == gcode::Plane::XY ? 1 : m.plane == gcode::Plane::ZX ? 0 : 2;
    int n = 3 - a1 - a2;
    const Vec3& q = atEnd ? m.to : m.from;
    double r1 = q[a1] - m.center[a1], r2 = q[a2] - m.center[a2];
    // d/dphi of center + R (cos e1 + sin e2) + rise * phi / |sweep| along the normal
    double sgn = m.sweep > 0 ? 1.0 : -1.0;
    Vec3 t = Vec3::Zero();
    t[a1] = -sgn * r2;
    t[a2] = sgn * r1;
    t[n] = (m.to[n] - m.from[n]) / std::fabs(m.sweep);
    return t.normalized();
  }
  if (m.kind == MoveKind::Spline) {
    const gcode::Spline& s = p.splines[m.spline];
    double t0 = gcode::splineT0(s), t1 = gcode::splineT1(s), h = (t1 - t0) * 1e-6;
    Vec3 d = atEnd ? gcode::splinePoint(s, t1) - gcode::splinePoint(s, t1 - h)
                   : gcode::splinePoint(s, t0 + h) - gcode::splinePoint(s, t0);
    return d.normalized();
  }
  return (m.to - m.from).normalized();
}

// Time to run every move (rapids at `rapid`) under a trapezoid or S-curve profile
// from the motion library, stopping at corners sharper than one degree.
double profileTime(const gcode::Program& p, const motion::ProfileLimits& lim, double rapid, double defaultFeed,
                   bool& known) {
  std::vector<motion::FeedPiece> pieces;
  pieces.reserve(p.moves.size());
  known = true;
  const double cosStop = std::cos(1.0 * 3.14159265358979323846 / 180.0);
  for (std::size_t i = 0; i < p.moves.size(); ++i) {
    const gcode::Move& m = p.moves[i];
    motion::FeedPiece f;
    f.length = gcode::moveLength(p, m);
    f.vmax = m.kind == gcode::MoveKind::Rapid ? rapid : (m.feed > 0 ? m.feed : defaultFeed);
    if (!(f.vmax > 0)) known = false;
    f.stopAtStart = i > 0 && moveTangent(p, p.moves[i - 1], true).dot(moveTangent(p, m, false)) < cosStop;
    if (f.length > 0 && f.vmax > 0) pieces.push_back(f);
  }
  if (!known || pieces.empty()) return 0.0;
  return motion::SpeedProfile(pieces, lim).duration();
}

}  // namespace

int cmdGcode(const Args& args) {
  ParsedArgs a = parseArgs(args, {{"--segments", false}, {"--summary", false}, {"--inch", false},
                                  {"--no-block-delete", false}, {"--rapid-mm-s", true}, {"--feed-mm-s", true}, {"--profile", true}, {"--accel-mm-s2", true}, {"--jerk-mm-s3", true},
                                  {"--max-loop-iterations", true}, {"--layer", true},
                                  {"--tolerance-mm", true}, {"--spline", false}, {"--help", false}});
  if (a.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (a.positional.size() != 1 || a.has("--segments") == a.has("--summary")) {
    return fail("gcode needs one FILE and exactly one of --segments or --summary (see contourlab-cli gcode --help)");
  }
  const std::string& file = a.positional[0];
  double rapid = numberOption(a, "--rapid-mm-s", 100.0, 0.0);
  double tol = numberOption(a, "--tolerance-mm", 0.001, 0.0);
  double defaultFeed = numberOption(a, "--feed-mm-s", 0.0, 0.0);
  motion::ProfileLimits limits;
  std::string profile = a.value("--profile", "constant");
  if (profile == "trapezoid") limits.profile = motion::Profile::Trapezoid;
  else if (profile == "scurve") limits.profile = motion::Profile::SCurve;
  else if (profile != "constant") throw InputError({}, "--profile must be constant, trapezoid or scurve, not '" + profile + "'");
  limits.accel = numberOption(a, "--accel-mm-s2", limits.accel, 0.0);
  limits.jerk = numberOption(a, "--jerk-mm-s3", limits.jerk, 0.0);
  // The importer table decides; any other extension is read as G-code.
  std::string_view ext = io::pathTypeForFile(file);

  gcode::Program prog;
  double gapTol = 1e-6;
  bool fromDrawing = false;
  if (ext == "dxf") {
    gcode::DxfOptions o;
    o.layer = a.value("--layer");
    gcode::DxfDrawing d = gcode::readDxf(file, o);
    if (d.pieces.empty())
      throw InputError(SourceLoc{file, 1, 1}, o.layer.empty() ? "the drawing has no LINE, ARC, CIRCLE, ELLIPSE, POLYLINE or SPLINE entities"
                                                              : "no usable entities on layer '" + o.layer + "'");
    prog = gcode::chainPieces(d.program, d.pieces, tol);
    gapTol = std::max(tol, 1e-6);
    fromDrawing = true;
  } else if (ext == "csv") {
    gcode::CsvOptions o;
    o.spline = a.has("--spline");
    prog = gcode::readCsvPath(file, o);
    fromDrawing = true;
  } else {
    gcode::GcodeOptions o;
    o.inch = a.has("--inch");
    o.blockDelete = !a.has("--no-block-delete");
    o.maxLoopIterations = static_cast<long long>(numberOption(a, "--max-loop-iterations", 1e6, 0.0));
    prog = gcode::readGcodeFile(file, o);
  }

  // Everything is computed before anything is printed: no partial output.
  std::ostringstream out;
  if (a.has("--segments")) {
    gcode::writeSegments(out, prog);
  } else {
    gcode::Summary s = gcode::summarize(prog, rapid, defaultFeed);
    gcode::SummaryExtras x;
    x.file = file;
    x.rapidMmS = rapid;
    x.profile = profile;
    if (limits.profile != motion::Profile::Constant) {
      bool known = true;
      double t = profileTime(prog, limits, rapid, defaultFeed, known);
      x.motionTime = known ? t : -2.0;
    }
    bool anyFeed = std::any_of(prog.moves.begin(), prog.moves.end(),
                               [](const gcode::Move& m) { return m.kind != gcode::MoveKind::Rapid; });
    if (anyFeed) {
      gcode::BuildOptions bo;
      bo.rapidMmS = rapid;
      bo.gapTol = gapTol;
      bo.programFeed = !fromDrawing;
      bo.fileForErrors = file;
      auto path = gcode::buildPath(prog, bo);
      const auto* info = path->segments();
      x.pathPieces = info ? static_cast<long long>(info->size()) : 1;
      x.pathLength = path->length();
    }
    gcode::writeSummary(out, prog, s, x);
  }
  for (const auto& w : prog.warnings) std::cerr << w.formatted() << "\n";
  std::cout << out.str();
  return 0;
}

}  // namespace cl::cli
