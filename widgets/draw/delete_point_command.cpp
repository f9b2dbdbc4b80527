#include "draw/delete_point_command.h"

#include "draw/draw_model.h"

namespace cl::gui {

DeletePointCommand::DeletePointCommand(DrawModel* model, int index)
    : QUndoCommand(QString("Delete point %1").arg(index + 1)), model_(model), index_(index) {
  if (index >= 0 && index < static_cast<int>(model->points().size()))
    p_ = model->points()[static_cast<std::size_t>(index)];
  z_ = model->zAt(index);
}

void DeletePointCommand::redo() { model_->removePoint(index_); }
void DeletePointCommand::undo() {
  model_->insertPoint(index_, p_, z_);
  model_->setSelected(index_);
}

}  // namespace cl::gui
