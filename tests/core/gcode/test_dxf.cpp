// DXF through dxflib: entities, units, layers, chaining into contours, and the
// located errors for damaged files. The drawings are written by
// tests/data/dxf/make_dxf.py; the expected numbers follow from that geometry.
#include <cmath>
#include <numbers>

#include "gcode/chain.h"
#include "gcode/dxf_reader.h"
#include "gcode/spline_math.h"
#include "gcode/summary.h"
#include "gcode_test_util.h"

namespace cl::gcode {
namespace {

using testing::near3;
constexpr double kPi = std::numbers::pi;

// CONTOURLAB_TEST_DATA_DIR points at tests/core/data from here, so the source
// root is used instead.
std::string data(const std::string& name) { return std::string(CONTOURLAB_SOURCE_DIR) + "/tests/data/dxf/" + name; }

std::string dxfError(const std::string& name) {
  try {
    readDxf(data(name), {});
  } catch (const InputError& e) {
    std::string s = e.formatted();
    return s.replace(s.find(data(name)), data(name).size(), name);
  }
  return "";
}

double totalLength(const Program& p) {
  double L = 0;
  for (const Move& m : p.moves)
    if (m.kind != MoveKind::Rapid) L += moveLength(p, m);
  return L;
}

TEST(Dxf, SquareOnItsLayerIsOneClosedContour) {
  DxfOptions o;
  o.layer = "cut";  // layer names ignore case
  DxfDrawing d = readDxf(data("square.dxf"), o);
  EXPECT_EQ(d.pieces.size(), 4u);
  EXPECT_EQ(d.mmPerUnit, 1.0);
  Program c = chainPieces(d.program, d.pieces, 1e-3);
  ASSERT_EQ(c.moves.size(), 4u);  // no rapid: a single contour
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(c.moves[i].kind, MoveKind::Line);
    EXPECT_TRUE(near3(c.moves[i].from, c.moves[(i + 3) % 4].to)) << i;
  }
  EXPECT_DOUBLE_EQ(totalLength(c), 40.0);
  // The reversed line (10,10)->(10,0) is run as (10,0)->(10,10).
  EXPECT_TRUE(near3(c.moves[1].from, Vec3(10, 0, 0)));
  EXPECT_TRUE(near3(c.moves[1].to, Vec3(10, 10, 0)));
  EXPECT_EQ(c.moves[1].line, 63);  // the line of the LINE's "0" group
}

TEST(Dxf, AllLayersAndIgnoredEntities) {
  DxfDrawing d = readDxf(data("square.dxf"), {});
  EXPECT_EQ(d.pieces.size(), 5u);
  EXPECT_EQ(d.layers, (std::vector<std::string>{"CUT", "NOTES"}));
  ASSERT_EQ(d.program.warnings.size(), 1u);
  EXPECT_EQ(d.program.warnings[0].message, "DXF TEXT entities are ignored");
  EXPECT_EQ(d.program.warnings[0].loc.line, 79);
  Program c = chainPieces(d.program, d.pieces, 1e-3);
  // square, a rapid to the stray line, the stray line
  ASSERT_EQ(c.moves.size(), 6u);
  EXPECT_EQ(c.moves[4].kind, MoveKind::Rapid);
  EXPECT_TRUE(near3(c.moves[5].to, Vec3(60, 50, 0)));
}

TEST(Dxf, InchSlotWithArcs) {
  DxfDrawing d = readDxf(data("slot_inch.dxf"), {});
  EXPECT_DOUBLE_EQ(d.mmPerUnit, 25.4);
  Program c = chainPieces(d.program, d.pieces, 1e-3);
  ASSERT_EQ(c.moves.size(), 4u);
  EXPECT_NEAR(totalLength(c), (4.0 + kPi) * 25.4, 1e-9);
  const Move& a = c.moves[1];
  EXPECT_EQ(a.kind, MoveKind::Arc);
  EXPECT_TRUE(near3(a.center, Vec3(2, 0.5, 0) * 25.4));
  EXPECT_NEAR(a.sweep, kPi, 1e-12);
  EXPECT_TRUE(near3(a.to, Vec3(2, 1, 0) * 25.4, 1e-9));
  DxfOptions mm;
  mm.units = DxfOptions::Units::Mm;
  EXPECT_DOUBLE_EQ(readDxf(data("slot_inch.dxf"), mm).mmPerUnit, 1.0);
}

TEST(Dxf, PolylineBulge) {
  DxfDrawing d = readDxf(data("bulge.dxf"), {});
  ASSERT_EQ(d.pieces.size(), 1u);
  const auto& mv = d.program.moves;
  ASSERT_EQ(mv.size(), 4u);
  EXPECT_EQ(mv[1].kind, MoveKind::Arc);
  EXPECT_TRUE(near3(mv[1].center, Vec3(10, 5, 0)));
  EXPECT_NEAR(mv[1].radius, 5.0, 1e-12);
  EXPECT_NEAR(mv[1].sweep, kPi, 1e-12);  // bulge 1 = a counter-clockwise half circle
  EXPECT_TRUE(near3(mv[3].to, Vec3(0, 0, 0)));  // closed
  EXPECT_NEAR(totalLength(d.program), 30.0 + 5 * kPi, 1e-9);
  Summary s = summarize(d.program, 100);
  EXPECT_TRUE(near3(s.hi, Vec3(15, 10, 0)));  // the half circle bulges out to x = 15
}

TEST(Dxf, CircleEllipseAndMirroredArc) {
  DxfDrawing d = readDxf(data("conics.dxf"), {});
  ASSERT_EQ(d.pieces.size(), 3u);
  const auto& mv = d.program.moves;
  EXPECT_TRUE(near3(mv[0].from, Vec3(5, 0, 0)));
  EXPECT_TRUE(near3(mv[0].to, mv[0].from));
  EXPECT_NEAR(mv[0].sweep, 2 * kPi, 1e-12);
  ASSERT_EQ(mv[1].kind, MoveKind::Spline);
  const Spline& e = d.program.splines[mv[1].spline];
  EXPECT_EQ(e.degree, 2);
  EXPECT_EQ(e.points.size(), 9u);  // four quarter arcs
  for (int i = 0; i <= 40; ++i) {
    Vec3 q = splinePoint(e, splineT0(e) + (splineT1(e) - splineT0(e)) * i / 40.0);
    double u = (q.x() - 20) / 4, v = q.y() / 2;
    EXPECT_NEAR(u * u + v * v, 1.0, 1e-12) << i;  // exactly on the ellipse
  }
  // ARC centre (3, 0) with extrusion -Z: in world coordinates centre (-3, 0), clockwise.
  const Move& a = mv[2];
  EXPECT_TRUE(near3(a.center, Vec3(-3, 0, 0)));
  EXPECT_TRUE(near3(a.from, Vec3(-4, 0, 0)));
  EXPECT_TRUE(near3(a.to, Vec3(-3, 1, 0), 1e-12));
  EXPECT_FALSE(a.ccw);
  EXPECT_NEAR(a.sweep, -kPi / 2, 1e-12);
}

TEST(Dxf, Splines) {
  DxfDrawing d = readDxf(data("splines.dxf"), {});
  ASSERT_EQ(d.pieces.size(), 2u);
  const Spline& b = d.program.splines[0];
  EXPECT_EQ(b.degree, 3);
  EXPECT_TRUE(b.weights.empty());  // all weights 1: polynomial
  EXPECT_EQ(b.form, Spline::Form::BSpline);
  EXPECT_TRUE(near3(splinePoint(b, 0.5), Vec3(2, 1.5, 0)));
  const Spline& f = d.program.splines[1];
  for (const Vec3& q : {Vec3(10, 0, 0), Vec3(13, 1, 0)}) {
    bool hit = near3(splinePoint(f, splineT0(f)), q) || near3(splinePoint(f, splineT1(f)), q);
    EXPECT_TRUE(hit) << q.transpose();
  }
}

TEST(Dxf, DamagedFiles) {
  EXPECT_EQ(dxfError("truncated.dxf"), "error: truncated.dxf:32:1: truncated DXF: the file ends without '0 / EOF'");
  EXPECT_EQ(dxfError("bad_number.dxf"), "error: bad_number.dxf:20:1: bad number '1.2.3' for DXF group code 10");
  EXPECT_EQ(dxfError("not_a_dxf.dxf"),
            "error: not_a_dxf.dxf:1:1: not a DXF file or damaged: group code 'hello world' is not an integer");
  EXPECT_EQ(dxfError("binary.dxf"), "error: binary.dxf:1:1: binary DXF is not supported: save the drawing as ASCII DXF");
  EXPECT_EQ(dxfError("missing.dxf"), "error: missing.dxf: cannot open file");
}

TEST(Chain, ReversesAndJoinsWithinTolerance) {
  // Three segments of a triangle given as a -> b, c -> b (reversed), c -> a,
  // with a 0.0005 mm gap that the 0.001 mm tolerance closes.
  Program p;
  p.files.push_back("t");
  auto add = [&](Vec3 a, Vec3 b) {
    Move m;
    m.kind = MoveKind::Line;
    m.from = a;
    m.to = b;
    p.moves.push_back(m);
  };
  add(Vec3(0, 0, 0), Vec3(4, 0, 0));
  add(Vec3(0, 3, 0), Vec3(4.0005, 0, 0));
  add(Vec3(0, 3, 0), Vec3(0, 0, 0));
  std::vector<PieceSpan> pieces{{0, 1}, {1, 1}, {2, 1}};
  Program c = chainPieces(p, pieces, 1e-3);
  ASSERT_EQ(c.moves.size(), 3u);
  EXPECT_TRUE(near3(c.moves[1].from, Vec3(4, 0, 0)));  // snapped onto the previous end
  EXPECT_TRUE(near3(c.moves[1].to, Vec3(0, 3, 0)));
  EXPECT_TRUE(near3(c.moves[2].to, Vec3(0, 0, 0)));
  // With a tighter tolerance the gap stays open: one open contour that starts
  // at the far end of the gap and ends at its near end.
  Program open = chainPieces(p, pieces, 1e-4);
  ASSERT_EQ(open.moves.size(), 3u);
  for (const Move& m : open.moves) EXPECT_NE(m.kind, MoveKind::Rapid);
  EXPECT_TRUE(near3(open.moves.front().from, Vec3(4.0005, 0, 0)));
  EXPECT_TRUE(near3(open.moves.back().to, Vec3(4, 0, 0)));
}

}  // namespace
}  // namespace cl::gcode
