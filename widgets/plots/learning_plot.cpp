#include "plots/learning_plot.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "plots/series_plot.h"
#include "util/number_format.h"

namespace cl::gui {

LearningPlot::LearningPlot(QWidget* parent) : PlotWidget("Learning curve", parent) {
  styleAxes("pass", "peak contour error [µm]");
  legendOnTop(2);
  plot_->yAxis2->setVisible(true);
  plot_->yAxis2->setLabel("ISE [mm²]");
  plot_->yAxis2->setLabelFont(plot_->yAxis->labelFont());
  plot_->yAxis2->setTickLabelFont(plot_->yAxis->tickLabelFont());
  peak_ = plot_->addGraph(plot_->xAxis, plot_->yAxis);
  peak_->setName("peak |ε|");
  peak_->setPen(QPen(QColor(0, 114, 178), 1.8));
  peak_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 6));
  ise_ = plot_->addGraph(plot_->xAxis, plot_->yAxis2);
  ise_->setName("ISE = Σ ε²");
  ise_->setPen(QPen(QColor(213, 94, 0), 1.8, Qt::DashLine));
  ise_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond, 7));
  QSharedPointer<QCPAxisTickerFixed> ticker(new QCPAxisTickerFixed);
  ticker->setTickStep(1.0);
  ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
  plot_->xAxis->setTicker(ticker);
  setMessage("no result yet");
}

void LearningPlot::setResult(const RunOutputPtr& out) {
  passes_ = out ? out->result.metrics.iterations : std::vector<PassMetrics>{};
  hideCrosshair();
  scale_ = kMicronsPerMm;
  unit_ = kErrorUnit;
  plot_->yAxis->setLabel("peak contour error [" + unit_ + "]");
  if (!out) setMessage("no result yet");
  else if (passes_.size() < 2) setMessage("One pass only: set Passes above 1 (Control dock) to see learning");
  else setMessage(QString());
  fitView();
}

void LearningPlot::rebuild(bool fit) {
  QVector<double> k, pk, is;
  for (const PassMetrics& p : passes_) {
    k.push_back(p.pass);
    pk.push_back(p.contour.peak * scale_);
    is.push_back(p.contour.ise);
  }
  peak_->setData(k, pk, true);
  ise_->setData(k, is, true);
  if (!fit || passes_.empty()) return;
  const double n = static_cast<double>(passes_.size());
  plot_->xAxis->setRange(0.5, n + 0.5);
  auto range = [](const QVector<double>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    const double pad = *hi > *lo ? 0.1 * (*hi - *lo) : std::max(std::fabs(*hi) * 0.1, 1e-9);
    return QCPRange(std::max(0.0, *lo - pad), *hi + pad);
  };
  plot_->yAxis->setRange(range(pk));
  plot_->yAxis2->setRange(range(is));
}

QString LearningPlot::readout(double x, double y) const {
  (void)y;
  const long pass = std::lround(x);
  if (pass < 1 || pass > static_cast<long>(passes_.size())) return QString();
  const PassMetrics& p = passes_[static_cast<std::size_t>(pass - 1)];
  return QString("pass %1\npeak %2 %3\nISE %4 mm²")
      .arg(pass)
      .arg(formatReadout(p.contour.peak * scale_), unit_, formatReadout(p.contour.ise));
}

}  // namespace cl::gui
