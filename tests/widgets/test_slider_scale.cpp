// Slider positions map onto parameter ranges both ways; log gains are centred on
// their value (x0.1 ... x10, Shift: x0.8 ... x1.25) and still reach 0.
#include <gtest/gtest.h>

#include "control/axis_controller.h"
#include "panels/slider_spin.h"
#include "sim/scenario.h"

using cl::gui::SliderScale;

namespace {
const cl::ParamDesc& pidParam(const char* key) {
  return *cl::findModel(cl::axisControllerDescs(), "pid")->find(key);
}
}  // namespace

TEST(SliderScale, LogGainIsCentredOnTheValueAndStillReachesZero) {
  const cl::ParamDesc& kp = pidParam("kp");
  ASSERT_TRUE(kp.logScale);
  const SliderScale s = SliderScale::forParam(kp, 5.0);
  EXPECT_TRUE(s.log);
  EXPECT_TRUE(s.zeroAtStart);
  EXPECT_EQ(s.fromPos(0), 0.0);  // a gain can still be switched off
  EXPECT_EQ(s.toPos(0.0), 0);
  // x0.1 ... x10 around 5, the value in the middle.
  EXPECT_DOUBLE_EQ(s.lo, 0.5);
  EXPECT_DOUBLE_EQ(s.hi, 50.0);
  EXPECT_NEAR(s.toPos(5.0), SliderScale::kSteps / 2, 1);
  EXPECT_DOUBLE_EQ(s.fromPos(SliderScale::kSteps), 50.0);
  EXPECT_NEAR(s.fromPos(1), 0.5, 0.005);
  double prev = -1;
  for (int p = 0; p <= SliderScale::kSteps; p += 7) {
    const double v = s.fromPos(p);
    EXPECT_GT(v, prev) << p;
    prev = v;
    EXPECT_NEAR(s.toPos(v), p, 1) << p;
  }
  EXPECT_NEAR(s.fromPos(s.toPos(5.0)), 5.0, 5.0 * 0.005);
  // One step is under 0.5 % (issue 17.13: the old 0 ... 10000 slider moved 13 %
  // per pixel on a 100 px slider; this one moves 100 x 0.46 % = 4.7 %).
  const int mid = s.toPos(5.0);
  EXPECT_LT(s.fromPos(mid + 1) / s.fromPos(mid) - 1, 0.005);
  EXPECT_LT(s.fromPos(mid + 10) / s.fromPos(mid) - 1, 0.05);
}

TEST(SliderScale, FineScaleForShiftIsNarrowAndKeepsItsDigits) {
  const cl::ParamDesc& kp = pidParam("kp");
  const SliderScale f = SliderScale::forParam(kp, 5.0, SliderScale::kFineSpan);
  EXPECT_DOUBLE_EQ(f.lo, 4.0);
  EXPECT_DOUBLE_EQ(f.hi, 6.25);
  const int mid = f.toPos(5.0);
  EXPECT_NEAR(mid, SliderScale::kSteps / 2, 1);
  // Ten steps move the gain by under 0.5 %, and each step still changes the
  // value (the rounding keeps as many digits as a step needs).
  EXPECT_LT(f.fromPos(mid + 10) / f.fromPos(mid) - 1, 0.005);
  for (int p = mid; p < mid + 10; ++p) EXPECT_LT(f.fromPos(p), f.fromPos(p + 1)) << p;
}

TEST(SliderScale, CentredRangeStopsAtTheBounds) {
  const cl::ParamDesc& kp = pidParam("kp");  // 0 ... 10000
  const SliderScale s = SliderScale::forParam(kp, 5000.0);
  EXPECT_DOUBLE_EQ(s.hi, kp.max);
  EXPECT_DOUBLE_EQ(s.lo, 500.0);
  EXPECT_DOUBLE_EQ(s.fromPos(SliderScale::kSteps), kp.max);
  // A gain at 0 centres on its default.
  const SliderScale z = SliderScale::forParam(kp, 0.0);
  EXPECT_DOUBLE_EQ(z.lo, kp.def / 10);
  EXPECT_DOUBLE_EQ(z.hi, kp.def * 10);
}

TEST(SliderScale, LinearRange) {
  const cl::ParamDesc& ff = pidParam("velocity_ff");  // 0 ... 2, linear
  const SliderScale s = SliderScale::forParam(ff, 1.0);
  EXPECT_FALSE(s.log);
  EXPECT_DOUBLE_EQ(s.fromPos(500), 1.0);
  EXPECT_EQ(s.toPos(0.5), 250);
  EXPECT_EQ(s.toPos(-3), 0);
  EXPECT_EQ(s.toPos(9), SliderScale::kSteps);
}
