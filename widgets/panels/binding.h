// Wires a form's or picker's edit signals to the document, for one block.
#pragma once

#include "document/targets.h"

namespace cl::gui {

class ModelPicker;
class ParamForm;
class ScenarioDocument;

void bindForm(ParamForm* form, ScenarioDocument* doc, const Target& t);
// Type changes as well as parameter edits.
void bindPicker(ModelPicker* picker, ScenarioDocument* doc, const Target& t);
// Path values are JSON in the scenario: numbers, booleans and the text of
// arrays/strings, as the path type's ParamForm shows them.
ParamValues pathValues(const Json& path);

}  // namespace cl::gui
