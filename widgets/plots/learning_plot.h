// The learning curve over passes (seed 000 Tables 2-3): peak and ISE of the real
// contour error after each pass over the path, for controllers that carry what
// they learned from pass to pass.
#pragma once

#include "plots/plot_widget.h"
#include "runner/run_types.h"

class QCPGraph;

namespace cl::gui {

class LearningPlot : public PlotWidget {
  Q_OBJECT
 public:
  explicit LearningPlot(QWidget* parent = nullptr);
  void setResult(const RunOutputPtr& out);

 protected:
  void rebuild(bool fit) override;
  QString readout(double x, double y) const override;

 private:
  std::vector<PassMetrics> passes_;
  QCPGraph* peak_ = nullptr;
  QCPGraph* ise_ = nullptr;
  double scale_ = 1000.0;
  QString unit_ = "µm";
};

}  // namespace cl::gui
