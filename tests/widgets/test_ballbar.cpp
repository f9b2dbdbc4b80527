// The polar plot's ring divisions (the figures themselves are tested in
// tests/core/analysis).
#include <gtest/gtest.h>

#include "plots/polar_plot.h"

using namespace cl::gui;

TEST(Ballbar, NiceDivisions) {
  EXPECT_DOUBLE_EQ(niceCeil(0.0013), 0.002);
  EXPECT_DOUBLE_EQ(niceCeil(0.004), 0.005);
  EXPECT_DOUBLE_EQ(niceCeil(0.006), 0.01);
  EXPECT_DOUBLE_EQ(niceCeil(2.0), 2.0);
}
