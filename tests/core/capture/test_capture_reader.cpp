// The capture reader (core/capture/capture_reader.h): every format read exactly,
// units and time scaled, time stamps kept, bad input located.
#include <gtest/gtest.h>

#include "capture/capture_reader.h"

namespace cl::capture {
namespace {

CaptureSpec spec(Format f) {
  CaptureSpec s;
  s.file = "rec.txt";
  s.format = f;
  return s;
}

ColumnRef byName(const char* n) {
  ColumnRef r;
  r.given = true;
  r.name = n;
  return r;
}
ColumnRef byIndex(int i) {
  ColumnRef r;
  r.given = true;
  r.byIndex = true;
  r.index = i;
  return r;
}

std::string errorOf(std::string_view text, const CaptureSpec& s) {
  try {
    parseCapture(text, s);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

TEST(CaptureReader, CsvByNameAnyOrderExtraColumnsIgnoredUnitsScaled) {
  CaptureSpec s = spec(Format::Csv);
  s.columns[kT] = byName("time");
  s.columns[kX] = byName("X act");
  s.columns[kY] = byName("Y act");
  s.columns[kXr] = byName("X cmd");
  s.columns[kYr] = byName("Y cmd");
  s.lengthScale = 1e-3;  // um
  s.timeScale = 1e-3;    // ms
  const char* text =
      "note,Y act,time,X cmd,\"X cmd2\",Y cmd,X act\n"
      "hello,10,0,1000,7,2000,1500\n"
      "world,-20.5,1.01,1001,7,2002,1501\n"
      "x,+3e2,1.99,1002,7,2004,1502\n";
  CaptureData d = parseCapture(text, s);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d.naxes, 2);
  EXPECT_FALSE(d.hasU);
  EXPECT_DOUBLE_EQ(d.t[1], 1.01e-3);  // jitter kept, not resampled
  EXPECT_DOUBLE_EQ(d.t[2], 1.99e-3);
  EXPECT_DOUBLE_EQ(d.ref[0][0], 1.0);
  EXPECT_DOUBLE_EQ(d.ref[1][2], 2.004);
  EXPECT_DOUBLE_EQ(d.pos[0][1], 1.501);
  EXPECT_DOUBLE_EQ(d.pos[1][1], -0.0205);
  EXPECT_DOUBLE_EQ(d.pos[1][2], 0.3);
  EXPECT_EQ(d.line[2], 4);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(CaptureReader, TabSeparatedByIndexWithDriveInputAndInch) {
  CaptureSpec s = spec(Format::Csv);
  s.columns[kT] = byIndex(4);
  s.columns[kXr] = byIndex(0);
  s.columns[kYr] = byIndex(1);
  s.columns[kX] = byIndex(2);
  s.columns[kY] = byIndex(3);
  s.columns[kUx] = byIndex(5);
  s.columns[kUy] = byIndex(6);
  s.lengthScale = 25.4;
  CaptureData d = parseCapture("a\tb\tc\td\te\tf\tg\n1\t2\t3\t4\t0.5\t0.25\t-1\n1\t2\t3\t4\t0.6\t0.5\t-2\n", s);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_TRUE(d.hasU);
  EXPECT_DOUBLE_EQ(d.ref[1][0], 50.8);
  EXPECT_DOUBLE_EQ(d.pos[0][1], 76.2);
  EXPECT_DOUBLE_EQ(d.t[1], 0.6);
  EXPECT_DOUBLE_EQ(d.u[1][1], -2.0);  // drive units are not scaled
}

TEST(CaptureReader, HalsamplerWhitespaceSampleNumbers) {
  // halsampler -t: the first column is the sample number.
  CaptureSpec s = spec(Format::Halsampler);
  s.samplingTime = 0.001;
  s.columns[kT] = byIndex(0);
  s.columns[kXr] = byIndex(1);
  s.columns[kX] = byIndex(2);
  s.columns[kYr] = byIndex(3);
  s.columns[kY] = byIndex(4);
  const char* text =
      "0 1.000000 0.990000 2.000000 1.980000 \n"
      "1  1.100000\t1.090000 2.100000 2.080000\n"
      "2 1.200000 1.190000 2.200000 2.180000 7\n"
      "4 1.400000 1.390000 2.400000 2.380000\n";
  CaptureData d = parseCapture(text, s);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_DOUBLE_EQ(d.t[3], 0.004);
  EXPECT_DOUBLE_EQ(d.ref[0][1], 1.1);
  EXPECT_DOUBLE_EQ(d.pos[1][3], 2.38);
  // Sample 3 is missing: a gap warning at line 4.
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].loc.line, 4);
  EXPECT_NE(d.warnings[0].message.find("gap"), std::string::npos);
}

TEST(CaptureReader, HalsamplerWithoutTimeUsesSamplingTime) {
  CaptureSpec s = spec(Format::Halsampler);
  s.samplingTime = 0.0005;
  s.columns[kXr] = byIndex(0);
  s.columns[kX] = byIndex(1);
  s.columns[kYr] = byIndex(2);
  s.columns[kY] = byIndex(3);
  CaptureData d = parseCapture("1 1 2 2\n1 1 2 2\n1 1 2 2\n", s);
  EXPECT_DOUBLE_EQ(d.t[2], 0.001);
  EXPECT_DOUBLE_EQ(d.nominalT, 0.0005);
}

TEST(CaptureReader, HalscopeLogAsHalscopeWritesIt) {
  // scope_files.c write_log_file(): period line, ';' channel names, optional
  // position and scale lines, values printed with %.14f.
  CaptureSpec s = spec(Format::Halscope);
  s.columns[kXr] = byName("joint.0.motor-pos-cmd");
  s.columns[kX] = byName("joint.0.motor-pos-fb");
  s.columns[kYr] = byName("joint.1.motor-pos-cmd");
  s.columns[kY] = byName("joint.1.motor-pos-fb");
  const char* text =
      "# Sampling period is 1000000 ns\n"
      "joint.0.motor-pos-cmd;joint.0.motor-pos-fb;joint.1.motor-pos-cmd;joint.1.motor-pos-fb;spindle\n"
      "# Position: 0.500000;0.500000;0.500000;0.500000;0.500000\n"
      "# Scale: 0;0;0;0;0\n"
      "10.00000000000000;9.99000000000000;-5.00000000000000;-5.01000000000000;1.00000000000000\n"
      "10.06200000000000;10.05100000000000;-4.99000000000000;-5.00000000000000;1.00000000000000\n"
      "10.12400000000000;10.11300000000000;-4.98000000000000;-4.99000000000000;0.00000000000000\n";
  CaptureData d = parseCapture(text, s);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_DOUBLE_EQ(d.nominalT, 0.001);
  EXPECT_DOUBLE_EQ(d.t[2], 0.002);
  EXPECT_DOUBLE_EQ(d.ref[0][1], 10.062);
  EXPECT_DOUBLE_EQ(d.pos[1][0], -5.01);
  EXPECT_EQ(d.line[0], 5);
  EXPECT_EQ(errorOf("# Sampling period is x ns\na;b\n", s),
            "error: rec.txt:1:1: a halscope log starts with '# Sampling period is N ns'");
}

TEST(CaptureReader, TraceCsvPlanarRunHasTwoAxes) {
  CaptureSpec s = spec(Format::Trace);
  const char* text =
      "t,xr,yr,zr,x,y,z,ex,ey,ez,ux,uy,uz,eps_real,eps_real_signed,eps_tangent\n"
      "0,1,2,0,1,2,0,0,0,0,0.5,0.25,0,0,0,0\n"
      "0.001,1.1,2,0,1.05,2,0,0.05,0,0,0.6,0.3,0,0,0,0\n";
  CaptureData d = parseCapture(text, s);
  EXPECT_EQ(d.naxes, 2);
  EXPECT_TRUE(d.hasU);
  EXPECT_DOUBLE_EQ(d.u[1][1], 0.3);
  EXPECT_DOUBLE_EQ(d.pos[0][1], 1.05);
}

TEST(CaptureReader, DuplicateStampIsAWarningWithItsLine) {
  CaptureSpec s = spec(Format::Csv);
  CaptureData d = parseCapture("t,xr,yr,x,y\n0,0,0,0,0\n0.001,1,0,1,0\n0.001,1,0,1,0\n0.002,2,0,2,0\n", s);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].loc.line, 4);
  EXPECT_NE(d.warnings[0].message.find("duplicate"), std::string::npos);
}

