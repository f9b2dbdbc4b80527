// A plot of parametric curves for the Tuning dock: Bode magnitude and phase
// against frequency (log x), the Nyquist diagram of L with the -1 point and the
// unit circle (equal scales, fitted to the region around -1 where the margins are
// read), and the optimiser's objective against the evaluation. QCustomPlot stays
// behind PlotWidget; this header names none of its types.
#pragma once

#include <QColor>
#include <QString>

#include <vector>

#include "plots/plot_widget.h"

class QCPCurve;

namespace cl::gui {

struct Curve {
  QString name;  // legend entry; empty: not in the legend
  QColor color;
  std::vector<double> x, y;
  Qt::PenStyle style = Qt::SolidLine;
  double width = 1.5;
  bool marker = false;  // points as crosses instead of a line (the -1 point)
};

class CurvePlot : public PlotWidget {
  Q_OBJECT
 public:
  enum class Kind { Linear, LogX, Nyquist };
  // `legendColumns`: entries per row of the legend above the plot (the dock is
  // narrow); 0: no legend.
  CurvePlot(const QString& title, Kind kind, const QString& xLabel, const QString& yLabel, int legendColumns = 3,
            QWidget* parent = nullptr);

  // `xUnit` / `yUnit` name the units in the crosshair readout.
  void setCurves(std::vector<Curve> curves, const QString& xUnit = QString(), const QString& yUnit = QString());
  // Appends one point to curve `index` (the live objective plot).
  void appendPoint(std::size_t index, double x, double y);
  void clear(const QString& message);
  const std::vector<Curve>& curves() const { return curves_; }
  Kind kind() const { return kind_; }
  void setAxisLabels(const QString& xLabel, const QString& yLabel);
  QString xLabel() const;
  QString yLabel() const;

 protected:
  void rebuild(bool fit) override;
  bool needsSecondPass() override;
  QString readout(double x, double y) const override;

 private:
  Kind kind_;
  std::vector<Curve> curves_;
  std::vector<QCPCurve*> items_;
  QString xUnit_, yUnit_;
};

// For a plot in the Tuning dock, which shares the right-hand side with Results: a
// smaller drawing area than PlotWidget's 240 x 180 and fewer x ticks, so their
// labels do not run into each other at 200 px.
void fitNarrowDock(PlotWidget* plot);

}  // namespace cl::gui
