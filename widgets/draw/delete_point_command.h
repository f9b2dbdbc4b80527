// Drawing: a control point deleted (undo puts it back where it was).
#pragma once

#include <QPointF>
#include <QUndoCommand>

namespace cl::gui {

class DrawModel;

class DeletePointCommand : public QUndoCommand {
 public:
  DeletePointCommand(DrawModel* model, int index);
  void undo() override;
  void redo() override;

 private:
  DrawModel* model_;
  int index_;
  QPointF p_;
  double z_ = 0.0;
};

}  // namespace cl::gui
