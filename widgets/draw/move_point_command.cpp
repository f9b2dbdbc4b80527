#include "draw/move_point_command.h"

#include "draw/draw_model.h"

namespace cl::gui {

MovePointCommand::MovePointCommand(DrawModel* model, int index, const QPointF& from, const QPointF& to, int dragId)
    : QUndoCommand(QString("Move point %1").arg(index + 1)),
      model_(model),
      index_(index),
      from_(from),
      to_(to),
      dragId_(dragId) {}

void MovePointCommand::redo() { model_->movePoint(index_, to_); }
void MovePointCommand::undo() { model_->movePoint(index_, from_); }

bool MovePointCommand::mergeWith(const QUndoCommand* other) {
  if (other->id() != id()) return false;
  const auto* o = static_cast<const MovePointCommand*>(other);
  if (o->index_ != index_ || o->dragId_ != dragId_) return false;
  to_ = o->to_;
  return true;
}

}  // namespace cl::gui
