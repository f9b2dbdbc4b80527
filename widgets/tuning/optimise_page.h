// The Tuning dock's optimiser page: the core's optimiser (core/tune, NLopt) on
// the contour error of the current scenario. The variables are the numeric keys of
// the axes' controllers and of the contour controller, ticked in a list (the
// selected axis's tunable gains that are set come pre-ticked), each with bounds
// (default: the current value /10 ... x10 on a log scale); objective peak, ISE,
// RMS or mean; phase- and gain-margin constraints. Run works on a copy of the
// scenario on a worker thread with a live objective-vs-evaluation plot and a
// progress bar; Cancel stops it within one run; the table shows the figures
// before and after, and Apply writes the best point as one undo step.
#pragma once

#include <QFutureWatcher>
#include <QString>
#include <QWidget>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tune/optimise.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace cl::gui {

class CurvePlot;
class ScenarioDocument;
class VariableList;

struct TuneOutcome {
  std::shared_ptr<const tune::TuneSpec> spec;
  std::optional<tune::TuneResult> result;
  bool cancelled = false;
  QString error;
};

class OptimisePage : public QWidget {
  Q_OBJECT
 public:
  OptimisePage(ScenarioDocument* doc, std::function<int()> axis, QWidget* parent = nullptr);
  ~OptimisePage() override;

  // The document changed: the list of keys follows its controllers; bounds the
  // user did not edit follow the current values.
  void sync();
  // Another scenario was loaded: a run of the old one is cancelled and its result
  // is no longer offered for Apply.
  void documentReset();
  // The selected axis changed: its gains are pre-ticked.
  void axisChanged();

  // From Run until its result is handled on the GUI thread.
  bool running() const { return busy_; }
  const std::optional<TuneOutcome>& outcome() const { return outcome_; }
  // The tuning problem as the page sets it up; null with *error when it cannot run.
  std::shared_ptr<tune::TuneSpec> buildSpec(QString* error) const;

  QComboBox* objectiveCombo() const { return objective_; }
  QCheckBox* phaseBox() const { return pmOn_; }
  QDoubleSpinBox* phaseSpin() const { return pm_; }
  QCheckBox* gainBox() const { return gmOn_; }
  QDoubleSpinBox* gainSpin() const { return gm_; }
  QSpinBox* evaluationsSpin() const { return evals_; }
  VariableList* variables() const { return vars_; }
  QTableWidget* resultTable() const { return table_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* applyButton() const { return apply_; }
  QProgressBar* progressBar() const { return progress_; }
  CurvePlot* historyPlot() const { return plot_; }
  QLabel* statusLabel() const { return status_; }

 public slots:
  void runOptimiser();
  void cancel();
  void apply();

 signals:
  void finished();

 private:
  void onEvaluated(const tune::HistoryRow& r);
  void done();
  void fillTable();
  double shownObjective(double raw) const;

  ScenarioDocument* doc_;
  std::function<int()> axis_;
  QFutureWatcher<TuneOutcome> watcher_;
  bool busy_ = false;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  std::optional<TuneOutcome> outcome_;
  tune::Objective runObjective_ = tune::Objective::Peak;
  int evaluations_ = 0;
  double bestFeasible_ = 0;
  bool haveBest_ = false;

  QComboBox* objective_ = nullptr;
  QCheckBox* pmOn_ = nullptr;
  QDoubleSpinBox* pm_ = nullptr;
  QCheckBox* gmOn_ = nullptr;
  QDoubleSpinBox* gm_ = nullptr;
  QSpinBox* evals_ = nullptr;
  VariableList* vars_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* apply_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  CurvePlot* plot_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace cl::gui
