#include "plots/polar_plot.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

#include "plots/palette.h"
#include "plots/thinning.h"
#include "util/number_format.h"
#include "report/ballbar_page.h"

namespace cl::gui {

namespace {

// Display radius of zero deviation and the number of divisions shown either side.
constexpr double kZeroRing = 4.0;
constexpr int kDivisions = 3;

// As every readout of the window (formatReadout): 4 significant digits, trailing
// zeros kept, no exponent in the usual range.
QString micro(double mm) { return formatReadout(mm * 1000.0) + " µm"; }
QString q(const std::string& s) { return QString::fromStdString(s); }
QString unitText(const std::string& u) { return q(u == "um" ? "µm" : u == "um/m" ? "µm/m" : u); }
QString dirLabel(int d) { return d > 0 ? "ccw (counter-clockwise)" : "cw (clockwise)"; }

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
  for (QCPCurve*& c : trace_) {
    c = new QCPCurve(plot_->xAxis, plot_->yAxis);
    c->setPen(QPen(modelColor("actual"), 1.5));
  }
  trace_[0]->setName("radial deviation");
  for (QCPCurve*& c : simTrace_) {
    c = new QCPCurve(plot_->xAxis, plot_->yAxis);
    c->setVisible(false);
    c->removeFromLegend();
  }
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);

  // The diagnosis of a circular test beside the plot (hidden for other paths).
  side_ = new QWidget(this);
  auto* sl = new QVBoxLayout(side_);
  sl->setContentsMargins(4, 4, 4, 4);
  head_ = new QLabel("Diagnosis (ranked by share of G(b))", side_);
  QFont bold = head_->font();
  bold.setBold(true);
  head_->setFont(bold);
  notice_ = new QLabel(side_);
  notice_->setWordWrap(true);
  notice_->setStyleSheet("color: #b00000; font-weight: bold;");
  notice_->hide();
  sl->addWidget(notice_);
  // The figures beside the plot, where they do not cover the rings or the angle
  // labels (a box on the plot did, at some sizes), above a test's diagnosis.
  figuresLabel_ = new QLabel(side_);
  figuresLabel_->setObjectName("polar-figures");
  figuresLabel_->setWordWrap(true);
  figuresLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  figuresLabel_->setFrameShape(QFrame::StyledPanel);
  figuresLabel_->setContentsMargins(4, 2, 4, 2);
  sl->insertWidget(0, figuresLabel_);
  sl->addWidget(head_);
  table_ = new QTableWidget(0, 4, side_);
  table_->setHorizontalHeaderLabels({"diagnosis", "value", "unit", "share of G(b)"});
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  for (int c = 1; c < 4; ++c) table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  sl->addWidget(table_, 1);
  sl->addStretch(0);
  side_->setMaximumWidth(420);
  side_->hide();
  // The plot and the table side by side in the base class's layout.
  if (auto* v = qobject_cast<QVBoxLayout*>(layout())) {
    v->removeWidget(plot_);
    auto* h = new QHBoxLayout;
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(plot_, 1);
    h->addWidget(side_);
    v->addLayout(h);
  }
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
    t->position->setCoords((outer + 0.55) * std::cos(a), (outer + 0.55) * std::sin(a));
    t->setText(QString::number(deg) + "°");
    t->setFont(QFont(font().family(), 9));
    t->setColor(QColor(90, 90, 90));
    t->setSelectable(false);
    angleLabels_.push_back(t);
  }
}

