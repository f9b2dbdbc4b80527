#include "tuning/curve_plot.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/number_format.h"

namespace cl::gui {

namespace {

// The Nyquist view when fitted: the unit circle and the -1 point with room around
// them; the low-frequency branch of a type-1 loop runs off to infinity and would
// shrink the region that matters to a dot.
constexpr double kNyquistBox[4] = {-2.2, 1.2, -1.7, 1.7};

}  // namespace

void fitNarrowDock(PlotWidget* plot) {
  plot->customPlot()->setMinimumSize(180, 150);
  plot->customPlot()->xAxis->ticker()->setTickCount(4);
}

CurvePlot::CurvePlot(const QString& title, Kind kind, const QString& xLabel, const QString& yLabel, int legendColumns,
                     QWidget* parent)
    : PlotWidget(title, parent), kind_(kind) {
  styleAxes(xLabel, yLabel);
  if (legendColumns > 0) legendOnTop(legendColumns);
  else plot_->legend->setVisible(false);  // a plot under one that has the legend
  if (kind_ == Kind::LogX) {
    plot_->xAxis->setScaleType(QCPAxis::stLogarithmic);
    QSharedPointer<QCPAxisTickerLog> ticker(new QCPAxisTickerLog);
    ticker->setLogBase(10);
    ticker->setSubTickCount(8);
    plot_->xAxis->setTicker(ticker);
    plot_->xAxis->setNumberFormat("gb");
  }
  fitNarrowDock(this);
  if (kind_ == Kind::Nyquist) setEqualAspect(true);
  setMessage("no data");
  // The log scale moved the range (to positive values), which reads as the user's
  // zoom: fit to the data again.
  fitView();
}

void CurvePlot::setAxisLabels(const QString& xLabel, const QString& yLabel) {
  plot_->xAxis->setLabel(xLabel);
  plot_->yAxis->setLabel(yLabel);
  requestReplot();
}

QString CurvePlot::xLabel() const { return plot_->xAxis->label(); }
QString CurvePlot::yLabel() const { return plot_->yAxis->label(); }

void CurvePlot::setCurves(std::vector<Curve> curves, const QString& xUnit, const QString& yUnit) {
  hideCrosshair();
  curves_ = std::move(curves);
  xUnit_ = xUnit;
  yUnit_ = yUnit;
  bool any = false;
  for (const Curve& c : curves_) any = any || !c.x.empty();
  setMessage(any ? QString() : QString("no data"));
  requestReplot();
}

void CurvePlot::appendPoint(std::size_t index, double x, double y) {
  if (index >= curves_.size()) return;
  curves_[index].x.push_back(x);
  curves_[index].y.push_back(y);
  setMessage(QString());
  requestReplot();
}

void CurvePlot::clear(const QString& message) {
  hideCrosshair();
  curves_.clear();
  setMessage(message);
  requestReplot();
}

void CurvePlot::rebuild(bool fit) {
  while (items_.size() < curves_.size()) {
    items_.push_back(new QCPCurve(plot_->xAxis, plot_->yAxis));
    items_.back()->setSelectable(QCP::stNone);
  }
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    QCPCurve* it = items_[i];
    if (i >= curves_.size()) {
      it->setVisible(false);
      it->data()->clear();
      it->removeFromLegend();
      continue;
    }
    const Curve& c = curves_[i];
    it->setVisible(true);
    it->setPen(QPen(c.color, c.width, c.style));
    it->setName(c.name);
    if (c.name.isEmpty()) it->removeFromLegend();
    else it->addToLegend();
    if (c.marker) {
      it->setLineStyle(QCPCurve::lsNone);
      it->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, c.color, 10));
    } else {
      it->setLineStyle(QCPCurve::lsLine);
      it->setScatterStyle(QCPScatterStyle());
    }
    QVector<double> t, xs, ys;
    const std::size_t n = std::min(c.x.size(), c.y.size());
    t.reserve(static_cast<int>(n));
    xs.reserve(static_cast<int>(n));
    ys.reserve(static_cast<int>(n));
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(c.x[k]) || !std::isfinite(c.y[k])) continue;
      if (kind_ == Kind::LogX && !(c.x[k] > 0)) continue;
      t.push_back(static_cast<double>(k));
      xs.push_back(c.x[k]);
      ys.push_back(c.y[k]);
      x0 = std::min(x0, c.x[k]);
      x1 = std::max(x1, c.x[k]);
      y0 = std::min(y0, c.y[k]);
      y1 = std::max(y1, c.y[k]);
    }
    it->setData(t, xs, ys, true);
  }
  if (kind_ == Kind::Nyquist) {
    applyEqualAspect(fit, kNyquistBox[0], kNyquistBox[1], kNyquistBox[2], kNyquistBox[3]);
    return;
  }
  if (!fit || !(x1 >= x0)) return;
  if (x1 == x0) x1 = x0 + (kind_ == Kind::LogX ? x0 : 1.0);
  const double pad = y1 > y0 ? 0.06 * (y1 - y0) : std::max(std::fabs(y1) * 0.1, 1e-6);
  plot_->xAxis->setRange(x0, x1);
  plot_->yAxis->setRange(y0 - pad, y1 + pad);
}

bool CurvePlot::needsSecondPass() { return kind_ == Kind::Nyquist && axisRectChanged(); }

QString CurvePlot::readout(double x, double y) const {
  auto unit = [](const QString& u) { return u.isEmpty() ? QString() : " " + u; };
  return QString("%1 = %2%3\n%4 = %5%6")
      .arg(kind_ == Kind::Nyquist ? QString("Re") : xLabel().section(' ', 0, 0), formatReadout(x), unit(xUnit_),
           kind_ == Kind::Nyquist ? QString("Im") : yLabel().section(' ', 0, 0), formatReadout(y), unit(yUnit_));
}

}  // namespace cl::gui
