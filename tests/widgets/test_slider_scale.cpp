// Slider positions map onto parameter ranges both ways; log gains reach 0.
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

TEST(SliderScale, LogGainStartsAtZeroAndEndsAtTheMaximum) {
  const cl::ParamDesc& kp = pidParam("kp");
  ASSERT_TRUE(kp.logScale);
  const SliderScale s = SliderScale::forParam(kp, 5.0);
  EXPECT_TRUE(s.log);
  EXPECT_TRUE(s.zeroAtStart);
  EXPECT_EQ(s.fromPos(0), 0.0);
  EXPECT_EQ(s.toPos(0.0), 0);
  EXPECT_DOUBLE_EQ(s.fromPos(SliderScale::kSteps), kp.max);
  double prev = -1;
  for (int p = 0; p <= SliderScale::kSteps; p += 7) {
    const double v = s.fromPos(p);
    EXPECT_GT(v, prev) << p;
    prev = v;
    EXPECT_NEAR(s.toPos(v), p, 1) << p;
  }
  EXPECT_NEAR(s.fromPos(s.toPos(5.0)), 5.0, 5.0 * 0.01);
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
