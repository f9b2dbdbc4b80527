// Thinning very long traces before they go to the plot: a plot cannot show more
// than a few points per pixel, and QCustomPlot's cost grows with the points it is
// handed. Both functions keep every visible extreme, so spikes never disappear.
#pragma once

#include <QVector>

#include <cstddef>
#include <vector>

namespace cl::gui {

// Time series (x ascending): per pixel column of [x0, x1] keeps the first, the
// minimum, the maximum and the last point in their original order, plus one point
// on each side outside the range so lines run to the plot edges. With fewer points
// than 4 * columns in range, every point in range is kept.
void thinMinMax(const double* x, const double* y, std::size_t n, double x0, double x1, int columns,
                QVector<double>& outX, QVector<double>& outY);

// A curve in the plane (any order): keeps a point once it is more than `tolPx`
// pixels from the last kept one, given the pixel sizes of one unit in x and y.
// The first and last points are always kept; what is dropped lies within tolPx of
// a kept point, i.e. below what the screen resolves.
void thinXY(const double* x, const double* y, std::size_t n, double pxPerUnitX, double pxPerUnitY, double tolPx,
            QVector<double>& outX, QVector<double>& outY);

// A curve that runs over itself (a circle of 20 turns, a pocket's passes): as
// thinXY, and a step whose every pixel an earlier part of the curve (at least a
// few steps back) already covered is not drawn again; the curve breaks there (a
// NaN pair) and starts again where it leaves the covered pixels. Pixels are cells
// of 1 / pxPerUnit on a grid over [x0, x1] x [y0, y1] (the visible range); outside
// it nothing is dropped for overdraw. `cells` is a buffer kept by the caller
// between calls (no allocation per call once it is large enough).
void thinXYOverdraw(const double* x, const double* y, std::size_t n, double pxPerUnit, double tolPx, double x0,
                    double x1, double y0, double y1, std::vector<unsigned>& cells, QVector<double>& outX,
                    QVector<double>& outY);

}  // namespace cl::gui
