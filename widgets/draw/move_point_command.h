// Drawing: a control point moved. Every mouse move of one drag pushes one of
// these; mergeWith folds them into a single undo step (same point, same drag).
#pragma once

#include <QPointF>
#include <QUndoCommand>

namespace cl::gui {

class DrawModel;

class MovePointCommand : public QUndoCommand {
 public:
  static constexpr int kId = 0xd7a9;
  MovePointCommand(DrawModel* model, int index, const QPointF& from, const QPointF& to, int dragId);
  void undo() override;
  void redo() override;
  int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  DrawModel* model_;
  int index_;
  QPointF from_, to_;
  int dragId_;
};

}  // namespace cl::gui
