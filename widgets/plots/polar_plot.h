// Ballbar-style polar plot for circular paths: the radial deviation of the tool
// against the angle, magnified on a ring scale (the bold ring is zero deviation,
// each further ring one division), with the ISO 230-4 style figures beside it.
//
// A circular_test scenario (both directions in one run) shows each direction in its
// own colour, dr about the least-squares circle of both, the figures of each
// direction, G(b) and H, and beside the plot the ranked diagnosis of the core's
// analysis (core/ballbar) with its poor-fit notice. Any other circle or full arc
// shows one direction about the nominal circle.
#pragma once

#include <optional>

#include "ballbar/circular_test.h"
#include "capture/overlay.h"
#include "plots/ballbar.h"
#include "plots/plot_widget.h"
#include "runner/run_types.h"

class QCPAbstractItem;
class QCPCurve;
class QLabel;
class QTableWidget;

namespace cl::gui {

class PolarPlot : public PlotWidget {
  Q_OBJECT
 public:
  explicit PolarPlot(QWidget* parent = nullptr);
  // With an overlay (a capture shown with a scenario loaded) the simulated run's
  // radial deviation is drawn dashed in the colour of the measured one, about
  // the same circle and on the same scale; the figures stay the measured ones.
  void setResult(const RunOutputPtr& out, const OverlayPtr& overlay = nullptr);
  // For tests: the simulated curves with data.
  int simulatedCurves() const;
  // The figures of the last result (the first direction of a circular test);
  // nullopt when its path is not a circle.
  const std::optional<BallbarData>& data() const { return data_; }
  // The two-direction analysis of a circular_test result (null otherwise).
  const analysis::CircularTestResult* circularTest() const { return test_ ? &*test_ : nullptr; }
  const std::optional<analysis::CircularTestResult>& circularTestResult() const { return test_; }
  // Deviation per ring division, mm.
  double division() const { return division_; }
  // For tests: the direction curves with data, the figures box, the diagnosis table
  // and the poor-fit notice (empty when the fit is good).
  int directionCurves() const;
  QString figuresText() const { return figures_; }
  const QTableWidget* diagnosisTable() const { return table_; }
  QString poorFitNotice() const;
  // For tests: whether any two texts drawn on the plot (angle labels, ring labels,
  // the figures box) overlap at the current size, and whether one leaves the plot.
  bool labelsOverlap() const;
  bool labelsClipped() const;
  // Whether the figures are shown beside the plot.
  bool figuresInSidePanel() const;

 protected:
  void rebuild(bool fit) override;
  bool needsSecondPass() override { return axisRectChanged(); }
  QString readout(double x, double y) const override;

 private:
  void buildGrid();
  void fillDiagnosis();

  RunOutputPtr out_;
  std::optional<BallbarData> data_;
  std::optional<analysis::CircularTestResult> test_;
  QString error_;  // why a circular_test result cannot be analysed
  QString figures_;
  double division_ = 1e-3;
  std::vector<double> px_[2], py_[2];  // every sample in display coordinates, per direction
  std::vector<double> spx_[2], spy_[2];  // the simulated overlay, likewise (empty: none)
  QCPCurve* trace_[2] = {nullptr, nullptr};
  QCPCurve* simTrace_[2] = {nullptr, nullptr};
  QCPCurve* zero_ = nullptr;
  std::vector<QCPCurve*> rings_;
  std::vector<QCPCurve*> spokes_;
  std::vector<QCPAbstractItem*> angleLabels_;
  QWidget* side_ = nullptr;
  QLabel* notice_ = nullptr;
  QLabel* head_ = nullptr;
  QLabel* figuresLabel_ = nullptr;  // the figures, above a test's diagnosis table
  QTableWidget* table_ = nullptr;
};

// The smallest 1, 2 or 5 times a power of ten that is >= v (v > 0).
double niceCeil(double v);

}  // namespace cl::gui
