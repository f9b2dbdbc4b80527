#include "gl_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace cl::gui::view3d {

GlView::GlView(GlHost& host, QWidget* parent) : QOpenGLWidget(parent), host_(host) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(120, 90);
}

void GlView::initializeGL() { host_.glInitialized(); }

void GlView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  host_.glResized(static_cast<int>(std::lround(w * dpr)), static_cast<int>(std::lround(h * dpr)));
}

void GlView::paintGL() {
  const double dpr = devicePixelRatioF();
  host_.glPaint(defaultFramebufferObject(), static_cast<int>(std::lround(width() * dpr)),
                static_cast<int>(std::lround(height() * dpr)));
}

void GlView::pointer(GlHost::Action a, QMouseEvent* e) {
  const double dpr = devicePixelRatioF();
  const QPointF p = e->position();
  const int hPx = static_cast<int>(std::lround(height() * dpr));
  const int x = static_cast<int>(std::lround(p.x() * dpr));
  const int y = hPx - 1 - static_cast<int>(std::lround(p.y() * dpr));
  const auto mods = e->modifiers();
  host_.glPointer(a, held_, x, y, mods.testFlag(Qt::ControlModifier),
                  mods.testFlag(Qt::ShiftModifier));
}

void GlView::mousePressEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton:
      held_ = GlHost::Button::Left;
      break;
    case Qt::MiddleButton:
      held_ = GlHost::Button::Middle;
      break;
    case Qt::RightButton:
      held_ = GlHost::Button::Right;
      break;
    default:
      return;
  }
  setFocus(Qt::MouseFocusReason);
  pointer(GlHost::Action::Press, e);
  e->accept();
}

void GlView::mouseReleaseEvent(QMouseEvent* e) {
  pointer(GlHost::Action::Release, e);
  e->accept();
}

void GlView::mouseMoveEvent(QMouseEvent* e) {
  pointer(GlHost::Action::Move, e);
  e->accept();
}

void GlView::wheelEvent(QWheelEvent* e) {
  const int dy = e->angleDelta().y();
  if (dy == 0) {
    e->ignore();
    return;
  }
  const double dpr = devicePixelRatioF();
  const QPointF p = e->position();
  const int hPx = static_cast<int>(std::lround(height() * dpr));
  const int x = static_cast<int>(std::lround(p.x() * dpr));
  const int y = hPx - 1 - static_cast<int>(std::lround(p.y() * dpr));
  // One VTK wheel step per 120 units (one notch); smooth touchpads send less and
  // still zoom a step when the sign is clear.
  const int steps = std::max(1, std::abs(dy) / 120);
  const auto a = dy > 0 ? GlHost::Action::WheelForward : GlHost::Action::WheelBackward;
  for (int i = 0; i < steps; ++i) {
    host_.glPointer(a, GlHost::Button::Middle, x, y, false, false);
  }
  e->accept();
}

void GlView::keyPressEvent(QKeyEvent* e) {
  host_.glKey(e->key());
  QOpenGLWidget::keyPressEvent(e);
}

}  // namespace cl::gui::view3d
