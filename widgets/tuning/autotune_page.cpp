#include "tuning/autotune_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

#include "document/scenario_document.h"
#include "document/targets.h"
#include "frequency/loop.h"
#include "panels/compact.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

const std::pair<const char*, const char*> kRules[] = {
    {"zn", "Ziegler–Nichols"}, {"tl", "Tyreus–Luyben"}, {"no_overshoot", "No overshoot"}};

// Writes the gains into the axis controller, as far as it has them; false if it
// has no kp (not a PID-like controller).
bool writeGains(Scenario& s, int axis, double kp, double ki, double kd) {
  const Target t{Block::AxisController, axis};
  ParamValues* v = valuesAt(s, t);
  const ModelDesc* d = descAt(s, t);
  if (!v || !d || !d->find("kp")) return false;
  v->set("kp", kp);
  if (d->find("ki")) v->set("ki", ki);
  if (d->find("kd")) v->set("kd", kd);
  return true;
}

QString ruleLabel(const std::string& rule) {
  for (const auto& [k, label] : kRules)
    if (rule == k) return label;
  return QString::fromStdString(rule);
}

}  // namespace

AutotunePage::AutotunePage(ScenarioDocument* doc, std::function<int()> axis, QWidget* parent)
    : QWidget(parent), doc_(doc), axis_(std::move(axis)) {
  auto* lay = new QVBoxLayout(this);
  compactMargins(lay);
  auto* form = new QFormLayout;
  form->setRowWrapPolicy(QFormLayout::WrapAllRows);  // labels above: the dock is narrow
  rule_ = new QComboBox;
  for (const auto& [k, label] : kRules) rule_->addItem(label, QString(k));
  rule_->setToolTip("The tuning rule on (K_u, T_u): Ziegler–Nichols kp = 0.6 K_u, T_i = T_u/2, T_d = T_u/8; "
                    "Tyreus–Luyben kp = K_u/2.2, T_i = 2.2 T_u, T_d = T_u/6.3; no overshoot kp = 0.2 K_u, "
                    "T_i = T_u/2, T_d = T_u/3");
  form->addRow("Rule", rule_);
  relay_ = new QDoubleSpinBox;
  relay_->setDecimals(4);
  // 0 shows "auto": the core sizes d from the axis's friction and saturation
  // (RelaySettings::autoRelay), as contourlab-cli autotune does without --relay.
  relay_->setRange(0.0, 1e4);
  relay_->setSpecialValueText("auto");
  relay_->setValue(0.0);
  relay_->setToolTip("Relay amplitude d in the plant's input units: the axis is driven with +d / −d. "
                     "auto: 500 x the axis's breakaway friction (at least 1, at most 80 % of its saturation), "
                     "so that friction does not bias K_u");
  form->addRow("Relay d [u]", relay_);
  hyst_ = new QDoubleSpinBox;
  hyst_->setDecimals(5);
  hyst_->setRange(0, 10);
  hyst_->setSingleStep(0.001);
  hyst_->setValue(0.0);
  hyst_->setToolTip("Relay hysteresis h in mm (0: the cycle sits at the phase crossover, K_u = 10^(GM/20))");
  form->addRow("Hysteresis [mm]", hyst_);
  lay->addLayout(form);

  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton("Autotune");
  run_->setToolTip("Run the relay experiment on the selected axis (full nonlinear axis: friction, saturation, "
                   "backlash) and compute the rule's gains");
  apply_ = new QPushButton("Apply");
  apply_->setToolTip("Write the rule's kp, ki, kd into the selected axis's controller (one undo step)");
  apply_->setEnabled(false);
  buttons->addWidget(run_);
  buttons->addWidget(apply_);
  buttons->addStretch(1);
  lay->addLayout(buttons);
  status_ = new QLabel;
  status_->setWordWrap(true);
  lay->addWidget(status_);
  text_ = new QLabel;
  text_->setWordWrap(true);
  text_->setTextFormat(Qt::RichText);
  text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  lay->addWidget(text_);
  lay->addStretch(1);

  connect(run_, &QPushButton::clicked, this, &AutotunePage::runAutotune);
  connect(apply_, &QPushButton::clicked, this, &AutotunePage::apply);
  connect(rule_, &QComboBox::currentIndexChanged, this, &AutotunePage::showResult);
  connect(&watcher_, &QFutureWatcher<AutotuneOutcome>::finished, this, &AutotunePage::done);
}

AutotunePage::~AutotunePage() { watcher_.waitForFinished(); }

void AutotunePage::sync() {
  if (result_ && resultAxis_ != axis_()) {
    result_.reset();
    status_->setText("The axis changed: press Autotune again.");
  }
  showResult();
}

void AutotunePage::documentReset() {
  ++documents_;
  if (result_ || busy_) status_->setText("Another scenario was loaded: press Autotune again.");
  result_.reset();
  showResult();
}

