// One undo step of a scenario edit made in a panel: the scenario before and
// after. Consecutive edits of the same key (a slider drag, spin-box arrows)
// merge into one step when they come within kMergeWindowMs of each other.
#pragma once

#include <QElapsedTimer>
#include <QString>
#include <QUndoCommand>

#include "sim/scenario.h"

namespace cl::gui {

class ScenarioDocument;

class EditScenarioCommand : public QUndoCommand {
 public:
  static constexpr int kId = 0x5ce1;
  static constexpr qint64 kMergeWindowMs = 1500;

  EditScenarioCommand(ScenarioDocument* doc, Scenario before, Scenario after, const QString& text,
                      const QString& mergeKey);
  void undo() override;
  void redo() override;
  int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ScenarioDocument* doc_;
  Scenario before_, after_;
  QString mergeKey_;
  QElapsedTimer last_;
};

}  // namespace cl::gui