void PolarPlot::setResult(const RunOutputPtr& out, const OverlayPtr& overlay) {
  out_ = out;
  hideCrosshair();
  data_.reset();
  test_.reset();
  error_.clear();
  figures_.clear();
  for (int i = 0; i < 2; ++i) {
    px_[i].clear();
    py_[i].clear();
    spx_[i].clear();
    spy_[i].clear();
  }
  auto placeIn = [this](std::vector<double>& x, std::vector<double>& y, const std::vector<double>& angleDeg,
                        const std::vector<double>& dr) {
    x.resize(dr.size());
    y.resize(dr.size());
    for (std::size_t k = 0; k < dr.size(); ++k) {
      const double a = angleDeg[k] * std::numbers::pi / 180;
      const double rho = kZeroRing + dr[k] / division_;
      x[k] = rho * std::cos(a);
      y[k] = rho * std::sin(a);
    }
  };
  auto place = [&](int i, const std::vector<double>& angleDeg, const std::vector<double>& dr) {
    placeIn(px_[i], py_[i], angleDeg, dr);
  };
  const RunOutputPtr sim = overlay ? overlay->simulated : nullptr;
  const Json& path = out_ ? out_->scenario.path : Json();
  const bool isTest = path.is_object() && path.contains("type") && path["type"] == "circular_test";
  if (out_ && isTest) {
    // Both directions of the run, cut at the reversal and analysed by the core.
    try {
      const analysis::CircularTestSpec spec = analysis::circularTestSpec(out_->scenario);
      const Trace& tr = out_->result.trace;
      analysis::Recording rec;
      rec.t = &tr.t;
      rec.ref = tr.ref;
      rec.pos = tr.pos;
      test_ = analysis::analyseRecordedCircularTest(spec, out_->scenario.feed.get("rate_mm_s"), rec);
    } catch (const std::exception& e) {
      error_ = QString::fromStdString(e.what());
    }
    if (test_) {
      const analysis::BallbarReport& rep = test_->report;
      data_ = rep.runs.front().data;
      division_ = report::ballbarDivisionUm(*test_) * 1e-3;
      std::vector<double> ang, dr;
      QString runs;
      for (std::size_t i = 0; i < test_->runs.size() && i < 2; ++i) {
        report::deviationAboutLsq(*test_, i, ang, dr);
        place(static_cast<int>(i), ang, dr);
        const BallbarFigures& f = rep.runs[i].data.fig;
        runs += QString("%1: G %2, F max / min %3 / %4\n")
                    .arg(q(analysis::directionName(rep.runs[i].direction)), micro(f.circularDeviation),
                         micro(f.radialDevMax), micro(f.radialDevMin));
      }
      figures_ = QString("Circular test: R %1 mm, centre (%2, %3) mm, feed %4 mm/s\n%5"
                         "G(b) (both directions): %6\nH (circular hysteresis): %7\n"
                         "dr about the LSQ circle of both, R %8 mm\nScale: %9 per division")
                     .arg(test_->spec.radius, 0, 'g', 6)
                     .arg(rep.nominal.cx, 0, 'g', 6)
                     .arg(rep.nominal.cy, 0, 'g', 6)
                     .arg(test_->feed, 0, 'g', 4)
                     .arg(runs, micro(rep.Gb), micro(rep.H))
                     .arg(rep.lsqBoth.r, 0, 'f', 6)
                     .arg(micro(division_));
      if (sim) {
        // The simulated run analysed the same way, on the measured scale.
        try {
          const Trace& st = sim->result.trace;
          analysis::Recording rec;
          rec.t = &st.t;
          rec.ref = st.ref;
          rec.pos = st.pos;
          const auto simTest = analysis::analyseRecordedCircularTest(test_->spec, test_->feed, rec);
          for (std::size_t i = 0; i < simTest.runs.size() && i < 2; ++i) {
            report::deviationAboutLsq(simTest, i, ang, dr);
            placeIn(spx_[i], spy_[i], ang, dr);
          }
        } catch (const std::exception&) {
          // A simulated run that is no circular test has no overlay here.
        }
      }
    }
  } else if (out_) {
    if (auto c = nominalCircle(out_->scenario.path, out_->referencePolyline)) {
      const Trace& tr = out_->result.trace;
      data_ = ballbar(*c, tr.pos[0].data(), tr.pos[1].data(), tr.size());
      const double peak = std::max(std::fabs(data_->fig.radialDevMax), std::fabs(data_->fig.radialDevMin));
      division_ = niceCeil(std::max(peak, 1e-7) / kDivisions);
      place(0, data_->angleDeg, data_->deviation);
      if (sim && sim->result.trace.size() > 0) {
        // About the same nominal circle, on the measured scale.
        const Trace& st = sim->result.trace;
        const BallbarData sd = ballbar(*c, st.pos[0].data(), st.pos[1].data(), st.size());
        placeIn(spx_[0], spy_[0], sd.angleDeg, sd.deviation);
      }
      const BallbarFigures& f = data_->fig;
      figures_ = QString("Nominal circle: R = %1 mm, centre (%2, %3) mm\n"
                         "Circular deviation G (LSQ centre): %4\n"
                         "Radial deviation F max / min: %5 / %6\n"
                         "Radial range: %7\n"
                         "LSQ centre offset: %8\n"
                         "Scale: %9 per division")
                     .arg(f.nominal.r, 0, 'g', 6)
                     .arg(f.nominal.cx, 0, 'g', 6)
                     .arg(f.nominal.cy, 0, 'g', 6)
                     .arg(micro(f.circularDeviation), micro(f.radialDevMax), micro(f.radialDevMin),
                          micro(f.radialRange), micro(f.centreOffset), micro(division_));
    }
  }
  fillDiagnosis();
  requestReplot();
}

