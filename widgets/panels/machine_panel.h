// The Machine dock: per-axis plant and imperfections (tabs X, Y, Z), the Z axis
// switch, and the external disturbance.
#pragma once

#include <QWidget>

#include <vector>

class QCheckBox;
class QTabWidget;

namespace cl::gui {

class ModelPicker;
class ParamForm;
class ScenarioDocument;

class MachinePanel : public QWidget {
  Q_OBJECT
 public:
  explicit MachinePanel(ScenarioDocument* doc, QWidget* parent = nullptr);
  void sync();
  ModelPicker* plantPicker(int axis) const { return plants_.at(static_cast<std::size_t>(axis)); }

 private:
  ScenarioDocument* doc_;
  QCheckBox* zAxis_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  std::vector<ModelPicker*> plants_;
  std::vector<ParamForm*> imperfections_;
  ParamForm* disturbance_ = nullptr;
};

}  // namespace cl::gui
