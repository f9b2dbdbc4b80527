#include "draw/draw_tool.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "document/scenario_document.h"
#include "draw/add_point_command.h"
#include "draw/delete_point_command.h"
#include "draw/draw_model.h"
#include "draw/move_point_command.h"
#include "plots/xy_plot.h"

namespace cl::gui {

DrawTool::DrawTool(DrawModel* model, XyPlot* plot, ScenarioDocument* doc, QObject* parent)
    : QObject(parent), model_(model), plot_(plot), doc_(doc) {
  connect(plot_, &XyPlot::pressed, this, [this](QPointF mm, Qt::MouseButton b, Qt::KeyboardModifiers m) {
    press(mm, b, m);
  });
  connect(plot_, &XyPlot::dragged, this, [this](QPointF mm, Qt::MouseButtons) { drag(mm); });
  connect(plot_, &XyPlot::released, this, [this](QPointF) { release(); });
}

void DrawTool::setActive(bool on) {
  active_ = on;
  dragging_ = -1;
  plot_->setDrawMode(on);
}

QPointF DrawTool::snapped(const QPointF& p) const {
  if (!snap_ || grid_ <= 0) return p;
  return QPointF(std::round(p.x() / grid_) * grid_, std::round(p.y() / grid_) * grid_);
}

int DrawTool::hit(const QPointF& mm) const {
  const double tol = kHitPixels / std::max(plot_->pixelsPerMm(), 1e-12);
  int best = -1;
  double bd = tol;
  const auto& pts = model_->points();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = std::hypot(pts[i].x() - mm.x(), pts[i].y() - mm.y());
    if (d <= bd) {
      bd = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int DrawTool::insertIndex(const QPointF& mm) const {
  const auto& pts = model_->points();
  if (pts.size() < 2) return static_cast<int>(pts.size());
  int best = static_cast<int>(pts.size());
  double bd = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const QPointF a = pts[i], b = pts[i + 1], ab = b - a;
    const double l2 = QPointF::dotProduct(ab, ab);
    const double t = l2 > 0 ? std::clamp(QPointF::dotProduct(mm - a, ab) / l2, 0.0, 1.0) : 0.0;
    const QPointF q = a + t * ab;
    const double d = std::hypot(q.x() - mm.x(), q.y() - mm.y());
    if (d < bd) {
      bd = d;
      best = static_cast<int>(i) + 1;
    }
  }
  return best;
}

void DrawTool::press(const QPointF& mm, Qt::MouseButton button, Qt::KeyboardModifiers mods) {
  if (!active_) return;
  const int h = hit(mm);
  if (button == Qt::RightButton) {
    if (h >= 0) doc_->undoStack()->push(new DeletePointCommand(model_, h));
    return;
  }
  if (button != Qt::LeftButton) return;
  if (h >= 0) {
    model_->setSelected(h);
    dragging_ = h;
    dragFrom_ = model_->points()[static_cast<std::size_t>(h)];
    ++dragId_;
    return;
  }
  const QPointF p = snapped(mm);
  const int at = (mods & Qt::ShiftModifier) ? insertIndex(p) : static_cast<int>(model_->points().size());
  doc_->undoStack()->push(new AddPointCommand(model_, at, p));
  // Holding the button after adding drags the new point.
  dragging_ = at;
  dragFrom_ = p;
  ++dragId_;
}

void DrawTool::drag(const QPointF& mm) {
  if (!active_ || dragging_ < 0 || dragging_ >= static_cast<int>(model_->points().size())) return;
  const QPointF p = snapped(mm);
  if (p == model_->points()[static_cast<std::size_t>(dragging_)]) return;
  doc_->undoStack()->push(new MovePointCommand(model_, dragging_, dragFrom_, p, dragId_));
}

void DrawTool::release() { dragging_ = -1; }

void DrawTool::deleteSelected() {
  const int s = model_->selected();
  if (s >= 0) doc_->undoStack()->push(new DeletePointCommand(model_, s));
}

}  // namespace cl::gui
