// From moves to the Curve the simulation follows (through core/geometry), and
// the scenario path types "gcode", "dxf" and "csv" with their key errors.
#include <cmath>
#include <numbers>
#include <set>
#include <string_view>

#include "gcode/path_build.h"
#include "gcode/path_import.h"
#include "gcode_test_util.h"

namespace cl::gcode {
namespace {

using testing::run;
constexpr double kPi = std::numbers::pi;

const std::vector<geo::SegmentInfo>& segs(const geo::Curve& c) {
  static const std::vector<geo::SegmentInfo> none;
  const auto* s = c.segments();
  return s ? *s : none;
}

std::string dataDir() { return std::string(CONTOURLAB_SOURCE_DIR) + "/tests/data"; }

const char* kTwoChains = "G0 X0 Y0 Z5\nG1 Z0 F600\nG1 X10\nG0 Z5\nG0 X20\nG1 Z0\nG1 X40\nG0 Z5\n";

TEST(BuildPath, RapidsAndChains) {
  Program p = run(kTwoChains);
  ASSERT_EQ(p.moves.size(), 8u);
  BuildOptions o;
  auto all = buildPath(p, o);
  EXPECT_NEAR(all->length(), 55.0, 1e-9);  // from the first feed move to the last
  const auto& info = segs(*all);
  ASSERT_EQ(info.size(), 6u);
  using K = geo::SegmentInfo::Kind;
  std::vector<K> kinds;
  for (const auto& s : info) kinds.push_back(s.kind);
  EXPECT_EQ(kinds, (std::vector<K>{K::Feed, K::Feed, K::Rapid, K::Rapid, K::Feed, K::Feed}));
  EXPECT_DOUBLE_EQ(info[0].feed_mm_s, 10.0);
  EXPECT_DOUBLE_EQ(info[2].feed_mm_s, 100.0);  // rapids at rapid_mm_s
  EXPECT_EQ(info[0].sourceLine, 2);
  EXPECT_EQ(info[5].sourceLine, 7);

  o.chain = BuildOptions::Chain::First;
  EXPECT_NEAR(buildPath(p, o)->length(), 15.0, 1e-9);
  o.chain = BuildOptions::Chain::Longest;
  auto longest = buildPath(p, o);
  EXPECT_NEAR(longest->length(), 25.0, 1e-9);
  ASSERT_FALSE(segs(*longest).empty());
  EXPECT_EQ(segs(*longest).front().sourceLine, 6);
  o.chain = BuildOptions::Chain::All;
  o.rapids = BuildOptions::Rapids::Simulate;
  EXPECT_NEAR(buildPath(p, o)->length(), 65.0, 1e-9);
  o.rapids = BuildOptions::Rapids::Skip;
  o.programFeed = false;
  auto scenarioFeed = buildPath(p, o);
  ASSERT_FALSE(segs(*scenarioFeed).empty());
  EXPECT_DOUBLE_EQ(segs(*scenarioFeed).front().feed_mm_s, 0.0);
}

TEST(BuildPath, ArcsHelicesAndSplinesKeepTheirLength) {
  Program p = run("G0 X10 Y0\nF600\nG2 I-10 J0 P2\nG3 X10 Y0 Z-5 I-10\nG5.1 X20 Y0 I5 J5\n");
  auto c = buildPath(p, {});
  double helix = std::hypot(2 * kPi * 10, 5.0);
  // G5.1 from (10,0) via (15,5) to (20,0): a parabola arc; its length by quadrature.
  double a = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    double t = (i + 0.5) / n;
    a += std::hypot(10.0, 10.0 * (1 - 2 * t)) / n;  // |B'(t)| for this quadratic
  }
  EXPECT_NEAR(c->length(), 40 * kPi + helix + a, 1e-6);
  EXPECT_NEAR(c->end().x(), 20.0, 1e-9);
}

TEST(BuildPath, NothingToFollow) {
  Program p = run("G0 X1\n");
  BuildOptions o;
  o.fileForErrors = "p.ngc";
  try {
    buildPath(p, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: p.ngc:1:1: the program has no feed moves to follow");
  }
}

class ImportTest : public ::testing::Test {
 protected:
  std::unique_ptr<geo::Curve> import(const std::string& pathJson) {
    doc = JsonDoc::parse("{\"path\": " + pathJson + "}", "scenario.json");
    JsonNode path = doc->root().at("path");
    warnings.clear();
    return io::importPath(path, path.at("type").string(), dataDir(),
                          [&](const std::string& w) { warnings.push_back(w); });
  }
  std::string error(const std::string& pathJson) {
    try {
      import(pathJson);
    } catch (const InputError& e) {
      std::string s = e.formatted();
      auto at = s.find(dataDir());
      if (at != std::string::npos) s.replace(at, dataDir().size(), "DATA");
      return s;
    }
    return "";
  }
  std::shared_ptr<JsonDoc> doc;
  std::vector<std::string> warnings;
};

TEST_F(ImportTest, GcodeFileAndText) {
  auto c = import(R"({"type": "gcode", "file": "gcode/two_chains.ngc", "chain": "longest"})");
  EXPECT_NEAR(c->length(), 25.0, 1e-9);
  auto t = import(R"({"type": "gcode", "text": "G1 X3 F60\nG41 G1 Y4\n", "rapids": "simulate"})");
  EXPECT_NEAR(t->length(), 7.0, 1e-9);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("warning: scenario.json (path.text):2:1: G41:", 0), 0u) << warnings[0];
}

TEST_F(ImportTest, GcodeErrors) {
  EXPECT_EQ(error(R"({"type": "gcode", "text": "G1 X1 F60\nG2 X5\n"})"),
            "error: scenario.json (path.text):2:1: G2 needs a centre (I, J, K) or a radius (R)");
  EXPECT_EQ(error(R"({"type": "gcode", "file": "gcode/none.ngc"})"),
            "error: scenario.json:1:36: cannot open 'gcode/none.ngc' (looked for DATA/gcode/none.ngc)");
  EXPECT_EQ(error(R"({"type": "gcode", "file": "a", "text": "b"})"),
            "error: scenario.json:1:41: give either file or text, not both");
  EXPECT_EQ(error(R"({"type": "gcode"})"), "error: scenario.json:1:10: a gcode path needs file or text");
  EXPECT_EQ(error(R"({"type": "gcode", "text": "G1 X1 F1", "rapid": "skip"})"),
            "error: scenario.json:1:48: unknown key 'rapid' in path (allowed: type file text rapids chain feed "
            "rapid_mm_s units block_delete max_loop_iterations)");
  EXPECT_EQ(error(R"({"type": "gcode", "text": "G1 X1 F1", "chain": "best"})"),
            "error: scenario.json:1:57: path.chain = \"best\" is not one of all, first or longest");
  EXPECT_EQ(error(R"({"type": "gcode", "text": "G0 X1"})"),
            "error: scenario.json (path.text):1:1: the program has no feed moves to follow");
}

TEST_F(ImportTest, DxfAndCsv) {
  auto sq = import(R"({"type": "dxf", "file": "dxf/square.dxf", "layer": "CUT"})");
  EXPECT_NEAR(sq->length(), 40.0, 1e-9);
  EXPECT_TRUE(sq->closed(1e-9));
  auto slot = import(R"({"type": "dxf", "file": "dxf/slot_inch.dxf"})");
  EXPECT_NEAR(slot->length(), (4 + kPi) * 25.4, 1e-6);
  EXPECT_EQ(error(R"({"type": "dxf", "file": "dxf/square.dxf", "layer": "NOPE"})"),
            "error: scenario.json:1:61: no LINE, ARC, CIRCLE, ELLIPSE, POLYLINE or SPLINE on layer 'NOPE' "
            "(layers that have them: CUT, NOTES)");
  EXPECT_EQ(error(R"({"type": "dxf", "file": "dxf/truncated.dxf"})"),
            "error: DATA/dxf/truncated.dxf:32:1: truncated DXF: the file ends without '0 / EOF'");
  auto zig = import(R"({"type": "csv", "file": "csv/zigzag.csv"})");
  EXPECT_NEAR(zig->length(), std::sqrt(101.0) + std::sqrt(26.0) + std::sqrt(101.0), 1e-9);
  auto sp = import(R"({"type": "csv", "file": "csv/square_open.csv", "as": "spline"})");
  EXPECT_EQ(segs(*sp).size(), 1u);
  EXPECT_NEAR((sp->end() - Vec3(0, 10, 0)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace cl::gcode

namespace cl::io {
namespace {

// The one importer table (issue 11): every extension belongs to exactly one
// format, lookups ignore case and folders, and the dialog filter lists them all
// (.cnc and .txt were accepted but missing from the dialogs).
TEST(PathFormats, OneTableGivesTypesAndDialogFilters) {
  std::set<std::string_view> seen;
  for (const PathFormat& f : pathFormats())
    for (std::string_view e : f.extensions) {
      EXPECT_TRUE(seen.insert(e).second) << e;
      EXPECT_EQ(pathTypeForFile("dir/part." + std::string(e)), f.type);
    }
  EXPECT_EQ(pathTypeForFile("A/B.CNC"), "gcode");
  EXPECT_EQ(pathTypeForFile("points.TXT"), "csv");
  EXPECT_EQ(pathTypeForFile("drawing.dxf"), "dxf");
  EXPECT_EQ(pathTypeForFile("noext"), "");
  EXPECT_EQ(pathTypeForFile("dir.ngc/file"), "");
  EXPECT_EQ(pathTypeForFile("scenario.json"), "");
  EXPECT_EQ(pathFileFilter(),
            "Path files (*.ngc *.nc *.gcode *.tap *.cnc *.dxf *.csv *.txt);;G-code (*.ngc *.nc *.gcode *.tap *.cnc);;"
            "DXF drawing (*.dxf);;CSV points (*.csv *.txt);;All files (*)");
  EXPECT_EQ(pathFileFilter("csv"), "CSV points (*.csv *.txt);;All files (*)");
}

}  // namespace
}  // namespace cl::io