void AutotunePage::runAutotune() {
  if (busy_) return;
  const int axis = axis_();
  const Scenario s = doc_->scenario();
  if (axis < 0 || axis >= s.naxes()) return;
  freq::RelaySettings set;
  set.autoRelay = relay_->value() == 0.0;
  if (!set.autoRelay) set.relay = relay_->value();
  set.hysteresis = hyst_->value();
  set.rule = rule_->currentData().toString().toStdString();
  const std::string name = s.axes[static_cast<std::size_t>(axis)].name;
  run_->setEnabled(false);
  apply_->setEnabled(false);
  status_->setText("Autotune of axis " + QString::fromStdString(name) + " running…");
  busy_ = true;
  const int document = documents_;
  watcher_.setFuture(QtConcurrent::run([s, axis, name, set, document]() {
    AutotuneOutcome o;
    o.axis = axis;
    o.document = document;
    try {
      o.result = freq::relayAutotune(s, name, set, SourceLoc{"axes." + name, 0, 0});
    } catch (const InputError& e) {
      o.error = QString::fromStdString(e.message());
    } catch (const std::exception& e) {
      o.error = QString::fromStdString(e.what());
    }
    return o;
  }));
}

void AutotunePage::done() {
  const AutotuneOutcome o = watcher_.result();
  busy_ = false;
  run_->setEnabled(true);
  if (o.document != documents_) {
    // Its scenario was replaced while it ran (documentReset said so).
  } else if (!o.error.isEmpty()) {
    result_.reset();
    status_->setText("Autotune failed: " + o.error);
  } else {
    result_ = o.result;
    resultAxis_ = o.axis;
    status_->setText(QString("Relay cycle of axis %1 after %2 s: amplitude %3 mm, %4 periods measured.")
                         .arg(QString::fromStdString(result_->axis), formatReadout(result_->elapsed),
                              formatReadout(result_->amplitude))
                         .arg(result_->periods));
  }
  showResult();
  emit finished();
}

bool AutotunePage::gains(double& kp, double& ki, double& kd) const {
  if (!result_) return false;
  freq::applyRule(rule_->currentData().toString().toStdString(), result_->ku, result_->tu, kp, ki, kd);
  return true;
}

void AutotunePage::showResult() {
  double kp = 0, ki = 0, kd = 0;
  if (!gains(kp, ki, kd)) {
    text_->clear();
    apply_->setEnabled(false);
    return;
  }
  const freq::RelayResult& r = *result_;
  QString html = "<table>";
  auto row = [&html](const QString& name, const QString& v, const QString& tip = QString()) {
    html += QString("<tr><td title='%3'>%1</td><td>&nbsp;%2</td></tr>").arg(name, v, tip);
  };
  row("K<sub>u</sub>", formatReadout(r.ku) + " u/mm", "ultimate gain 4d/(πa)");
  row("T<sub>u</sub>", formatReadout(r.tu) + " s", "ultimate period");
  row("relay d", formatReadout(r.relay) + (r.relayAuto ? " (auto)" : QString()));
  if (r.predictedKu > 0)
    row("linear K<sub>u</sub>, T<sub>u</sub>", formatReadout(r.predictedKu) + ", " + formatReadout(r.predictedTu) + " s");
  row("kp", formatReadout(kp) + " u/mm");
  row("ki", formatReadout(ki) + " u/(mm·s)");
  row("kd", formatReadout(kd) + " u·s/mm");
  // The chosen rule's margins on the exact linear loop.
  Scenario s = doc_->scenario();
  const bool writable = resultAxis_ < s.naxes() && writeGains(s, resultAxis_, kp, ki, kd);
  if (writable) {
    try {
      const freq::AxisMargins m = freq::margins(freq::loopModel(s, resultAxis_));
      row("phase margin", formatReadout(m.phase_margin_deg) + " deg");
      row("gain margin", std::isinf(m.gain_margin_db) ? QString("∞ dB") : formatReadout(m.gain_margin_db) + " dB");
      row("tuned loop", m.stable ? "stable" : "<b>UNSTABLE</b>");
    } catch (const InputError&) {
      // No linear model (the relay ran on the nonlinear axis): no margins to show.
    }
  }
  html += "</table>";
  if (!writable) html += "<p>The axis's controller has no kp: switch it to PID to apply these gains.</p>";
  text_->setText(html);
  apply_->setEnabled(writable);
  apply_->setToolTip(QString("Write kp, ki, kd of the %1 rule into axis %2's controller (one undo step)")
                         .arg(ruleLabel(rule_->currentData().toString().toStdString()),
                              QString::fromStdString(r.axis)));
}

void AutotunePage::apply() {
  double kp = 0, ki = 0, kd = 0;
  if (!gains(kp, ki, kd) || resultAxis_ >= doc_->scenario().naxes()) return;
  const Scenario& now = doc_->scenario();
  const Target t{Block::AxisController, resultAxis_};
  const ParamValues* v = valuesAt(now, t);
  auto was = [v](const char* k) { return v && v->has(k) ? numberText(v->get(k)) : QString("–"); };
  const QString text = QString("Autotune %1 (%2): kp %3 → %4, ki %5 → %6, kd %7 → %8")
                           .arg(QString::fromStdString(targetLabel(now, t)),
                                ruleLabel(rule_->currentData().toString().toStdString()), was("kp"), numberText(kp),
                                was("ki"), numberText(ki), was("kd"), numberText(kd));
  const int axis = resultAxis_;
  doc_->edit(text, [=](Scenario& s) { writeGains(s, axis, kp, ki, kd); });
}

}  // namespace cl::gui
