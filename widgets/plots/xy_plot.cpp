#include "plots/xy_plot.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plots/palette.h"
#include "plots/thinning.h"
#include "util/number_format.h"

namespace cl::gui {

void magnify(const double* actual, const double* nearest, std::size_t n, double m, std::vector<double>& out) {
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = nearest[k] + m * (actual[k] - nearest[k]);
}

namespace {

QCPCurve* makeCurve(QCustomPlot* p, const QColor& c, double width, const QString& name) {
  auto* cv = new QCPCurve(p->xAxis, p->yAxis);
  cv->setPen(QPen(c, width));
  cv->setName(name);
  cv->setSelectable(QCP::stNone);
  return cv;
}

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void add(double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  bool valid() const { return x1 >= x0 && y1 >= y0; }
};

}  // namespace

XyPlot::XyPlot(QWidget* parent) : PlotWidget("XY path", parent) {
  setEqualAspect(true);
  styleAxes("x [mm]", "y [mm]");
  ref_ = makeCurve(plot_, modelColor("reference"), 2.0, "reference");
  act_ = makeCurve(plot_, modelColor("actual"), 1.4, "actual");
  // Same colour per quantity: measured solid, simulated dashed.
  simAct_ = makeCurve(plot_, modelColor("actual"), 1.4, "simulated");
  simAct_->setPen(QPen(modelColor("actual"), 1.4, Qt::DashLine));
  simAct_->setVisible(false);
  simAct_->removeFromLegend();
  knotCurve_ = makeCurve(plot_, modelColor("reference"), 0, "knot points");
  knotCurve_->setLineStyle(QCPCurve::lsNone);
  knotCurve_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(60, 60, 60), 3.5));
  knotCurve_->setVisible(false);
  knotCurve_->removeFromLegend();
  drawCurve_ = makeCurve(plot_, QColor(0, 114, 178), 1.0, "control points");
  drawCurve_->setPen(QPen(QColor(0, 114, 178), 1.0, Qt::DashLine));
  drawCurve_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, QColor(0, 114, 178), QColor(255, 255, 255), 8));
  drawCurve_->removeFromLegend();
  selCurve_ = makeCurve(plot_, QColor(213, 94, 0), 0, "selected");
  selCurve_->setLineStyle(QCPCurve::lsNone);
  selCurve_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, QColor(213, 94, 0), QColor(213, 94, 0), 9));
  selCurve_->removeFromLegend();
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

  connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) {
    if (drawMode_) emit pressed(coordAt(e->position()), e->button(), e->modifiers());
  });
  connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
    if (drawMode_ && (e->buttons() & Qt::LeftButton)) emit dragged(coordAt(e->position()), e->buttons());
  });
  connect(plot_, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) {
    if (drawMode_) emit released(coordAt(e->position()));
  });
  setMessage("no result yet");
}

QPointF XyPlot::coordAt(const QPointF& px) const {
  return QPointF(plot_->xAxis->pixelToCoord(px.x()), plot_->yAxis->pixelToCoord(px.y()));
}

double XyPlot::pixelsPerMm() const {
  const double r = plot_->xAxis->range().size();
  return r > 0 ? plot_->axisRect()->width() / r : 1.0;
}

void XyPlot::setResult(const RunOutputPtr& out) {
  // A different path (or the first result) is fitted anew; a re-tuned run of the
  // same path keeps the user's zoom. While drawing, the path changes with every
  // click and the view stays put, so the next click lands where it is aimed.
  if (!drawMode_ && (!out_ || !out || out_->scenario.path != out->scenario.path)) fitView();
  hideCrosshair();
  out_ = out;
  refX_.clear();
  refY_.clear();
  if (out_) {
    const auto& poly = out_->referencePolyline;
    refX_.resize(poly.size());
    refY_.resize(poly.size());
    for (std::size_t i = 0; i < poly.size(); ++i) {
      refX_[i] = poly[i].x();
      refY_[i] = poly[i].y();
    }
  }
  updateMagnified();
  updateNames();
  requestReplot();
}

void XyPlot::setSimulatedOverlay(const RunOutputPtr& simulated) {
  if (simulated == sim_) return;
  sim_ = simulated;
  updateMagnified();
  updateNames();
  requestReplot();
}

void XyPlot::updateNames() {
  const QString mag = m_ == 1.0 ? QString() : QString(" (error x%1)").arg(m_, 0, 'g', 4);
  act_->setName((sim_ ? QString("measured") : QString("actual")) + mag);
  simAct_->setName("simulated" + mag);
  simAct_->setVisible(sim_ != nullptr);
  if (sim_) simAct_->addToLegend();
  else simAct_->removeFromLegend();
}

void XyPlot::setMagnification(double m) {
  m = std::clamp(m, 1.0, 10000.0);
  if (m == m_) return;
  m_ = m;
  updateMagnified();
  updateNames();
  requestReplot();
}

void XyPlot::setShowKnots(bool on) {
  knots_ = on;
  dataChanged_ = true;
  requestReplot();
}

void XyPlot::setDrawing(const std::vector<QPointF>& points, int selected) {
  drawPts_ = points;
  selected_ = selected;
  requestReplot();
}

