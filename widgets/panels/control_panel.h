// The Control dock: per-axis position controllers (tabs), the contour-error
// estimator used in the loop, the contour controller and its gains, the
// estimators compared on every run, the run settings (sampling time, passes),
// and -- when the neuro-contouring controller is in the table -- its training.
#pragma once

#include <QWidget>

#include <vector>

class QGroupBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTabWidget;

namespace cl::gui {

class ModelPicker;
class ParamForm;
class ScenarioDocument;

class ControlPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ControlPanel(ScenarioDocument* doc, QWidget* parent = nullptr);
  void sync();

  ModelPicker* axisPicker(int axis) const { return axes_.at(static_cast<std::size_t>(axis)); }
  ModelPicker* estimatorPicker() const { return estimator_; }
  ModelPicker* contourPicker() const { return contour_; }
  QListWidget* compareList() const { return compare_; }
  // Null when the table has no neuro controller.
  QPushButton* trainButton() const { return train_; }
  QSpinBox* passesSpin() const { return passes_; }

 signals:
  // Train pressed: the main window sets the passes (one undo step), runs them
  // (again, if the passes were already set) with a progress bar and shows the
  // learning curve.
  void trainRequested(int passes);

 private:
  ScenarioDocument* doc_;
  QTabWidget* tabs_ = nullptr;
  std::vector<ModelPicker*> axes_;
  ModelPicker* estimator_ = nullptr;
  ModelPicker* contour_ = nullptr;
  QListWidget* compare_ = nullptr;
  ParamForm* sim_ = nullptr;
  QGroupBox* nnBox_ = nullptr;
  QLabel* nnHint_ = nullptr;
  QSpinBox* passes_ = nullptr;
  QPushButton* train_ = nullptr;
};

}  // namespace cl::gui
