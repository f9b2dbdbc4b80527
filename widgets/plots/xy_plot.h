// The XY plot: the reference path and the actual tool path with the contour
// error magnified M times around the reference, along the error vector: each
// sample is drawn at nearest + M (actual - nearest), so the reference stays true
// to scale and only the error grows. Equal scales on x and y. Also the knot
// points on demand, and the control points of a path being drawn.
#pragma once

#include <QPointF>

#include <vector>

#include "plots/plot_widget.h"
#include "runner/run_types.h"

class QCPCurve;

namespace cl::gui {

// actual drawn magnified: out = nearest + m (actual - nearest), per sample.
void magnify(const double* actual, const double* nearest, std::size_t n, double m, std::vector<double>& out);

class XyPlot : public PlotWidget {
  Q_OBJECT
 public:
  explicit XyPlot(QWidget* parent = nullptr);

  void setResult(const RunOutputPtr& out);
  // A simulated run drawn dashed over a measured result (a capture, widgets/
  // capture/overlay.h), magnified the same way about its own nearest points;
  // null removes it.
  void setSimulatedOverlay(const RunOutputPtr& simulated);
  bool hasSimulatedOverlay() const { return sim_ != nullptr; }
  void setMagnification(double m);
  double magnification() const { return m_; }
  void setShowKnots(bool on);
  // Control points of the path being drawn (empty: none) and the selected one (-1: none).
  void setDrawing(const std::vector<QPointF>& points, int selected);
  // In draw mode the left button adds and drags points instead of panning.
  void setDrawMode(bool on);
  bool drawMode() const { return drawMode_; }
  // Screen pixels per mm at the current zoom (hit tests of the drawing tool).
  double pixelsPerMm() const;
  QPointF coordAt(const QPointF& pixel) const;

 signals:
  void pressed(QPointF mm, Qt::MouseButton button, Qt::KeyboardModifiers mods);
  void dragged(QPointF mm, Qt::MouseButtons buttons);
  void released(QPointF mm);

 protected:
  void rebuild(bool fit) override;
  bool needsSecondPass() override;
  QString readout(double x, double y) const override;
  void setScreenHelpersVisible(bool on) override;

 private:
  void updateMagnified();
  void updateNames();

  RunOutputPtr out_;
  RunOutputPtr sim_;                       // the simulated overlay (null: none)
  std::vector<double> simMagX_, simMagY_;  // its samples, magnified
  QCPCurve* simAct_ = nullptr;
  double m_ = 1.0;
  bool knots_ = false;
  bool drawMode_ = false;
  std::vector<double> magX_, magY_;  // every sample, magnified
  std::vector<double> refX_, refY_;  // the reference polyline, once per result
  // What the curves were last thinned for: a replot at the same scale of the same
  // data (the second layout pass, a crosshair, a draw click) does not thin again.
  double thinnedPpu_ = 0;
  double thinnedRange_[4] = {0, 0, 0, 0};
  std::vector<unsigned> cells_;  // thinXYOverdraw's pixel grid, reused
  bool thinnedKnots_ = false;
  bool dataChanged_ = true;
  std::vector<QPointF> drawPts_;
  int selected_ = -1;
  QCPCurve* ref_ = nullptr;
  QCPCurve* act_ = nullptr;
  QCPCurve* knotCurve_ = nullptr;
  QCPCurve* drawCurve_ = nullptr;
  QCPCurve* selCurve_ = nullptr;
};

}  // namespace cl::gui
