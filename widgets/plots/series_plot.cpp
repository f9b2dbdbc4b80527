#include "plots/series_plot.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/palette.h"
#include "plots/thinning.h"
#include "util/number_format.h"

namespace cl::gui {

SeriesPlot::SeriesPlot(const QString& title, QWidget* parent) : PlotWidget(title, parent) {
  styleAxes("time t [s]", "");
  legendOnTop(4);
  // Series marked front go on a layer above the others (legend order stays the
  // series order).
  plot_->addLayer("front", plot_->layer("main"), QCustomPlot::limAbove);
  setMessage("no result yet");
}

void SeriesPlot::clear(const QString& message) {
  hideCrosshair();
  x_.clear();
  series_.clear();
  setMessage(message);
  requestReplot();
}

void SeriesPlot::setSeries(std::vector<double> x, std::vector<Series> series, const QString& yLabel,
                           const QString& unit) {
  hideCrosshair();
  unit_ = unit;
  // A different time span (another path or feed) is fitted anew.
  const bool newSpan = x_.empty() || x.empty() || x_.back() != x.back();
  x_ = std::move(x);
  series_ = std::move(series);
  plot_->yAxis->setLabel(yLabel);
  setMessage(x_.empty() ? QString("no samples") : QString());
  if (newSpan) fitView();
  // Autofit also re-fits y to new data of the same span (a re-tuned run).
  requestReplot();
}

void SeriesPlot::rebuild(bool fit) {
  while (graphs_.size() < series_.size()) {
    graphs_.push_back(plot_->addGraph());
    graphs_.back()->setSelectable(QCP::stNone);
  }
  for (std::size_t i = 0; i < graphs_.size(); ++i) {
    const bool used = i < series_.size();
    graphs_[i]->setVisible(used);
    if (!used) {
      graphs_[i]->data()->clear();
      graphs_[i]->removeFromLegend();
    }
  }
  if (x_.empty()) return;
  if (fit) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Series& s : series_)
      for (double v : s.y) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    if (!(hi >= lo)) lo = -1, hi = 1;
    const double pad = hi > lo ? 0.06 * (hi - lo) : std::max(std::fabs(hi) * 0.1, 1e-6);
    plot_->xAxis->setRange(x_.front(), std::max(x_.back(), x_.front() + 1e-9));
    plot_->yAxis->setRange(lo - pad, hi + pad);
  }
  const QCPRange xr = plot_->xAxis->range();
  const int columns = std::max(plot_->axisRect()->width(), 100);
  QVector<double> tx, ty;
  for (std::size_t i = 0; i < series_.size(); ++i) {
    const Series& s = series_[i];
    QCPGraph* g = graphs_[i];
    g->setPen(QPen(s.color, s.width, s.style));
    g->setLayer(s.front ? "front" : "main");
    g->setName(s.name);
    g->addToLegend();
    thinMinMax(x_.data(), s.y.data(), std::min(x_.size(), s.y.size()), xr.lower, xr.upper, columns, tx, ty);
    // Min/max-thinned data fills its pixel columns; antialiasing such a band
    // changes nothing visible and costs most of the drawing time.
    g->setAntialiased(tx.size() <= 2 * columns);
    g->setData(tx, ty, true);
  }
}

QString SeriesPlot::readout(double x, double y) const {
  (void)y;
  if (x_.empty()) return QString();
  const auto it = std::lower_bound(x_.begin(), x_.end(), x);
  std::size_t k = static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - x_.begin(), x_.size() - 1));
  if (k > 0 && std::fabs(x_[k - 1] - x) < std::fabs(x_[k] - x)) --k;
  QString s = QString("t = %1 s").arg(x_[k], 0, 'f', 4);
  for (const Series& se : series_)
    if (k < se.y.size())
      s += QString("\n%1: %2%3").arg(se.name, formatReadout(se.y[k]), unit_.isEmpty() ? QString() : " " + unit_);
  return s;
}

namespace {

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] * k;
  return out;
}

const char* kAxisNames[3] = {"x", "y", "z"};

}  // namespace

void ContourErrorPlot::setResult(const RunOutputPtr& out, const OverlayPtr& overlay) {
  if (!out) return clear("no result yet");
  const Trace& tr = out->result.trace;
  const double k = kMicronsPerMm;
  std::vector<Series> s;
  if (overlay) {
    s.push_back({"measured ε (exact, signed)", modelColor("real"), scaled(tr.epsRealSigned, k), Qt::SolidLine,
                 1.8, true});
    s.push_back({"simulated ε (exact, signed)", modelColor("real"), scaled(overlay->epsSigned, k),
                 Qt::DashLine, 1.6, true});
    s.push_back({"residual (meas. − sim.)", modelColor("residual"), scaled(overlay->residual, k),
                 Qt::SolidLine, 1.3});
    // Measured against simulated only: the estimators show again with the
    // overlay hidden (View > Simulated overlay).
    setSeries(tr.t, std::move(s), QString("contour error ε [%1]").arg(kErrorUnit), kErrorUnit);
    return;
  } else {
    s.push_back({"real (exact, signed)", modelColor("real"), scaled(tr.epsRealSigned, k), Qt::SolidLine, 1.8,
                 true});
  }
  const std::string& inLoop = out->scenario.estimator;
  if (inLoop != "none" && out->scenario.contourController.type != "none")
    s.push_back({modelLabel(inLoop) + " (in the loop)", modelColor("control"), scaled(tr.epsControl, k),
                 Qt::DashLine, 1.3});
  for (const auto& m : tr.models)
    s.push_back({modelLabel(m.name), modelColor(m.name), scaled(m.eps, k), Qt::SolidLine, 1.2});
  setSeries(tr.t, std::move(s), QString("contour error ε [%1]").arg(kErrorUnit), kErrorUnit);
}

void TrackingPlot::setResult(const RunOutputPtr& out, const OverlayPtr& overlay) {
  if (!out) return clear("no result yet");
  const Trace& tr = out->result.trace;
  std::vector<Series> s;
  for (int a = 0; a < tr.naxes; ++a) {
    s.push_back({QString("%2e_%1 = %1_ref - %1").arg(kAxisNames[a], overlay ? "measured " : ""),
                 modelColor(kAxisNames[a]), scaled(tr.err[a], kMicronsPerMm)});
    if (overlay && !overlay->err[a].empty())
      s.push_back({QString("simulated e_%1").arg(kAxisNames[a]), modelColor(kAxisNames[a]),
                   scaled(overlay->err[a], kMicronsPerMm), Qt::DashLine});
  }
  setSeries(tr.t, std::move(s), QString("tracking error [%1]").arg(kErrorUnit), kErrorUnit);
}

void EffortPlot::setResult(const RunOutputPtr& out) {
  if (!out) return clear("no result yet");
  const Trace& tr = out->result.trace;
  std::vector<Series> s;
  for (int a = 0; a < tr.naxes; ++a)
    s.push_back({QString("u_%1").arg(kAxisNames[a]), modelColor(kAxisNames[a]), tr.u[a]});
  setSeries(tr.t, std::move(s), "control effort u [plant input]");
}

}  // namespace cl::gui
