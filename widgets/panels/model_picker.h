// Chooses one model of a family (plant, axis controller, estimator, contour
// controller, path type) and edits its parameters: a combo box filled from the
// family's table, the model's doc, and a ParamForm for its parameters. A model
// added to a table shows up here with no code of its own.
#pragma once

#include <QString>
#include <QWidget>

#include <string>
#include <vector>

#include "util/param.h"

class QComboBox;
class QLabel;
class QVBoxLayout;

namespace cl::gui {

class ParamForm;

class ModelPicker : public QWidget {
  Q_OBJECT
 public:
  // `noneLabel` non-empty adds a first entry "none" with that label (estimator).
  ModelPicker(std::vector<const ModelDesc*> table, const QString& noneLabel = QString(), QWidget* parent = nullptr);

  // Shows a model and its values without emitting signals; rebuilds the form only
  // when the type changes.
  void setConfig(const std::string& type, const ParamValues& values);
  std::string type() const { return type_; }
  ParamForm* form() const { return form_; }
  QComboBox* combo() const { return combo_; }
  // The combo's tooltip: what is being chosen (each entry's own tooltip is its
  // model's description).
  void setChoiceToolTip(const QString& what);
  const ModelDesc* desc() const;

 signals:
  void typeChosen(const QString& type);
  void numberEdited(const QString& key, double value);
  void textEdited(const QString& key, const QString& value);
  void cleared(const QString& key);

 private:
  void rebuildForm();

  std::vector<const ModelDesc*> table_;
  bool hasNone_ = false;
  std::string type_;
  QComboBox* combo_ = nullptr;
  QLabel* doc_ = nullptr;
  QVBoxLayout* lay_ = nullptr;
  ParamForm* form_ = nullptr;
};

}  // namespace cl::gui
