// Mouse handling of the drawing mode on the XY plot: a click on empty space adds a
// control point at the end (Shift: inserts it into the nearest segment), a
// press on a point selects it and dragging moves it, a right click or Delete
// removes the selected point. Positions snap to a grid when snapping is on.
// Every change is a command on the document's undo stack.
#pragma once

#include <QObject>
#include <QPointF>

namespace cl::gui {

class DrawModel;
class XyPlot;
class ScenarioDocument;

class DrawTool : public QObject {
  Q_OBJECT
 public:
  static constexpr double kHitPixels = 9.0;

  DrawTool(DrawModel* model, XyPlot* plot, ScenarioDocument* doc, QObject* parent = nullptr);

  void setActive(bool on);
  bool active() const { return active_; }
  void setSnap(bool on) { snap_ = on; }
  void setGrid(double mm) { grid_ = mm > 0 ? mm : grid_; }
  double grid() const { return grid_; }
  QPointF snapped(const QPointF& p) const;

  // The same actions the mouse triggers, in plot millimetres (tests use them).
  void press(const QPointF& mm, Qt::MouseButton button, Qt::KeyboardModifiers mods = Qt::NoModifier);
  void drag(const QPointF& mm);
  void release();
  void deleteSelected();

 private:
  int hit(const QPointF& mm) const;
  int insertIndex(const QPointF& mm) const;

  DrawModel* model_;
  XyPlot* plot_;
  ScenarioDocument* doc_;
  bool active_ = false;
  bool snap_ = true;
  double grid_ = 1.0;
  int dragging_ = -1;
  int dragId_ = 0;
  QPointF dragFrom_;
};

}  // namespace cl::gui