void PolarPlot::fillDiagnosis() {
  // A circle: its figures; a circular test: also its ranked diagnosis (wider).
  side_->setVisible(data_.has_value());
  side_->setMinimumWidth(test_ ? 300 : 200);
  head_->setVisible(test_.has_value());
  table_->setVisible(test_.has_value());
  table_->setRowCount(0);
  notice_->hide();
  if (!test_) return;
  const analysis::BallbarReport& rep = test_->report;
  const auto ranked = rep.ranked();
  table_->setRowCount(static_cast<int>(ranked.size()));
  for (int r = 0; r < static_cast<int>(ranked.size()); ++r) {
    const analysis::Diagnosis& d = *ranked[static_cast<std::size_t>(r)];
    const QString cells[4] = {q(d.label), q(analysis::diagnosisValueText(d, rep.fit.poor)), unitText(d.unit),
                              q(analysis::diagnosisShareText(d))};
    for (int c = 0; c < 4; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(c == 0 ? Qt::Alignment(Qt::AlignLeft | Qt::AlignVCenter)
                                    : Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
      item->setData(Qt::UserRole, q(d.key));
      table_->setItem(r, c, item);
    }
  }
  if (rep.fit.poor) {
    notice_->setText("Poor fit: " + q(rep.fit.note) + ". Values marked (?) are not reliable.");
    notice_->show();
  }
}

int PolarPlot::simulatedCurves() const {
  int n = 0;
  for (const QCPCurve* c : simTrace_)
    if (c->visible() && c->dataCount() > 0) ++n;
  return n;
}

int PolarPlot::directionCurves() const {
  int n = 0;
  for (const QCPCurve* c : trace_)
    if (c->visible() && c->dataCount() > 0) ++n;
  return n;
}

QString PolarPlot::poorFitNotice() const { return notice_->isVisibleTo(side_) ? notice_->text() : QString(); }

void PolarPlot::rebuild(bool fit) {
  const double lim = kZeroRing + kDivisions + 1.0;
  const double ppu = applyEqualAspect(fit, -lim, lim, -lim, lim);
  // Ring labels, remade for the current division.
  for (int i = plot_->itemCount() - 1; i >= 0; --i)
    if (plot_->item(i)->property("ringLabel").toBool()) plot_->removeItem(i);
  // Without a circle there is nothing to draw on the rings: no empty ring scale,
  // the message says why.
  const bool on = data_.has_value();
  figuresLabel_->setText(figures_);
  for (QCPCurve* c : rings_) c->setVisible(on);
  for (QCPCurve* c : spokes_) c->setVisible(on);
  for (QCPAbstractItem* t : angleLabels_) t->setVisible(on);
  plot_->legend->setVisible(on);
  if (!data_) {
    for (QCPCurve* c : trace_) {
      c->data()->clear();
      c->setVisible(false);
    }
    for (QCPCurve* c : simTrace_) {
      c->data()->clear();
      c->setVisible(false);
      c->removeFromLegend();
    }
    setMessage(!out_ ? "no result yet"
               : !error_.isEmpty()
                   ? "The circular test cannot be analysed:\n" + error_
                   : "The path is not a circle: the polar (ballbar) view needs a circle or an arc\n"
                     "(a G-code full circle or a NURBS circle counts)");
    return;
  }
  setMessage(QString());
  // Curves: one per direction of a circular test, else one.
  zero_->setName(test_ ? "LSQ circle of both directions" : "nominal circle");
  for (int i = 0; i < 2; ++i) {
    const bool has = !px_[i].empty();
    trace_[i]->setVisible(has);
    if (!has) {
      trace_[i]->data()->clear();
      trace_[i]->removeFromLegend();
      continue;
    }
    if (test_) {
      const int d = test_->runs[static_cast<std::size_t>(i)].direction;
      trace_[i]->setPen(QPen(report::directionColor(d), 1.5));
      trace_[i]->setName(dirLabel(d));
    } else {
      trace_[i]->setPen(QPen(modelColor("actual"), 1.5));
      trace_[i]->setName("radial deviation");
    }
    const bool withSim = !spx_[i].empty();
    if (withSim) trace_[i]->setName("measured" + (test_ ? ": " + trace_[i]->name() : QString()));
    trace_[i]->addToLegend();
    QVector<double> tx, ty;
    thinXY(px_[i].data(), py_[i].data(), px_[i].size(), ppu, ppu, 0.5, tx, ty);
    trace_[i]->setData(tx, ty);
    // Same colour, dashed: the simulated run of the same direction.
    QCPCurve* sc = simTrace_[i];
    sc->setVisible(withSim);
    if (!withSim) {
      sc->data()->clear();
      sc->removeFromLegend();
      continue;
    }
    sc->setPen(QPen(trace_[i]->pen().color(), 1.5, Qt::DashLine));
    sc->setName("simulated" + (test_ ? ": " + dirLabel(test_->runs[static_cast<std::size_t>(i)].direction)
                                     : QString()));
    sc->addToLegend();
    thinXY(spx_[i].data(), spy_[i].data(), spx_[i].size(), ppu, ppu, 0.5, tx, ty);
    sc->setData(tx, ty);
  }
  // The ring labels on the 90 degree spoke, each hanging just inside its ring, so the
  // outermost stays clear of the "90°" label above the outer ring (sitting on their
  // rings, the outer ones ran into it).
  for (int i = -kDivisions; i <= kDivisions; ++i) {
    auto* t = new QCPItemText(plot_);
    t->setProperty("ringLabel", true);
    t->position->setCoords(0, kZeroRing + i);
    t->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
    t->setPadding(QMargins(1, 0, 1, 0));
    t->setBrush(QColor(255, 255, 255, 200));
    t->setText((i > 0 ? "+" : "") + micro(i * division_));
    t->setFont(QFont(font().family(), 8));
    t->setColor(i == 0 ? QColor(60, 60, 60) : QColor(120, 120, 120));
    t->setSelectable(false);
  }
}

QString PolarPlot::readout(double x, double y) const {
  if (!data_) return QString();
  double a = std::atan2(y, x) * 180 / std::numbers::pi;
  if (a < 0) a += 360;
  const double dev = (std::hypot(x, y) - kZeroRing) * division_;
  return QString("angle %1°\ndeviation %2").arg(a, 0, 'f', 1).arg(micro(dev));
}

bool PolarPlot::figuresInSidePanel() const {
  return side_->isVisibleTo(this) && figuresLabel_->text() == figures_ && !figures_.isEmpty();
}

namespace {

QRectF itemRect(const QCPAbstractItem* it) {
  const auto* t = qobject_cast<const QCPItemText*>(it);
  if (!t || !t->visible() || t->text().isEmpty()) return QRectF();
  return QRectF(t->topLeft->pixelPosition(), t->bottomRight->pixelPosition()).normalized();
}

}  // namespace

bool PolarPlot::labelsOverlap() const {
  std::vector<QRectF> r;
  for (int i = 0; i < plot_->itemCount(); ++i) {
    const QRectF q = itemRect(plot_->item(i));
    if (!q.isEmpty()) r.push_back(q);
  }
  for (std::size_t a = 0; a < r.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (r[a].intersects(r[b])) return true;
  return false;
}

bool PolarPlot::labelsClipped() const {
  const QRectF area(plot_->rect());
  for (int i = 0; i < plot_->itemCount(); ++i) {
    const QRectF q = itemRect(plot_->item(i));
    if (!q.isEmpty() && !area.contains(q)) return true;
  }
  return false;
}

}  // namespace cl::gui

