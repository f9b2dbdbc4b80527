#include "tuning/loop_page.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>

#include "panels/compact.h"
#include "plots/palette.h"
#include "plots/series_plot.h"
#include "tuning/curve_plot.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double db(std::complex<double> v) { return 20.0 * std::log10(std::abs(v)); }

// Phases along the grid without the jumps of arg() at +-180 degrees.
void pushUnwrapped(std::vector<double>& deg, std::complex<double> v) {
  double p = std::arg(v) * kRadToDeg;
  if (!deg.empty()) p = deg.back() + std::remainder(p - deg.back(), 360.0);
  deg.push_back(p);
}

QString value(double v, const QString& unit, int sig = 4) {
  if (std::isinf(v)) return QString(v > 0 ? "∞" : "−∞") + (unit.isEmpty() ? "" : " " + unit);
  return formatReadout(v, sig) + (unit.isEmpty() ? "" : " " + unit);
}

}  // namespace

LoopData analyseLoop(const Scenario& s, int axis, int points) {
  const auto t0 = std::chrono::steady_clock::now();
  LoopData d;
  d.axis = axis;
  if (axis < 0 || axis >= s.naxes()) {
    d.error = "the scenario has no such axis";
    return d;
  }
  d.axisName = QString::fromStdString(s.axes[static_cast<std::size_t>(axis)].name);
  d.feed = s.feedParams().rate;
  try {
    const freq::LoopModel m = freq::loopModel(s, axis);
    d.analysis = freq::analyseAxis(m, d.feed);
    const double nyq = 0.5 / m.T;
    // From well below the crossover (the -20 dB/decade of K_v shows) to Nyquist.
    const double fc = d.analysis.m.crossover_hz;
    const double fMin = std::min(0.1, fc > 0 ? fc / 100.0 : 0.1);
    d.fHz = freq::logGridHz(fMin, nyq, points);
    for (double f : d.fHz) {
      const double w = 2 * std::numbers::pi * f;
      const auto L = m.open(w), T = m.closed(w), S = m.sensitivity(w);
      d.lDb.push_back(db(L));
      pushUnwrapped(d.lDeg, L);
      d.tDb.push_back(db(T));
      pushUnwrapped(d.tDeg, T);
      d.sDb.push_back(db(S));
      pushUnwrapped(d.sDeg, S);
      d.lRe.push_back(L.real());
      d.lIm.push_back(L.imag());
    }
    const int n = tuning::responseSamples(m, fc);
    d.step = tuning::stepResponse(m, n);
    d.ramp = tuning::rampResponse(m, d.feed, n);
  } catch (const InputError& e) {
    d.error = QString::fromStdString(e.message());
  } catch (const std::exception& e) {
    d.error = QString::fromStdString(e.what());
  }
  d.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

LoopPage::LoopPage(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  compactMargins(lay);

  auto* opts = new QHBoxLayout;
  showT_ = new QCheckBox("T");
  showT_->setToolTip("Also draw the closed loop T = L / (1 + L) in the Bode plots");
  showS_ = new QCheckBox("S");
  showS_->setToolTip("Also draw the sensitivity S = 1 / (1 + L) in the Bode plots");
  opts->addWidget(new QLabel("Bode of L, and"));
  opts->addWidget(showT_);
  opts->addWidget(showS_);
  opts->addStretch(1);
  lay->addLayout(opts);
  connect(showT_, &QCheckBox::toggled, this, &LoopPage::drawBode);
  connect(showS_, &QCheckBox::toggled, this, &LoopPage::drawBode);

  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00020");
  message_->setVisible(false);
  lay->addWidget(message_);

  // Two figures a row (short names, the tooltips say what they are), so the Bode
  // pair below still fits a 700 px window.
  auto* grid = new QGridLayout;
  grid->setHorizontalSpacing(6);
  grid->setVerticalSpacing(2);
  const std::tuple<const char*, const char*, const char*> rows[] = {
      {"phase_margin", "PM", "Phase margin: 180° + the phase of L where |L| = 1 (the smallest if several)"},
      {"gain_margin", "GM", "Gain margin: how far |L| is below 1 where its phase is −180° (∞: it never gets there)"},
      {"crossover", "f_c", "Gain crossover frequency, |L| = 1"},
      {"bandwidth", "BW", "Bandwidth: the first frequency where |T| falls to −3 dB"},
      {"kv", "K_v", "Velocity gain lim (z − 1)/T · L(z); ∞ with an integrator in the loop"},
      {"stable", "stable", "Every closed-loop pole strictly inside the unit circle"},
      {"following_error", "e_ss",
       "Steady following error f (1 − velocity_ff) / K_v on a ramp at the scenario's feed"}};
  int k = 0;
  for (const auto& [key, shortName, tip] : rows) {
    auto* name = new QLabel(shortName);
    auto* val = new QLabel("–");
    val->setTextInteractionFlags(Qt::TextSelectableByMouse);
    name->setToolTip(tip);
    val->setToolTip(tip);
    const bool wide = std::string(key) == "following_error";
    const int row = k / 2, col = wide ? 0 : 2 * (k % 2);
    grid->addWidget(name, row, col);
    grid->addWidget(val, row, col + 1, 1, wide ? 3 : 1);
    readouts_.emplace_back(key, val);
    k += wide ? 2 : 1;
  }
  grid->setColumnStretch(1, 1);
  grid->setColumnStretch(3, 1);
  lay->addLayout(grid);

  tabs_ = new QTabWidget;
  fitAxisTabs(tabs_);
  auto* bode = new QWidget;
  auto* bl = new QVBoxLayout(bode);
  bl->setContentsMargins(0, 0, 0, 0);
  mag_ = new CurvePlot("Bode magnitude", CurvePlot::Kind::LogX, "frequency f [Hz]", "magnitude [dB]");
  phase_ = new CurvePlot("Bode phase", CurvePlot::Kind::LogX, "frequency f [Hz]", "phase [deg]", 0);
  bl->addWidget(mag_, 1);
  bl->addWidget(phase_, 1);
  tabs_->addTab(bode, "Bode");
  tabs_->setTabToolTip(0, "Magnitude and phase of the open loop L (and T, S) against frequency");
  nyquist_ = new CurvePlot("Nyquist", CurvePlot::Kind::Nyquist, "Re L", "Im L", 3);
  tabs_->addTab(nyquist_, "Nyquist");
  tabs_->setTabToolTip(1, "L(e^{jωT}) in the complex plane with the −1 point and the unit circle");
  // Step and ramp share a tab: four tabs would not fit the dock's width at 1024 px.
  auto* time = new QWidget;
  auto* tl = new QVBoxLayout(time);
  tl->setContentsMargins(0, 0, 0, 0);
  step_ = new SeriesPlot("Step response");
  fitNarrowDock(step_);
  step_->setToolTip("Position after a 1 mm step of the reference (linear loop, no feed-forward)");
  ramp_ = new SeriesPlot("Ramp response");
  fitNarrowDock(ramp_);
  ramp_->setToolTip("Following error on a ramp at the scenario's feed (with the velocity feed-forward)");
  tl->addWidget(step_, 1);
  tl->addWidget(ramp_, 1);
  tabs_->addTab(time, "Time");
  tabs_->setTabToolTip(2, "Step response (position) and ramp response (following error) of the closed loop");
  lay->addWidget(tabs_, 1);

  connect(&watcher_, &QFutureWatcher<LoopData>::finished, this, &LoopPage::finished);
}

LoopPage::~LoopPage() { watcher_.waitForFinished(); }

void LoopPage::request(const Scenario& s, int axis) {
  pending_ = s;
  pendingAxis_ = axis;
  ++requested_;
  if (!watcher_.isRunning()) start();
}

bool LoopPage::upToDate() const {
  return !watcher_.isRunning() && !pending_ && shown_ && shown_->generation == requested_;
}

void LoopPage::start() {
  if (!pending_) return;
  Scenario s = std::move(*pending_);
  pending_.reset();
  const int axis = pendingAxis_;
  const quint64 gen = requested_;
  watcher_.setFuture(QtConcurrent::run([s = std::move(s), axis, gen]() {
    LoopData d = analyseLoop(s, axis);
    d.generation = gen;
    return d;
  }));
}

void LoopPage::finished() {
  // Drawn at once (a slider drag shows its margins as it goes); edits that came
  // meanwhile are analysed next, as one analysis of the latest scenario.
  const LoopData d = watcher_.result();
  if (pending_) start();
  show(d);
}

QString LoopPage::readoutText(const QString& name) const {
  for (const auto& [key, label] : readouts_)
    if (key == name) return label->text();
  return QString();
}

void LoopPage::show(const LoopData& d) {
  shown_ = d;
  const bool ok = d.error.isEmpty();
  message_->setVisible(!ok);
  message_->setText(ok ? QString() : "Axis " + d.axisName + ": " + d.error);
  const freq::AxisMargins& m = d.analysis.m;
  auto set = [&](const char* key, const QString& text) {
    for (auto& [k, label] : readouts_)
      if (k == key) label->setText(ok ? text : QString("–"));
  };
  set("phase_margin", value(m.phase_margin_deg, "deg"));
  set("gain_margin", value(m.gain_margin_db, "dB"));
  set("crossover", value(m.crossover_hz, "Hz"));
  set("bandwidth", value(m.bandwidth_hz, "Hz"));
  set("kv", value(m.kv_per_s, "1/s"));
  set("following_error", value(d.analysis.following_error_mm * kMicronsPerMm, kErrorUnit) + " at " +
                             formatReadout(d.feed) + " mm/s");
  set("stable", m.stable ? "yes" : "NO");

  drawBode();
  if (!ok) {
    nyquist_->clear(d.error);
    step_->clear(d.error);
    ramp_->clear(d.error);
    emit updated();
    return;
  }
  // Nyquist: the positive frequencies solid, their mirror image dashed.
  std::vector<double> mirror(d.lIm.size());
  for (std::size_t k = 0; k < mirror.size(); ++k) mirror[k] = -d.lIm[k];
  std::vector<double> cx, cy;
  for (int k = 0; k <= 180; ++k) {
    cx.push_back(std::cos(k * std::numbers::pi / 90));
    cy.push_back(std::sin(k * std::numbers::pi / 90));
  }
  const QColor axisColor = modelColor(d.axisName.toStdString());
  std::vector<Curve> ny;
  ny.push_back({"L", axisColor, d.lRe, d.lIm});
  ny.push_back({"", axisColor, d.lRe, mirror, Qt::DashLine, 1.0});
  ny.push_back({"|L|=1", QColor(130, 130, 130), cx, cy, Qt::DotLine, 1.0});
  ny.push_back({"−1", QColor(176, 0, 32), {-1.0}, {0.0}, Qt::SolidLine, 1.5, true});
  nyquist_->setCurves(std::move(ny));

  std::vector<Series> st;
  st.push_back({"r", modelColor("reference"), d.step.r, Qt::DashLine, 1.2});
  st.push_back({d.axisName, axisColor, d.step.y, Qt::SolidLine, 1.6, true});
  step_->setSeries(d.step.t, std::move(st), "position [mm]", "mm");

  std::vector<double> e(d.ramp.e.size()), steady(d.ramp.e.size(), d.analysis.following_error_mm * kMicronsPerMm);
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = d.ramp.e[k] * kMicronsPerMm;
  std::vector<Series> rs;
  rs.push_back({"e_" + d.axisName, axisColor, std::move(e), Qt::SolidLine, 1.6, true});
  // The readout's f (1 - velocity_ff) / K_v, where the ramp settles.
  if (std::isfinite(d.analysis.following_error_mm))
    rs.push_back({"steady", QColor(90, 90, 90), std::move(steady), Qt::DashLine, 1.0});
  ramp_->setSeries(d.ramp.t, std::move(rs), QString("following error [%1]").arg(kErrorUnit), kErrorUnit);
  emit updated();
}

void LoopPage::drawBode() {
  if (!shown_ || !shown_->error.isEmpty()) {
    const QString why = shown_ ? shown_->error : QString("no scenario");
    mag_->clear(why);
    phase_->clear(why);
    return;
  }
  const LoopData& d = *shown_;
  const QColor axisColor = modelColor(d.axisName.toStdString());
  std::vector<Curve> mag, ph;
  mag.push_back({"L", axisColor, d.fHz, d.lDb});
  ph.push_back({"L", axisColor, d.fHz, d.lDeg});
  if (showT_->isChecked()) {
    mag.push_back({"T", QColor(0, 114, 178), d.fHz, d.tDb, Qt::DashLine});
    ph.push_back({"T", QColor(0, 114, 178), d.fHz, d.tDeg, Qt::DashLine});
  }
  if (showS_->isChecked()) {
    mag.push_back({"S", QColor(213, 94, 0), d.fHz, d.sDb, Qt::DotLine});
    ph.push_back({"S", QColor(213, 94, 0), d.fHz, d.sDeg, Qt::DotLine});
  }
  // The 0 dB and -180 degree lines the margins are read at.
  const std::vector<double> ends = {d.fHz.front(), d.fHz.back()};
  mag.push_back({"", QColor(150, 150, 150), ends, {0.0, 0.0}, Qt::DotLine, 1.0});
  ph.push_back({"", QColor(150, 150, 150), ends, {-180.0, -180.0}, Qt::DotLine, 1.0});
  mag_->setCurves(std::move(mag), "Hz", "dB");
  phase_->setCurves(std::move(ph), "Hz", "deg");
}

}  // namespace cl::gui
