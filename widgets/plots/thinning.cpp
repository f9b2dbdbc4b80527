#include "plots/thinning.h"

#include <algorithm>
#include <cmath>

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

}  // namespace cl::gui
