// Thinning keeps every extreme a pixel column holds and bounds the point count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plots/thinning.h"

using cl::gui::thinMinMax;
using cl::gui::thinXY;

TEST(ThinMinMax, KeepsSpikesAndBoundsTheCount) {
  const std::size_t n = 200000;
  std::vector<double> x(n), y(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = static_cast<double>(k) * 1e-3;
    y[k] = std::sin(x[k]);
  }
  y[123457] = 5.0;   // a one-sample spike
  y[98765] = -7.0;
  QVector<double> tx, ty;
  const int columns = 800;
  thinMinMax(x.data(), y.data(), n, x.front(), x.back(), columns, tx, ty);
  EXPECT_LE(tx.size(), 4 * columns + 2);
  EXPECT_GT(tx.size(), columns);
  EXPECT_EQ(*std::max_element(ty.begin(), ty.end()), 5.0);
  EXPECT_EQ(*std::min_element(ty.begin(), ty.end()), -7.0);
  EXPECT_EQ(tx.front(), x.front());
  EXPECT_EQ(tx.back(), x.back());
  EXPECT_TRUE(std::is_sorted(tx.begin(), tx.end()));
}

TEST(ThinMinMax, ShortSeriesAreKeptWhole) {
  std::vector<double> x = {0, 1, 2, 3, 4}, y = {3, 1, 4, 1, 5};
  QVector<double> tx, ty;
  thinMinMax(x.data(), y.data(), x.size(), 0, 4, 100, tx, ty);
  EXPECT_EQ(tx, QVector<double>({0, 1, 2, 3, 4}));
  EXPECT_EQ(ty, QVector<double>({3, 1, 4, 1, 5}));
}

TEST(ThinMinMax, VisibleRangeGetsOneNeighbourEachSide) {
  std::vector<double> x(1000), y(1000);
  for (int k = 0; k < 1000; ++k) {
    x[k] = k;
    y[k] = k % 7;
  }
  QVector<double> tx, ty;
  thinMinMax(x.data(), y.data(), x.size(), 100.5, 200.5, 10, tx, ty);
  EXPECT_EQ(tx.front(), 100.0);  // the point just before the range
  EXPECT_EQ(tx.back(), 201.0);   // and just after it
  EXPECT_LE(tx.size(), 4 * 10 + 2);
  EXPECT_EQ(*std::max_element(ty.begin(), ty.end()), 6.0);
  EXPECT_EQ(*std::min_element(ty.begin(), ty.end()), 0.0);
}

TEST(ThinXY, DropsOnlyWhatIsBelowThePixelTolerance) {
  const std::size_t n = 100000;
  std::vector<double> x(n), y(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * static_cast<double>(k) / (n - 1);
    x[k] = 10 * std::cos(a);
    y[k] = 10 * std::sin(a);
  }
  QVector<double> tx, ty;
  const double ppu = 20;  // 20 px per mm: the circle is 1257 px around
  thinXY(x.data(), y.data(), n, ppu, ppu, 0.5, tx, ty);
  EXPECT_LT(tx.size(), 2600);
  EXPECT_GT(tx.size(), 1200);
  EXPECT_EQ(tx.front(), x.front());
  EXPECT_EQ(tx.back(), x.back());
  for (qsizetype i = 1; i + 1 < tx.size(); ++i)
    EXPECT_GT(std::hypot(tx[i] - tx[i - 1], ty[i] - ty[i - 1]) * ppu, 0.5);
}
