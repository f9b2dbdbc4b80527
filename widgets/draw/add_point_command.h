// Drawing: a control point added at `index`.
#pragma once

#include <QPointF>
#include <QUndoCommand>

namespace cl::gui {

class DrawModel;

class AddPointCommand : public QUndoCommand {
 public:
  AddPointCommand(DrawModel* model, int index, const QPointF& p);
  void undo() override;
  void redo() override;

 private:
  DrawModel* model_;
  int index_;
  QPointF p_;
};

}  // namespace cl::gui
