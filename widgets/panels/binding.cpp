#include "panels/binding.h"

#include <QGroupBox>
#include <QVBoxLayout>

#include "document/scenario_document.h"
#include "panels/compact.h"
#include "panels/model_picker.h"
#include "panels/param_form.h"

namespace cl::gui {

ParamForm* addBoundForm(QBoxLayout* layout, QWidget* parent, const QString& title, const ModelDesc& desc,
                        ScenarioDocument* doc, const Target& t) {
  auto* box = new QGroupBox(title, parent);
  auto* bl = new QVBoxLayout(box);
  compactMargins(bl);
  auto* form = new ParamForm(desc, box);
  bl->addWidget(form);
  layout->addWidget(box);
  bindForm(form, doc, t);
  return form;
}

void bindForm(ParamForm* form, ScenarioDocument* doc, const Target& t) {
  QObject::connect(form, &ParamForm::numberEdited, doc,
                   [doc, t](const QString& k, double v) { doc->setNumber(t, k.toStdString(), v); });
  QObject::connect(form, &ParamForm::textEdited, doc,
                   [doc, t](const QString& k, const QString& v) { doc->setText(t, k.toStdString(), v.toStdString()); });
  QObject::connect(form, &ParamForm::cleared, doc, [doc, t](const QString& k) { doc->clearKey(t, k.toStdString()); });
}

void bindPicker(ModelPicker* picker, ScenarioDocument* doc, const Target& t) {
  QObject::connect(picker, &ModelPicker::typeChosen, doc,
                   [doc, t](const QString& type) { doc->setModelType(t, type.toStdString()); });
  QObject::connect(picker, &ModelPicker::numberEdited, doc,
                   [doc, t](const QString& k, double v) { doc->setNumber(t, k.toStdString(), v); });
  QObject::connect(picker, &ModelPicker::textEdited, doc,
                   [doc, t](const QString& k, const QString& v) { doc->setText(t, k.toStdString(), v.toStdString()); });
  QObject::connect(picker, &ModelPicker::cleared, doc,
                   [doc, t](const QString& k) { doc->clearKey(t, k.toStdString()); });
}

ParamValues pathValues(const Json& path) {
  ParamValues v;
  if (!path.is_object()) return v;
  for (auto it = path.begin(); it != path.end(); ++it) {
    if (it.key() == "type") continue;
    if (it.value().is_boolean()) v.set(it.key(), it.value().get<bool>() ? 1.0 : 0.0);
    else if (it.value().is_number()) v.set(it.key(), it.value().get<double>());
    else v.setText(it.key(), pathValueToText(it.value()));
  }
  return v;
}

}  // namespace cl::gui
