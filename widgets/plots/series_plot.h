// Time-series plots: contour error (the real one and every compared estimate),
// tracking errors, control effort. One class draws any set of series against
// the sample time, thinned to min/max per pixel column of the visible range; the
// typed wrappers below decide which series a result gives.
#pragma once

#include <QColor>
#include <QString>

#include <vector>

#include "capture/overlay.h"
#include "plots/plot_widget.h"
#include "runner/run_types.h"

class QCPGraph;

namespace cl::gui {

struct Series {
  QString name;
  QColor color;
  std::vector<double> y;  // one value per sample, in the plot's unit
  Qt::PenStyle style = Qt::SolidLine;
  double width = 1.3;
  bool front = false;  // drawn above the other series (the real error above its estimates)
};

class SeriesPlot : public PlotWidget {
  Q_OBJECT
 public:
  SeriesPlot(const QString& title, QWidget* parent = nullptr);
  // x: sample times (ascending), shared by all series.
  void setSeries(std::vector<double> x, std::vector<Series> series, const QString& yLabel,
                 const QString& unit = QString());
  const std::vector<Series>& series() const { return series_; }
  void clear(const QString& message);

 protected:
  void rebuild(bool fit) override;
  QString readout(double x, double y) const override;

 private:
  std::vector<double> x_;
  std::vector<Series> series_;
  std::vector<QCPGraph*> graphs_;
  QString unit_;  // of the y values, for the readout
};

// One unit per quantity everywhere (plots, Results, 3-D colour bar, learning
// curve, status line): contour and tracking errors in µm, whatever their size.
inline constexpr double kMicronsPerMm = 1000.0;
inline const char* const kErrorUnit = "µm";

class ContourErrorPlot : public SeriesPlot {
  Q_OBJECT
 public:
  explicit ContourErrorPlot(QWidget* parent = nullptr) : SeriesPlot("Contour error", parent) {}
  // With an overlay (a capture shown with a scenario loaded): the measured real
  // error solid, the simulated one dashed in the same colour, and the residual
  // (the estimators' series only without it).
  void setResult(const RunOutputPtr& out, const OverlayPtr& overlay = nullptr);
};

class TrackingPlot : public SeriesPlot {
  Q_OBJECT
 public:
  explicit TrackingPlot(QWidget* parent = nullptr) : SeriesPlot("Tracking error", parent) {}
  // With an overlay: each axis measured solid, simulated dashed, same colour.
  void setResult(const RunOutputPtr& out, const OverlayPtr& overlay = nullptr);
};

class EffortPlot : public SeriesPlot {
  Q_OBJECT
 public:
  explicit EffortPlot(QWidget* parent = nullptr) : SeriesPlot("Control effort", parent) {}
  void setResult(const RunOutputPtr& out);
};

}  // namespace cl::gui