void XyPlot::setDrawMode(bool on) {
  if (on == drawMode_) return;
  drawMode_ = on;
  // Drawing freezes the view: only Fit view (or double-click) moves it.
  if (on) userChangedView();
  requestReplot();
  plot_->setInteraction(QCP::iRangeDrag, !on);
  plot_->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

void XyPlot::updateMagnified() {
  dataChanged_ = true;
  simMagX_.clear();
  simMagY_.clear();
  if (sim_) {
    const Trace& st = sim_->result.trace;
    magnify(st.pos[0].data(), sim_->nearest[0].data(), st.size(), m_, simMagX_);
    magnify(st.pos[1].data(), sim_->nearest[1].data(), st.size(), m_, simMagY_);
  }
  if (!out_) {
    magX_.clear();
    magY_.clear();
    return;
  }
  const Trace& tr = out_->result.trace;
  magnify(tr.pos[0].data(), out_->nearest[0].data(), tr.size(), m_, magX_);
  magnify(tr.pos[1].data(), out_->nearest[1].data(), tr.size(), m_, magY_);
}

bool XyPlot::needsSecondPass() { return axisRectChanged(); }

void XyPlot::rebuild(bool fit) {
  Box box;
  if (out_) {
    for (const geo::Vec3& p : out_->referencePolyline) box.add(p.x(), p.y());
    for (std::size_t k = 0; k < magX_.size(); ++k) box.add(magX_[k], magY_[k]);
    for (std::size_t k = 0; k < simMagX_.size(); ++k) box.add(simMagX_[k], simMagY_[k]);
  }
  // Control points are a screen helper of the drawing mode: shown (and fitted)
  // only while drawing, never in an export.
  const bool showDraw = drawMode_ && helpersVisible();
  if (drawMode_)
    for (const QPointF& p : drawPts_) box.add(p.x(), p.y());
  drawCurve_->setVisible(showDraw);
  selCurve_->setVisible(showDraw);
  setMessage(box.valid() ? QString() : (drawMode_ ? QString("click to add control points") : QString("no result yet")));
  const double ppu = applyEqualAspect(fit, box.x0, box.x1, box.y0, box.y1);

  QVector<double> tx, ty;
  if (!out_) {
    ref_->data()->clear();
    act_->data()->clear();
    simAct_->data()->clear();
    knotCurve_->data()->clear();
  } else if (const QCPRange xr = plot_->xAxis->range(), yr = plot_->yAxis->range();
             dataChanged_ || ppu != thinnedPpu_ || knots_ != thinnedKnots_ || xr.lower != thinnedRange_[0] ||
             xr.upper != thinnedRange_[1] || yr.lower != thinnedRange_[2] || yr.upper != thinnedRange_[3]) {
    // A run of many turns draws its circle many times over: each pixel once.
    thinXYOverdraw(refX_.data(), refY_.data(), refX_.size(), ppu, 0.5, xr.lower, xr.upper, yr.lower, yr.upper, cells_,
                   tx, ty);
    ref_->setData(tx, ty);
    thinXYOverdraw(magX_.data(), magY_.data(), magX_.size(), ppu, 0.5, xr.lower, xr.upper, yr.lower, yr.upper, cells_,
                   tx, ty);
    act_->setData(tx, ty);
    thinXYOverdraw(simMagX_.data(), simMagY_.data(), simMagX_.size(), ppu, 0.5, xr.lower, xr.upper, yr.lower,
                   yr.upper, cells_, tx, ty);
    simAct_->setData(tx, ty);
    thinnedRange_[0] = xr.lower;
    thinnedRange_[1] = xr.upper;
    thinnedRange_[2] = yr.lower;
    thinnedRange_[3] = yr.upper;
    const Trace& tr = out_->result.trace;
    knotCurve_->setVisible(knots_);
    if (knots_) {
      thinXY(tr.ref[0].data(), tr.ref[1].data(), tr.size(), ppu, ppu, 4.0, tx, ty);
      knotCurve_->setData(tx, ty);
    } else {
      knotCurve_->data()->clear();
    }
    thinnedPpu_ = ppu;
    thinnedKnots_ = knots_;
    dataChanged_ = false;
  }
  QVector<double> dx, dy, sx, sy;
  for (const QPointF& p : drawPts_) {
    dx.push_back(p.x());
    dy.push_back(p.y());
  }
  drawCurve_->setData(dx, dy);
  if (selected_ >= 0 && selected_ < static_cast<int>(drawPts_.size())) {
    sx.push_back(drawPts_[selected_].x());
    sy.push_back(drawPts_[selected_].y());
  }
  selCurve_->setData(sx, sy);
}

void XyPlot::setScreenHelpersVisible(bool on) {
  PlotWidget::setScreenHelpersVisible(on);
  drawCurve_->setVisible(on && drawMode_);
  selCurve_->setVisible(on && drawMode_);
}

QString XyPlot::readout(double x, double y) const {
  QString s = QString("x = %1 mm\ny = %2 mm").arg(x, 0, 'f', 4).arg(y, 0, 'f', 4);
  if (!out_ || magX_.empty()) return s;
  // The sample drawn nearest to the cursor (a linear scan: 20,000 samples is
  // well under a millisecond, and it runs once per mouse move).
  std::size_t best = 0;
  double bd = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < magX_.size(); ++k) {
    const double d = (magX_[k] - x) * (magX_[k] - x) + (magY_[k] - y) * (magY_[k] - y);
    if (d < bd) {
      bd = d;
      best = k;
    }
  }
  const Trace& tr = out_->result.trace;
  const double pxDist = std::sqrt(bd) * pixelsPerMm();
  if (pxDist > 30) return s;
  return s + QString("\nsample t = %1 s\ncontour error %2 µm")
                 .arg(tr.t[best], 0, 'f', 3)
                 .arg(formatReadout(tr.epsRealSigned[best] * 1000.0));
}

}  // namespace cl::gui
