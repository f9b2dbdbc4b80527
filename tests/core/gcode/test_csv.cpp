// CSV point lists: header or not, comments, polyline or interpolating spline,
// and the located error of every kind of bad cell.
#include "gcode/csv_reader.h"
#include "gcode/spline_math.h"
#include "gcode/summary.h"
#include "gcode_test_util.h"

namespace cl::gcode {
namespace {

using testing::near3;

std::string data(const std::string& name) { return std::string(CONTOURLAB_SOURCE_DIR) + "/tests/data/csv/" + name; }

std::string csvError(const std::string& text) {
  try {
    readCsvText(text, "p.csv", {});
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "";
}

TEST(Csv, HeaderCommentsAndPolyline) {
  Program p = readCsvPath(data("zigzag.csv"), {});
  ASSERT_EQ(p.moves.size(), 3u);
  EXPECT_TRUE(near3(p.moves[0].from, Vec3(0, 0, 0)));
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(10, 0, 1)));
  EXPECT_EQ(p.moves[0].line, 5);
  EXPECT_TRUE(near3(p.moves[2].to, Vec3(20, 5, 3)));
  EXPECT_EQ(p.moves[2].kind, MoveKind::Line);
  EXPECT_DOUBLE_EQ(p.moves[0].feed, 0.0);  // the scenario's feed applies
}

TEST(Csv, ColumnsByHeaderName) {
  Program p = readCsvPath(data("swapped.csv"), {});
  ASSERT_EQ(p.moves.size(), 1u);
  EXPECT_TRUE(near3(p.moves[0].to, Vec3(2, 1, 0)));
}

TEST(Csv, ClosedInchAndSpline) {
  CsvOptions o;
  o.closed = true;
  o.mmPerUnit = 25.4;
  Program p = readCsvPath(data("square_open.csv"), o);
  ASSERT_EQ(p.moves.size(), 4u);
  EXPECT_TRUE(near3(p.moves[3].to, Vec3(0, 0, 0)));
  EXPECT_TRUE(near3(p.moves[1].to, Vec3(254, 254, 0)));
  CsvOptions s;
  s.spline = true;
  Program q = readCsvPath(data("square_open.csv"), s);
  ASSERT_EQ(q.moves.size(), 1u);
  ASSERT_EQ(q.moves[0].kind, MoveKind::Spline);
  const Spline& sp = q.splines[0];
  EXPECT_EQ(sp.degree, 3);
  EXPECT_TRUE(near3(splinePoint(sp, 0.0), Vec3(0, 0, 0)));
  EXPECT_TRUE(near3(splinePoint(sp, 1.0 / 3.0), Vec3(10, 0, 0)));  // equal chords: t = 1/3
  EXPECT_TRUE(near3(splinePoint(sp, 1.0), Vec3(0, 10, 0)));
}

TEST(Csv, Errors) {
  EXPECT_EQ(csvError("0,0\n1,abc\n"), "error: p.csv:2:3: bad number 'abc' in column y");
  EXPECT_EQ(csvError("x,y\n0,0\n1, \n"), "error: p.csv:3:4: empty cell in column y");
  EXPECT_EQ(csvError("0,0\n1,1,1\n"), "error: p.csv:2:5: this row has 3 cells, expected 2");
  EXPECT_EQ(csvError("x,q\n"), "error: p.csv:1:3: unknown column 'q' (expected x, y and optionally z)");
  EXPECT_EQ(csvError("x,x\n"), "error: p.csv:1:3: column 'x' appears twice");
  EXPECT_EQ(csvError("0\n"), "error: p.csv:1:1: a row needs 2 or 3 cells (x,y or x,y,z), this one has 1");
  EXPECT_EQ(csvError("0,0\n0,0\n"), "error: p.csv:2:1: this point repeats the previous one");
  EXPECT_EQ(csvError("# nothing\n0,0\n"), "error: p.csv:1:1: a CSV path needs at least 2 points, found 1");
  EXPECT_EQ(csvError("0,0\n1,1e999\n"), "error: p.csv:2:3: bad number '1e999' in column y");
}

}  // namespace
}  // namespace cl::gcode
