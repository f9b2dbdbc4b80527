#include "plots/thinning.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cl::gui {

void thinMinMax(const double* x, const double* y, std::size_t n, double x0, double x1, int columns,
                QVector<double>& outX, QVector<double>& outY) {
  outX.clear();
  outY.clear();
  if (n == 0) return;
  // First index with x >= x0 and first index with x > x1 (binary search: x ascending).
  const std::size_t lo = static_cast<std::size_t>(std::lower_bound(x, x + n, x0) - x);
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(x, x + n, x1) - x);
  const std::size_t first = lo > 0 ? lo - 1 : 0;
  const std::size_t last = hi < n ? hi : n - 1;  // inclusive
  columns = std::max(columns, 1);
  const std::size_t inRange = hi > lo ? hi - lo : 0;
  if (inRange <= 4 * static_cast<std::size_t>(columns) || !(x1 > x0)) {
    outX.reserve(static_cast<qsizetype>(last - first + 1));
    outY.reserve(static_cast<qsizetype>(last - first + 1));
    for (std::size_t k = first; k <= last; ++k) {
      outX.push_back(x[k]);
      outY.push_back(y[k]);
    }
    return;
  }
  outX.reserve(4 * columns + 2);
  outY.reserve(4 * columns + 2);
  auto put = [&](std::size_t k) {
    outX.push_back(x[k]);
    outY.push_back(y[k]);
  };
  if (first < lo) put(first);
  const double scale = columns / (x1 - x0);
  std::size_t k = lo;
  while (k < hi) {
    const long col = static_cast<long>(std::floor((x[k] - x0) * scale));
    std::size_t kFirst = k, kMin = k, kMax = k, kLast = k;
    for (++k; k < hi && static_cast<long>(std::floor((x[k] - x0) * scale)) == col; ++k) {
      if (y[k] < y[kMin]) kMin = k;
      if (y[k] > y[kMax]) kMax = k;
      kLast = k;
    }
    // The four candidates in time order, without repeats.
    std::size_t c[4] = {kFirst, std::min(kMin, kMax), std::max(kMin, kMax), kLast};
    std::size_t prev = static_cast<std::size_t>(-1);
    for (std::size_t i : c) {
      if (i != prev) put(i);
      prev = i;
    }
  }
  if (last >= hi) put(last);
}

void thinXY(const double* x, const double* y, std::size_t n, double pxPerUnitX, double pxPerUnitY, double tolPx,
            QVector<double>& outX, QVector<double>& outY) {
  outX.clear();
  outY.clear();
  if (n == 0) return;
  const double ax = std::fabs(pxPerUnitX), ay = std::fabs(pxPerUnitY);
  const double tol2 = tolPx * tolPx;
  outX.push_back(x[0]);
  outY.push_back(y[0]);
  std::size_t kept = 0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double dx = (x[k] - x[kept]) * ax, dy = (y[k] - y[kept]) * ay;
    if (dx * dx + dy * dy <= tol2) continue;
    outX.push_back(x[k]);
    outY.push_back(y[k]);
    kept = k;
  }
  if (n > 1) {
    outX.push_back(x[n - 1]);
    outY.push_back(y[n - 1]);
  }
}

void thinXYOverdraw(const double* x, const double* y, std::size_t n, double ppu, double tolPx, double x0,
                    double x1, double y0, double y1, std::vector<unsigned>& cells, QVector<double>& outX,
                    QVector<double>& outY) {
  outX.clear();
  outY.clear();
  if (n == 0) return;
  ppu = std::fabs(ppu);
  const double wd = std::ceil((x1 - x0) * ppu) + 2, hd = std::ceil((y1 - y0) * ppu) + 2;
  // A grid larger than a big screen (or no valid range) is not worth it.
  if (!(ppu > 0) || !(wd > 0) || !(hd > 0) || wd * hd > 16e6) return thinXY(x, y, n, ppu, ppu, tolPx, outX, outY);
  const long w = static_cast<long>(wd), h = static_cast<long>(hd);
  constexpr unsigned kFree = std::numeric_limits<unsigned>::max();
  cells.assign(static_cast<std::size_t>(w * h), kFree);
  // A step's own neighbours cover its first pixels: only what was covered at
  // least this many steps before counts as drawn already.
  constexpr unsigned kRecent = 6;
  auto cellOf = [&](double px, double py) -> long {
    const long cx = static_cast<long>(std::floor((px - x0) * ppu)) + 1, cy = static_cast<long>(std::floor((py - y0) * ppu)) + 1;
    return cx < 0 || cy < 0 || cx >= w || cy >= h ? -1 : cy * w + cx;
  };
  const double tol2 = tolPx * tolPx;
  outX.push_back(x[0]);
  outY.push_back(y[0]);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t last = 0;
  bool drawing = true;
  unsigned step = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const double dx = (x[k] - x[last]) * ppu, dy = (y[k] - y[last]) * ppu;
    const double d2 = dx * dx + dy * dy;
    if (d2 <= tol2 && k + 1 < n) continue;
    ++step;
    // The step's pixels, one sample per pixel of length: all covered long ago?
    const int m = std::max(1, static_cast<int>(std::ceil(std::sqrt(d2))));
    bool old = true;
    for (int i = 0; i <= m; ++i) {
      const double t = static_cast<double>(i) / m;
      const long c = cellOf(x[last] + t * (x[k] - x[last]), y[last] + t * (y[k] - y[last]));
      if (c < 0) {
        old = false;
        continue;
      }
      unsigned& s = cells[static_cast<std::size_t>(c)];
      if (s == kFree) {
        s = step;
        old = false;
      } else if (step - s < kRecent) {
        old = false;
      }
    }
    if (old) {
      if (drawing) {
        outX.push_back(nan);
        outY.push_back(nan);
        drawing = false;
      }
    } else {
      if (!drawing) {
        outX.push_back(x[last]);
        outY.push_back(y[last]);
        drawing = true;
      }
      outX.push_back(x[k]);
      outY.push_back(y[k]);
    }
    last = k;
  }
  // No trailing break.
  if (!outX.isEmpty() && std::isnan(outX.back())) {
    outX.removeLast();
    outY.removeLast();
  }
}

}  // namespace cl::gui
