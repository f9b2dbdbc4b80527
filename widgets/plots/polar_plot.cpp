#include "plots/polar_plot.h"

#include <qcustomplot.h>

#include <cmath>
#include <numbers>

#include "plots/palette.h"
#include "plots/thinning.h"

namespace cl::gui {

namespace {

// Display radius of zero deviation and the number of divisions shown either side.
constexpr double kZeroRing = 4.0;
constexpr int kDivisions = 3;

QString micro(double mm) { return QString::number(mm * 1000.0, 'g', 4) + " µm"; }

}  // namespace

double niceCeil(double v) {
  if (!(v > 0)) return 1e-3;
  const double e = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * e >= v * (1 - 1e-12)) return m * e;
  return 10 * e;
}

PolarPlot::PolarPlot(QWidget* parent) : PlotWidget("Polar (ballbar)", parent) {
  setEqualAspect(true);
  styleAxes("", "");
  for (QCPAxis* ax : {plot_->xAxis, plot_->yAxis}) {
    ax->setVisible(false);
    ax->grid()->setVisible(false);
  }
  buildGrid();
  trace_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
  trace_->setPen(QPen(modelColor("actual"), 1.5));
  trace_->setName("radial deviation");
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
  setMessage("no result yet");
}

void PolarPlot::buildGrid() {
  const QPen ringPen(QColor(200, 200, 200), 1.0, Qt::DashLine);
  for (int i = -kDivisions; i <= kDivisions; ++i) {
    auto* c = new QCPCurve(plot_->xAxis, plot_->yAxis);
    c->setPen(i == 0 ? QPen(QColor(110, 110, 110), 1.6) : ringPen);
    c->removeFromLegend();
    c->setSelectable(QCP::stNone);
    QVector<double> x, y;
    const double r = kZeroRing + i;
    for (int k = 0; k <= 360; k += 2) {
      x.push_back(r * std::cos(k * std::numbers::pi / 180));
      y.push_back(r * std::sin(k * std::numbers::pi / 180));
    }
    c->setData(x, y);
    if (i == 0) {
      c->setName("nominal circle");
      c->addToLegend();
      zero_ = c;
    }
    rings_.push_back(c);
  }
  const double inner = kZeroRing - kDivisions, outer = kZeroRing + kDivisions;
  for (int deg = 0; deg < 360; deg += 30) {
    const double a = deg * std::numbers::pi / 180;
    auto* s = new QCPCurve(plot_->xAxis, plot_->yAxis);
    s->setPen(QPen(QColor(215, 215, 215), 1.0));
    s->removeFromLegend();
    s->setSelectable(QCP::stNone);
    s->setData(QVector<double>{inner * std::cos(a), outer * std::cos(a)},
               QVector<double>{inner * std::sin(a), outer * std::sin(a)});
    spokes_.push_back(s);
    auto* t = new QCPItemText(plot_);
    t->position->setCoords((outer + 0.45) * std::cos(a), (outer + 0.45) * std::sin(a));
    t->setText(QString::number(deg) + "°");
    t->setFont(QFont(font().family(), 9));
    t->setColor(QColor(90, 90, 90));
    t->setSelectable(false);
    angleLabels_.push_back(t);
  }
}

void PolarPlot::setResult(const RunOutputPtr& out) {
  out_ = out;
  hideCrosshair();
  data_.reset();
  px_.clear();
  py_.clear();
  if (out_) {
    if (auto c = nominalCircle(out_->scenario.path, out_->referencePolyline)) {
      const Trace& tr = out_->result.trace;
      data_ = ballbar(*c, tr.pos[0].data(), tr.pos[1].data(), tr.size());
      const double peak = std::max(std::fabs(data_->fig.radialDevMax), std::fabs(data_->fig.radialDevMin));
      division_ = niceCeil(std::max(peak, 1e-7) / kDivisions);
      px_.resize(tr.size());
      py_.resize(tr.size());
      for (std::size_t k = 0; k < tr.size(); ++k) {
        const double a = data_->angleDeg[k] * std::numbers::pi / 180;
        const double rho = kZeroRing + data_->deviation[k] / division_;
        px_[k] = rho * std::cos(a);
        py_[k] = rho * std::sin(a);
      }
    }
  }
  requestReplot();
}

