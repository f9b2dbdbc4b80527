// Wires a form's or picker's edit signals to the document, for one block.
#pragma once

#include <QString>

#include "document/targets.h"

class QBoxLayout;
class QWidget;

namespace cl::gui {

class ModelPicker;
class ParamForm;
class ScenarioDocument;

void bindForm(ParamForm* form, ScenarioDocument* doc, const Target& t);
// A titled group box holding a ParamForm for `desc`, bound to block `t`, appended
// to `layout`; returns the form.
ParamForm* addBoundForm(QBoxLayout* layout, QWidget* parent, const QString& title, const ModelDesc& desc,
                        ScenarioDocument* doc, const Target& t);
// Type changes as well as parameter edits.
void bindPicker(ModelPicker* picker, ScenarioDocument* doc, const Target& t);
// Path values are JSON in the scenario: numbers, booleans and the text of
// arrays/strings, as the path type's ParamForm shows them.
ParamValues pathValues(const Json& path);

}  // namespace cl::gui
