// The Tuning dock's autotune page: relay autotune of the selected axis
// (core/frequency/autotune.h, LinuxCNC at_pid style) on a worker thread, its K_u
// and T_u, the gains of the chosen rule (Ziegler-Nichols, Tyreus-Luyben, no
// overshoot) with their margins on the linear loop, and Apply: the gains written
// to the axis's controller as one undo step.
#pragma once

#include <QFutureWatcher>
#include <QString>
#include <QWidget>

#include <functional>
#include <optional>

#include "frequency/autotune.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace cl::gui {

class ScenarioDocument;

struct AutotuneOutcome {
  int axis = 0;
  int document = 0;
  std::optional<freq::RelayResult> result;
  QString error;
};

class AutotunePage : public QWidget {
  Q_OBJECT
 public:
  // `axis` gives the selected axis (the dock's selector).
  AutotunePage(ScenarioDocument* doc, std::function<int()> axis, QWidget* parent = nullptr);
  ~AutotunePage() override;

  // The document or axis changed: a result of another axis is no longer offered.
  void sync();
  // Another scenario was loaded: a result of the old one is not offered for Apply
  // (a run still going is dropped when it ends).
  void documentReset();
  // From Run until its result is handled on the GUI thread.
  bool running() const { return busy_; }
  const std::optional<freq::RelayResult>& result() const { return result_; }
  // The gains Apply would write (the chosen rule on the last K_u, T_u).
  bool gains(double& kp, double& ki, double& kd) const;

  QComboBox* ruleCombo() const { return rule_; }
  QDoubleSpinBox* relaySpin() const { return relay_; }
  QDoubleSpinBox* hysteresisSpin() const { return hyst_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* applyButton() const { return apply_; }
  QLabel* resultLabel() const { return text_; }

 public slots:
  void runAutotune();
  void apply();

 signals:
  void finished();

 private:
  void done();
  void showResult();

  ScenarioDocument* doc_;
  std::function<int()> axis_;
  QFutureWatcher<AutotuneOutcome> watcher_;
  bool busy_ = false;
  std::optional<freq::RelayResult> result_;
  int resultAxis_ = -1;
  int documents_ = 0;  // documentReset() calls, so a run can tell it outlived its scenario
  QComboBox* rule_ = nullptr;
  QDoubleSpinBox* relay_ = nullptr;
  QDoubleSpinBox* hyst_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* apply_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* text_ = nullptr;
};

}  // namespace cl::gui