void PolarPlot::rebuild(bool fit) {
  const double lim = kZeroRing + kDivisions + 1.0;
  const double ppu = applyEqualAspect(fit, -lim, lim, -lim, lim);
  // Ring labels, remade for the current division.
  for (int i = plot_->itemCount() - 1; i >= 0; --i)
    if (plot_->item(i)->property("ringLabel").toBool()) plot_->removeItem(i);
  // Without a circle there is nothing to draw on the rings: no empty ring scale,
  // the message says why.
  const bool on = data_.has_value();
  for (QCPCurve* c : rings_) c->setVisible(on);
  for (QCPCurve* c : spokes_) c->setVisible(on);
  for (QCPAbstractItem* t : angleLabels_) t->setVisible(on);
  trace_->setVisible(on);
  plot_->legend->setVisible(on);
  if (!data_) {
    trace_->data()->clear();
    setMessage(out_ ? "The path is not a circle: the polar (ballbar) view needs a circle or an arc\n"
                      "(a G-code full circle or a NURBS circle counts)"
                    : "no result yet");
    return;
  }
  setMessage(QString());
  for (int i = -kDivisions; i <= kDivisions; ++i) {
    auto* t = new QCPItemText(plot_);
    t->setProperty("ringLabel", true);
    t->position->setCoords(0, kZeroRing + i);
    t->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
    t->setText((i > 0 ? "+" : "") + micro(i * division_));
    t->setFont(QFont(font().family(), 8));
    t->setColor(i == 0 ? QColor(60, 60, 60) : QColor(120, 120, 120));
    t->setSelectable(false);
  }
  const BallbarFigures& f = data_->fig;
  auto* box = new QCPItemText(plot_);
  box->setProperty("ringLabel", true);
  box->position->setType(QCPItemPosition::ptAxisRectRatio);
  box->position->setCoords(0.99, 0.01);
  box->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
  box->setTextAlignment(Qt::AlignLeft);
  box->setPadding(QMargins(6, 4, 6, 4));
  box->setBrush(QColor(255, 255, 255, 230));
  box->setPen(QPen(QColor(170, 170, 170)));
  box->setFont(QFont(font().family(), 9));
  box->setText(QString("Nominal circle: R = %1 mm, centre (%2, %3) mm\n"
                       "Circular deviation G (LSQ centre): %4\n"
                       "Radial deviation F max / min: %5 / %6\n"
                       "Radial range: %7\n"
                       "LSQ centre offset: %8\n"
                       "Scale: %9 per division")
                   .arg(f.nominal.r, 0, 'g', 6)
                   .arg(f.nominal.cx, 0, 'g', 6)
                   .arg(f.nominal.cy, 0, 'g', 6)
                   .arg(micro(f.circularDeviation), micro(f.radialDevMax), micro(f.radialDevMin),
                        micro(f.radialRange), micro(f.centreOffset), micro(division_)));
  QVector<double> tx, ty;
  thinXY(px_.data(), py_.data(), px_.size(), ppu, ppu, 0.5, tx, ty);
  trace_->setData(tx, ty);
}

QString PolarPlot::readout(double x, double y) const {
  if (!data_) return QString();
  double a = std::atan2(y, x) * 180 / std::numbers::pi;
  if (a < 0) a += 360;
  const double dev = (std::hypot(x, y) - kZeroRing) * division_;
  return QString("angle %1°\ndeviation %2").arg(a, 0, 'f', 1).arg(micro(dev));
}

}  // namespace cl::gui
