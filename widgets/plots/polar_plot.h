// Ballbar-style polar plot for circular paths: the radial deviation of the tool
// from the nominal circle against the angle, magnified on a ring scale (the bold
// ring is zero deviation, each further ring one division), with the ISO 230-4
// style figures beside it.
#pragma once

#include <optional>

#include "plots/ballbar.h"
#include "plots/plot_widget.h"
#include "runner/run_types.h"

class QCPAbstractItem;
class QCPCurve;

namespace cl::gui {

class PolarPlot : public PlotWidget {
  Q_OBJECT
 public:
  explicit PolarPlot(QWidget* parent = nullptr);
  void setResult(const RunOutputPtr& out);
  // The figures of the last result; nullopt when its path is not a circle.
  const std::optional<BallbarData>& data() const { return data_; }
  // Deviation per ring division, mm.
  double division() const { return division_; }

 protected:
  void rebuild(bool fit) override;
  bool needsSecondPass() override { return axisRectChanged(); }
  QString readout(double x, double y) const override;

 private:
  void buildGrid();

  RunOutputPtr out_;
  std::optional<BallbarData> data_;
  double division_ = 1e-3;
  std::vector<double> px_, py_;  // every sample in display coordinates
  QCPCurve* trace_ = nullptr;
  QCPCurve* zero_ = nullptr;
  std::vector<QCPCurve*> rings_;
  std::vector<QCPCurve*> spokes_;
  std::vector<QCPAbstractItem*> angleLabels_;
};

// The smallest 1, 2 or 5 times a power of ten that is >= v (v > 0).
double niceCeil(double v);

}  // namespace cl::gui
