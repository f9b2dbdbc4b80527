#include "document/edit_command.h"

#include "document/scenario_document.h"

namespace cl::gui {

EditScenarioCommand::EditScenarioCommand(ScenarioDocument* doc, Scenario before, Scenario after, const QString& text,
                                         const QString& mergeKey)
    : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), mergeKey_(mergeKey) {
  last_.start();
}

void EditScenarioCommand::undo() { doc_->replace(before_); }
void EditScenarioCommand::redo() { doc_->replace(after_); }

bool EditScenarioCommand::mergeWith(const QUndoCommand* other) {
  if (other->id() != id()) return false;
  const auto* o = static_cast<const EditScenarioCommand*>(other);
  if (mergeKey_.isEmpty() || o->mergeKey_ != mergeKey_ || last_.elapsed() > kMergeWindowMs) return false;
  after_ = o->after_;
  // "X-axis proportional gain 5 → 7" then "... 7 → 9" read "5 → 9" as one step.
  const QString arrow = " → ";
  const qsizetype mine = text().lastIndexOf(arrow), theirs = o->text().lastIndexOf(arrow);
  if (mine >= 0 && theirs >= 0) setText(text().left(mine) + o->text().mid(theirs));
  last_.restart();
  return true;
}

}  // namespace cl::gui
