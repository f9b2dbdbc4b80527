// The cutting-test CSV reader: the shipped data and every kind of bad input.
#include <gtest/gtest.h>

#include "cutting/test_data.h"
#include "helpers.h"

using namespace cl::cutting;
using namespace cl::cutting::testing;

namespace {
const std::string kHeader = "test,diameter_mm,flutes,radial_depth_mm,axial_depth_mm,spindle_rpm,feed_mm_min,fx_n,fy_n\n";
std::string err(const std::string& text) {
  return errorOf([&] { parseTestsCsv(text, "t.csv"); });
}
}  // namespace

TEST(TestCsv, ShippedDataHasTheEighteenPublishedTests) {
  const TestSet& s = lee1998Tests();
  ASSERT_EQ(s.tests.size(), 18u);
  const CuttingTest& t37 = lee1998Test(37);
  EXPECT_EQ(t37.cond.diameterMm, 16);
  EXPECT_EQ(t37.cond.flutes, 2);
  EXPECT_EQ(t37.cond.radialDepthMm, 10);
  EXPECT_EQ(t37.cond.axialDepthMm, 12);
  EXPECT_EQ(t37.cond.spindleRpm, 900);
  EXPECT_EQ(t37.cond.feedMmMin, 120);
  EXPECT_EQ(t37.fxN, -254.4);
  EXPECT_EQ(t37.fyN, 1154);
  EXPECT_EQ(t37.cond.mode, MillingMode::Down);
  EXPECT_EQ(lee1998Test(1).line, 7);  // after 5 comment lines and the header
  EXPECT_EQ(s.tests.back().id, "74");
}

TEST(TestCsv, ColumnsInAnyOrderCommentsBlankLinesCrlfAndMilling) {
  TestSet s = parseTestsCsv(
      "# comment\r\n\r\nfy_n, fx_n ,test,milling,flutes,diameter_mm,radial_depth_mm,axial_depth_mm,spindle_rpm,"
      "feed_mm_min\r\n  # indented comment\r\n409.4,294.2,a,up,4,16,2,20,600,85\r\n",
      "t.csv");
  ASSERT_EQ(s.tests.size(), 1u);
  const CuttingTest& t = s.tests[0];
  EXPECT_EQ(t.id, "a");
  EXPECT_EQ(t.line, 5);
  EXPECT_EQ(t.fxN, 294.2);
  EXPECT_EQ(t.fyN, 409.4);
  EXPECT_EQ(t.cond.flutes, 4);
  EXPECT_EQ(t.cond.mode, MillingMode::Up);
}

TEST(TestCsv, ByteOrderMarkIsSkipped) {
  TestSet s = parseTestsCsv("\xEF\xBB\xBF" + kHeader + "1,16,2,2,20,600,85,294.2,409.4\n", "t.csv");
  ASSERT_EQ(s.tests.size(), 1u);
  EXPECT_EQ(s.tests[0].id, "1");
}

TEST(TestCsv, HeaderErrorsNameTheColumn) {
  EXPECT_EQ(err("test,diameter_mm,flutes,radial_depth_mm,axial_depth_mm,spindle_rpm,feed_mm_min,fx_n\n1,16,2,2,20,600,85,1\n"),
            "error: t.csv:1:1: missing column 'fy_n' in the header");
  EXPECT_EQ(err("test,diameter_mm,flutes,radial_depth_mm,axial_depth_mm,spindle_rpm,feed_mm_min,fx_n,fy_n,fz_n\n"),
            "error: t.csv:1:90: unknown column 'fz_n' (expected: test, diameter_mm, flutes, radial_depth_mm, "
            "axial_depth_mm, spindle_rpm, feed_mm_min, fx_n, fy_n, milling)");
  EXPECT_EQ(err("test,test\n"), "error: t.csv:1:6: duplicate column 'test'");
  EXPECT_EQ(err("# only a comment\n"),
            "error: t.csv: no header line (expected: test, diameter_mm, flutes, radial_depth_mm, axial_depth_mm, "
            "spindle_rpm, feed_mm_min, fx_n, fy_n, milling)");
  EXPECT_EQ(err("# c\n" + kHeader), "error: t.csv:2:1: no tests after the header");
}

TEST(TestCsv, CellErrorsPointAtTheCell) {
  EXPECT_EQ(err(kHeader + "1,16,2,2,20,600,85,abc,409.4\n"), "error: t.csv:2:20: fx_n: 'abc' is not a number");
  EXPECT_EQ(err(kHeader + "1,16,2,2,20,600,85,294.2, \n"), "error: t.csv:2:27: fy_n is empty");
  EXPECT_EQ(err(kHeader + "1,16,2,2,20,600,85,nan,1\n"), "error: t.csv:2:20: fx_n: 'nan' is not a number");
  EXPECT_EQ(err(kHeader + "1,16,2,-2,20,600,85,1,1\n"), "error: t.csv:2:8: radial_depth_mm = -2 must be > 0 mm");
  EXPECT_EQ(err(kHeader + "1,16,2,20,20,600,85,1,1\n"),
            "error: t.csv:2:8: radial_depth_mm = 20 is larger than the diameter 16");
  EXPECT_EQ(err(kHeader + "1,16,0,2,20,600,85,1,1\n"), "error: t.csv:2:6: flutes = 0 must be a whole number >= 1");
  EXPECT_EQ(err(kHeader + "1,16,2.5,2,20,600,85,1,1\n"), "error: t.csv:2:6: flutes = 2.5 must be a whole number >= 1");
  EXPECT_EQ(err(kHeader + "1,16,2,2,20,0,85,1,1\n"), "error: t.csv:2:13: spindle_rpm = 0 must be > 0 rpm");
  EXPECT_EQ(err(kHeader + "1,16,2,2,20,600,85,1\n"), "error: t.csv:2:21: row has 8 cells, the header has 9");
  EXPECT_EQ(err(kHeader + "1,16,2,2,20,600,85,1,1,7\n"), "error: t.csv:2:24: row has 10 cells, the header has 9");
  EXPECT_EQ(err(kHeader + "1,16,2,2,20,600,85,1,1\n1,16,2,2,20,600,85,1,1\n"),
            "error: t.csv:3:1: duplicate test '1' (first on line 2)");
  EXPECT_EQ(err(kHeader + ",16,2,2,20,600,85,1,1\n"), "error: t.csv:2:1: test is empty");
  std::string milling = "test,diameter_mm,flutes,radial_depth_mm,axial_depth_mm,spindle_rpm,feed_mm_min,fx_n,fy_n,milling\n";
  EXPECT_EQ(err(milling + "1,16,2,2,20,600,85,1,1,climb\n"), "error: t.csv:2:24: milling = 'climb' must be down or up");
}

TEST(TestCsv, MissingFile) {
  EXPECT_EQ(errorOf([] { loadTestsCsv("/nonexistent/x.csv"); }), "error: /nonexistent/x.csv: cannot open file");
}
