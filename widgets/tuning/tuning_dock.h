// The Tuning dock (issue 13 item 6; docs/gui.md "Tuning dock"): the axis
// selector and three pages -- Loop (Bode, Nyquist, margins, step and ramp of the
// selected axis, live with the document), Autotune (relay autotune, Apply) and
// Optimise (the optimiser on the contour error, Apply). Everything heavy runs
// off the GUI thread; every Apply is one undo step of the document.
#pragma once

#include <QWidget>

class QComboBox;
class QTabWidget;

namespace cl::gui {

class AutotunePage;
class LoopPage;
class OptimisePage;
class ScenarioDocument;

class TuningDock : public QWidget {
  Q_OBJECT
 public:
  explicit TuningDock(ScenarioDocument* doc, QWidget* parent = nullptr);

  // The document changed (connected to ScenarioDocument::changed).
  void sync();
  int axis() const;
  void setAxis(int axis);

  QComboBox* axisCombo() const { return axis_; }
  QTabWidget* pages() const { return pages_; }
  LoopPage* loopPage() const { return loop_; }
  AutotunePage* autotunePage() const { return autotune_; }
  OptimisePage* optimisePage() const { return optimise_; }

 private:
  ScenarioDocument* doc_;
  QComboBox* axis_ = nullptr;
  QTabWidget* pages_ = nullptr;
  LoopPage* loop_ = nullptr;
  AutotunePage* autotune_ = nullptr;
  OptimisePage* optimise_ = nullptr;
};

}  // namespace cl::gui
