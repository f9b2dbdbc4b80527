// Thinning keeps every extreme a pixel column holds and bounds the point count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plots/thinning.h"

using cl::gui::thinMinMax;
using cl::gui::thinXY;
using cl::gui::thinXYOverdraw;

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
  // What was dropped is below the tolerance: every input point lies within 0.5 px
  // of a kept one. The kept points are a subsequence of the input, so input k
  // lies between kept j (the last kept at or before k) and kept j + 1.
  qsizetype j = 0;
  std::size_t dropped = 0;
  double worstPx = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (j + 1 < tx.size() && tx[j + 1] == x[k] && ty[j + 1] == y[k]) ++j;
    double d = std::hypot(x[k] - tx[j], y[k] - ty[j]) * ppu;
    if (j + 1 < tx.size()) d = std::min(d, std::hypot(x[k] - tx[j + 1], y[k] - ty[j + 1]) * ppu);
    worstPx = std::max(worstPx, d);
    if (d > 0) ++dropped;
    ASSERT_LE(d, 0.5 + 1e-12) << "input point " << k << " is " << d << " px from the thinned curve";
  }
  EXPECT_EQ(j, tx.size() - 1);  // every kept point was met in order
  EXPECT_EQ(dropped, n - static_cast<std::size_t>(tx.size()));
  // And it really dropped points: the worst lies midway between two kept points
  // 0.5 px apart.
  EXPECT_GT(worstPx, 0.2);
}

// A circle drawn 20 times over (a 20-turn run): one turn's worth of points is
// drawn, every input point lies in a pixel of the drawn curve, and a curve that
// never runs over itself loses nothing beyond thinXY.
TEST(ThinXYOverdraw, DrawsARepeatedCircleOnceAndASingleOneWhole) {
  const double ppu = 40, r = 10;
  auto circle = [&](double turns, std::size_t n, std::vector<double>& x, std::vector<double>& y) {
    x.resize(n);
    y.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * turns * static_cast<double>(k) / (n - 1);
      // A few hundredths of a pixel of noise per turn: the turns are not identical.
      x[k] = (r + 1e-4 * std::sin(7 * a)) * std::cos(a);
      y[k] = (r + 1e-4 * std::sin(7 * a)) * std::sin(a);
    }
  };
  std::vector<double> x, y;
  std::vector<unsigned> cells;
  QVector<double> tx, ty, sx, sy;
  circle(1, 1015, x, y);
  thinXYOverdraw(x.data(), y.data(), x.size(), ppu, 0.5, -11, 11, -11, 11, cells, tx, ty);
  thinXY(x.data(), y.data(), x.size(), ppu, ppu, 0.5, sx, sy);
  EXPECT_EQ(tx, sx);
  EXPECT_EQ(ty, sy);

  circle(20, 20300, x, y);
  thinXYOverdraw(x.data(), y.data(), x.size(), ppu, 0.5, -11, 11, -11, 11, cells, tx, ty);
  // One turn is 1015 points; steps at another phase of a later turn touch a few
  // new pixel cells, so about three turns' worth remain of twenty.
  EXPECT_LT(tx.size(), 20300 / 5);
  EXPECT_GT(tx.size(), 1000);
  // Every input point lies within a pixel cell's diagonal of a drawn segment.
  auto segDist = [](double px, double py, double ax, double ay, double bx, double by) {
    const double vx = bx - ax, vy = by - ay, l2 = vx * vx + vy * vy;
    const double t = l2 > 0 ? std::clamp(((px - ax) * vx + (py - ay) * vy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(px - ax - t * vx, py - ay - t * vy);
  };
  double worst = 0;
  for (std::size_t k = 0; k < x.size(); k += 7) {
    double best = 1e300;
    for (qsizetype i = 0; i + 1 < tx.size(); ++i)
      if (!std::isnan(tx[i]) && !std::isnan(tx[i + 1]))
        best = std::min(best, segDist(x[k], y[k], tx[i], ty[i], tx[i + 1], ty[i + 1]) * ppu);
    worst = std::max(worst, best);
  }
  EXPECT_LE(worst, std::sqrt(2.0)) << "px";
  // Outside the grid (a zoomed-in view) nothing is dropped for overdraw.
  thinXYOverdraw(x.data(), y.data(), x.size(), ppu, 0.5, 100, 110, 100, 110, cells, tx, ty);
  thinXY(x.data(), y.data(), x.size(), ppu, ppu, 0.5, sx, sy);
  EXPECT_EQ(tx.size(), sx.size());
}