TEST(CaptureReader, BadInputIsLocated) {
  CaptureSpec s = spec(Format::Csv);
  EXPECT_EQ(errorOf("t,xr,yr,x,y\n0,0,0,0,0\n0.001,1,nan,1,0\n", s),
            "error: rec.txt:3:9: column yr: value is not finite (NaN or inf)");
  EXPECT_EQ(errorOf("t,xr,yr,x,y\n0,0,0,0,0\n0.001,1,0,inf,0\n", s),
            "error: rec.txt:3:11: column x: value is not finite (NaN or inf)");
  EXPECT_EQ(errorOf("t,xr,yr,x,y\n0,0,0,0,0\n0.002,1,0,1,0\n0.001,1,0,1,0\n", s),
            "error: rec.txt:4:1: time goes backwards (0.001 s after 0.002 s); the rows must be in time order");
  EXPECT_EQ(errorOf("t,xr,yr,x,y\n0,0,0,0,0\n0.001,1,0,1\n", s),
            "error: rec.txt:3:12: row has 4 columns, the capture needs 5");
  EXPECT_EQ(errorOf("t,xr,yr,x,y\n0,0,zero,0,0\n", s), "error: rec.txt:2:5: column yr: not a number");
  EXPECT_EQ(errorOf("t,x,y\n0,0,0\n", s),
            "error: rec.txt:1:1: no commanded position columns (xr, yr): the contour error needs the commanded path");
  EXPECT_EQ(errorOf("t,xr,yr,zr,x,y\n0,0,0,0,0,0\n", s),
            "error: rec.txt:1:1: mismatched axes: commanded z is given but actual z is not (every axis needs both)");
}

TEST(CaptureReader, NamedColumnMissingFromHeaderPointsAtTheCaptureFile) {
  CaptureSpec s = spec(Format::Csv);
  s.columns[kXr] = byName("xr");
  s.columns[kYr] = byName("yr");
  s.columns[kX] = byName("x");
  s.columns[kY] = byName("Y");
  s.columns[kY].loc = SourceLoc{"cap.json", 7, 12};
  s.columns[kT] = byName("t");
  EXPECT_EQ(errorOf("t,xr,yr,x,y\n0,0,0,0,0\n", s),
            "error: cap.json:7:12: column y: no column named 'Y' in the header of rec.txt");
}

}  // namespace
}  // namespace cl::capture
