#include "draw/add_point_command.h"

#include "draw/draw_model.h"

namespace cl::gui {

AddPointCommand::AddPointCommand(DrawModel* model, int index, const QPointF& p)
    : QUndoCommand(QString("Add point %1").arg(index + 1)), model_(model), index_(index), p_(p) {}

void AddPointCommand::redo() { model_->insertPoint(index_, p_); }
void AddPointCommand::undo() { model_->removePoint(index_); }

}  // namespace cl::gui
