#include "tuning/optimise_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

#include "document/scenario_document.h"
#include "io/scenario_io.h"
#include "panels/compact.h"
#include "plots/palette.h"
#include "plots/series_plot.h"
#include "sim/simulation.h"
#include "tuning/curve_plot.h"
#include "tuning/variable_list.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

const std::pair<const char*, tune::Objective> kObjectives[] = {{"peak", tune::Objective::Peak},
                                                               {"ISE", tune::Objective::Ise},
                                                               {"RMS", tune::Objective::Rms},
                                                               {"mean", tune::Objective::Mean}};

QTableWidgetItem* cell(const QString& text) {
  auto* it = new QTableWidgetItem(text);
  it->setFlags(it->flags() & ~Qt::ItemIsEditable);
  return it;
}

std::optional<tune::ParamTarget> targetOf(const Scenario& s, const Json& written, const std::string& key) {
  try {
    return tune::resolveTarget(s, written, key);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace

OptimisePage::OptimisePage(ScenarioDocument* doc, std::function<int()> axis, QWidget* parent)
    : QWidget(parent), doc_(doc), axis_(std::move(axis)) {
  useNumericLocale(this);
  auto* lay = new QVBoxLayout(this);
  compactMargins(lay);
  auto* form = new QGridLayout;
  objective_ = new QComboBox;
  for (const auto& [name, o] : kObjectives) objective_->addItem(name, static_cast<int>(o));
  objective_->setToolTip("What is minimised: the peak, ISE (sum of squares), RMS or mean of the real contour error "
                         "over the run");
  form->addWidget(new QLabel("Objective"), 0, 0);
  form->addWidget(objective_, 0, 1, 1, 2);
  pmOn_ = new QCheckBox("PM ≥");
  pmOn_->setChecked(true);
  pmOn_->setToolTip("Constrain the phase margin of every axis (exact discrete loop)");
  pm_ = new QDoubleSpinBox;
  pm_->setRange(1, 179);
  pm_->setValue(45);
  pm_->setSuffix(" deg");
  pm_->setToolTip("The smallest phase margin every axis must keep, degrees");
  gmOn_ = new QCheckBox("GM ≥");
  gmOn_->setToolTip("Constrain the gain margin of every axis (exact discrete loop)");
  gm_ = new QDoubleSpinBox;
  gm_->setRange(0.1, 199);
  gm_->setValue(6);
  gm_->setSuffix(" dB");
  gm_->setToolTip("The smallest gain margin every axis must keep, dB");
  form->addWidget(pmOn_, 1, 0);
  form->addWidget(pm_, 1, 1);
  form->addWidget(gmOn_, 2, 0);
  form->addWidget(gm_, 2, 1);
  evals_ = new QSpinBox;
  evals_->setRange(2, 100000);
  evals_->setValue(80);
  evals_->setToolTip("The evaluation budget: each evaluation is one simulated run of the scenario");
  form->addWidget(new QLabel("Evaluations"), 3, 0);
  form->addWidget(evals_, 3, 1);
  form->setColumnStretch(2, 1);
  lay->addLayout(form);

  vars_ = new VariableList;
  lay->addWidget(vars_, 1);

  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton("Run");
  run_->setToolTip("Optimise the ticked variables on a copy of the scenario (worker thread)");
  cancel_ = new QPushButton("Cancel");
  cancel_->setToolTip("Stop the optimiser; the document is left as it is");
  cancel_->setEnabled(false);
  apply_ = new QPushButton("Apply");
  apply_->setToolTip("Write the best point into the scenario (one undo step)");
  apply_->setEnabled(false);
  for (QPushButton* b : {run_, cancel_}) buttons->addWidget(b);
  buttons->addStretch(1);
  lay->addLayout(buttons);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setToolTip("Evaluations done of the budget (the optimiser may converge before)");
  lay->addWidget(progress_);
  status_ = new QLabel;
  status_->setWordWrap(true);
  lay->addWidget(status_);

  plot_ = new CurvePlot("Objective", CurvePlot::Kind::Linear, "evaluation", "objective", 2);
  plot_->setMinimumHeight(170);
  lay->addWidget(plot_, 1);
  table_ = new QTableWidget(0, 3);
  table_->setHorizontalHeaderLabels({"", "before", "after"});
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setMinimumSize(160, 120);
  table_->setToolTip("The scenario as it is and at the optimiser's best point");
  lay->addWidget(table_, 1);
  auto* applyRow = new QHBoxLayout;
  applyRow->addWidget(apply_);
  applyRow->addStretch(1);
  lay->addLayout(applyRow);

  connect(run_, &QPushButton::clicked, this, &OptimisePage::runOptimiser);
  connect(cancel_, &QPushButton::clicked, this, &OptimisePage::cancel);
  connect(apply_, &QPushButton::clicked, this, &OptimisePage::apply);
  connect(&watcher_, &QFutureWatcher<TuneOutcome>::finished, this, &OptimisePage::done);
  sync();
}

OptimisePage::~OptimisePage() {
  if (cancelFlag_) cancelFlag_->store(true);
  watcher_.waitForFinished();
}

void OptimisePage::sync() {
  if (vars_->sync(doc_->scenario())) vars_->preTick(doc_->scenario(), axis_());
}

void OptimisePage::documentReset() {
  if (busy_) cancel();
  if (outcome_ && outcome_->result) status_->setText("Another scenario was loaded: Run again.");
  outcome_.reset();
  table_->setRowCount(0);
  apply_->setEnabled(false);
}

void OptimisePage::axisChanged() { vars_->preTick(doc_->scenario(), axis_()); }

std::shared_ptr<tune::TuneSpec> OptimisePage::buildSpec(QString* error) const {
  auto fail = [error](const QString& why) {
    if (error) *error = why;
    return std::shared_ptr<tune::TuneSpec>();
  };
  auto spec = std::make_shared<tune::TuneSpec>();
  const Scenario& s = doc_->scenario();
  tune::TuneScenario ts;
  ts.file = doc_->fileName().isEmpty() ? std::string("the current scenario") : doc_->fileName().toStdString();
  ts.loaded.scenario = s;
  try {
    ts.loaded.path = doc_->pathHint();
    if (!ts.loaded.path) ts.loaded.path = buildScenarioPath(s);
  } catch (const InputError& e) {
    return fail("The path cannot be built: " + QString::fromStdString(e.message()));
  }
  ts.written = io::scenarioToJson(s);
  spec->file = ts.file;
  QString why;
  if (!vars_->variables(s, ts.written, spec->variables, &why)) return fail(why);
  spec->scenarios.push_back(std::move(ts));
  spec->objective = static_cast<tune::Objective>(objective_->currentData().toInt());
  if (pmOn_->isChecked()) spec->constraints.phaseMarginDeg = pm_->value();
  if (gmOn_->isChecked()) spec->constraints.gainMarginDb = gm_->value();
  // COBYLA takes the constraints natively; BOBYQA otherwise (as TUNE.json defaults).
  spec->algorithm = spec->constraints.any() ? tune::Algorithm::Cobyla : tune::Algorithm::Bobyqa;
  spec->maxEvaluations = evals_->value();
  spec->starts = 1;
  spec->threads = 1;  // one scenario: its runs are one after the other anyway
  return spec;
}

double OptimisePage::shownObjective(double raw) const {
  // Errors in µm as everywhere in the window; the ISE (a sum of squares) in mm².
  return runObjective_ == tune::Objective::Ise ? raw : raw * kMicronsPerMm;
}

void OptimisePage::runOptimiser() {
  if (busy_) return;
  QString why;
  std::shared_ptr<const tune::TuneSpec> spec = buildSpec(&why);
  if (!spec) {
    status_->setText(why);
    return;
  }
  outcome_.reset();
  table_->setRowCount(0);
  apply_->setEnabled(false);
  runObjective_ = spec->objective;
  evaluations_ = 0;
  haveBest_ = false;
  const QString unit = runObjective_ == tune::Objective::Ise ? "mm²" : kErrorUnit;
  const QString name = objective_->currentText();
  plot_->setCurves({{"all", QColor(150, 150, 150), {}, {}, Qt::SolidLine, 1.0},
                    {"infeasible", QColor(213, 94, 0), {}, {}, Qt::SolidLine, 1.0, true},
                    {"best", modelColor("real"), {}, {}, Qt::SolidLine, 2.0}},
                   "", unit);
  plot_->setAxisLabels("evaluation", QString("%1 ε [%2]").arg(name, unit));
  progress_->setRange(0, spec->maxEvaluations);
  progress_->setValue(0);
  status_->setText(QString("Optimising %1 variable(s), %2…").arg(spec->variables.size()).arg(
      tune::algorithmName(spec->algorithm)));
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  auto flag = cancelFlag_;
  busy_ = true;
  watcher_.setFuture(QtConcurrent::run([this, spec, flag]() {
    TuneOutcome o;
    o.spec = spec;
    tune::TuneOptions opt;
    opt.cancel = flag.get();
    opt.threads = 1;
    // Queued to the page; the page waits for this thread before it goes away.
    opt.evaluated = [this](const tune::HistoryRow& r) {
      QMetaObject::invokeMethod(this, [this, r]() { onEvaluated(r); }, Qt::QueuedConnection);
    };
    try {
      o.result = tune::runTune(*spec, opt);
    } catch (const Cancelled&) {
      o.cancelled = true;
    } catch (const InputError& e) {
      o.error = QString::fromStdString(e.message());
    } catch (const std::exception& e) {
      o.error = QString::fromStdString(e.what());
    }
    return o;
  }));
}

void OptimisePage::onEvaluated(const tune::HistoryRow& r) {
  if (!busy_) return;  // a late event of an ended run
  ++evaluations_;
  progress_->setValue(std::min(evaluations_, progress_->maximum()));
  const double x = evaluations_;
  if (r.status != "ok") return;  // penalised: its objective is a penalty, not an error
  const double y = shownObjective(r.objective);
  plot_->appendPoint(r.feasible ? 0 : 1, x, y);
  if (r.feasible && (!haveBest_ || y < bestFeasible_)) {
    bestFeasible_ = y;
    haveBest_ = true;
  }
  if (haveBest_) plot_->appendPoint(2, x, bestFeasible_);
}

void OptimisePage::cancel() {
  if (cancelFlag_) cancelFlag_->store(true);
  status_->setText("Cancelling…");
}

void OptimisePage::done() {
  outcome_ = watcher_.result();
  busy_ = false;
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  const TuneOutcome& o = *outcome_;
  if (o.cancelled) {
    status_->setText(QString("Cancelled after %1 evaluations; the scenario is unchanged.").arg(evaluations_));
  } else if (!o.error.isEmpty()) {
    status_->setText("The optimiser failed: " + o.error);
  } else {
    const tune::TuneResult& r = *o.result;
    progress_->setValue(progress_->maximum());
    QString notes;
    for (const std::string& n : r.notes) notes += (notes.isEmpty() ? "" : "; ") + QString::fromStdString(n);
    status_->setText(QString("%1 evaluations, %2 %3 → %4%5 (%6)")
                         .arg(r.evaluations)
                         .arg(objective_->itemText(objective_->findData(static_cast<int>(o.spec->objective))),
                              formatReadout(shownObjective(r.before.objective)),
                              formatReadout(shownObjective(r.best.objective)),
                              r.feasible ? QString() : QString(", NO point meets the constraints"), notes));
    fillTable();
    apply_->setEnabled(true);
  }
  emit finished();
}

void OptimisePage::fillTable() {
  const TuneOutcome& o = *outcome_;
  const tune::TuneResult& r = *o.result;
  table_->setRowCount(0);
  auto add = [this](const QString& name, const QString& before, const QString& after, const QString& tip = {}) {
    const int i = table_->rowCount();
    table_->insertRow(i);
    table_->setItem(i, 0, cell(name));
    table_->setItem(i, 1, cell(before));
    table_->setItem(i, 2, cell(after));
    if (!tip.isEmpty()) table_->item(i, 0)->setToolTip(tip);
  };
  const Scenario& s0 = o.spec->scenarios.front().loaded.scenario;
  for (std::size_t i = 0; i < o.spec->variables.size(); ++i) {
    const tune::TuneVariable& v = o.spec->variables[i];
    const QString key = QString::fromStdString(v.key);
    add(shortKey(v.key), formatReadout(tune::currentValue(s0, v.targets[0]), 5),
        formatReadout(r.best.values[i], 5), key);
  }
  const QString unit = runObjective_ == tune::Objective::Ise ? "mm²" : kErrorUnit;
  add(objective_->itemText(objective_->findData(static_cast<int>(o.spec->objective))) + " [" + unit + "]",
      formatReadout(shownObjective(r.before.objective)), formatReadout(shownObjective(r.best.objective)));
  if (o.spec->objective != tune::Objective::Peak)
    add(QString("peak [%1]").arg(kErrorUnit), formatReadout(r.before.sum.peak * kMicronsPerMm),
        formatReadout(r.best.sum.peak * kMicronsPerMm));
  const auto& fb = r.before.scenarios.front().axes;
  const auto& fa = r.best.scenarios.front().axes;
  for (std::size_t a = 0; a < fb.size() && a < fa.size(); ++a) {
    if (!fb[a].hasMargins) continue;
    const QString ax = QString::fromStdString(fb[a].axis);
    auto gm = [](double v) { return std::isinf(v) ? QString("∞") : formatReadout(v); };
    add(ax + " PM [deg]", formatReadout(fb[a].phaseMarginDeg), formatReadout(fa[a].phaseMarginDeg));
    add(ax + " GM [dB]", gm(fb[a].gainMarginDb), gm(fa[a].gainMarginDb));
    if (fb[a].hasKv || fa[a].hasKv)
      add(ax + " K_v [1/s]", fb[a].hasKv ? formatReadout(fb[a].kvPerS) : QString("∞"),
          fa[a].hasKv ? formatReadout(fa[a].kvPerS) : QString("∞"));
  }
}

void OptimisePage::apply() {
  if (!outcome_ || !outcome_->result) return;
  const tune::TuneSpec& spec = *outcome_->spec;
  const std::vector<double>& best = outcome_->result->best.values;
  const Scenario& now = doc_->scenario();
  const Json written = io::scenarioToJson(now);
  QString text = "Optimiser:";
  std::vector<std::pair<tune::ParamTarget, double>> sets;
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const auto t = targetOf(now, written, spec.variables[i].key);
    if (!t) {
      status_->setText(QString::fromStdString(spec.variables[i].key) + " is no longer in the scenario: not applied");
      return;
    }
    text += QString("%1 %2 %3 → %4")
                .arg(i ? "," : "", shortKey(spec.variables[i].key), numberText(tune::currentValue(now, *t)),
                     numberText(best[i]));
    sets.emplace_back(*t, best[i]);
  }
  doc_->edit(text, [&sets](Scenario& s) {
    for (const auto& [t, v] : sets) tune::setValue(s, t, v);
  });
}

}  // namespace cl::gui
