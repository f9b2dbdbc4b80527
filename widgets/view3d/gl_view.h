// The OpenGL surface of the 3-D view: a QOpenGLWidget that knows nothing of VTK. It
// hands its life cycle (context ready, resize, paint) and the user's mouse and keys to
// a host, which owns the vtkGenericOpenGLRenderWindow (see PLATFORM.md, "VTK with
// Qt 6": Debian's VTK Qt module is Qt 5 only, so VTK renders into Qt's context).
#pragma once

#include <QOpenGLWidget>

namespace cl::gui::view3d {

class GlHost {
 public:
  enum class Button { Left, Middle, Right };
  enum class Action { Press, Release, Move, WheelForward, WheelBackward };

  virtual ~GlHost() = default;
  virtual void glInitialized() = 0;
  virtual void glResized(int widthPx, int heightPx) = 0;  // device pixels
  virtual void glPaint(unsigned int targetFbo, int widthPx, int heightPx) = 0;
  // Position in device pixels with y up (VTK's convention).
  virtual void glPointer(Action a, Button b, int x, int y, bool ctrl, bool shift) = 0;
  virtual void glKey(int qtKey) = 0;
};

class GlView final : public QOpenGLWidget {
 public:
  GlView(GlHost& host, QWidget* parent);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  void pointer(GlHost::Action a, QMouseEvent* e);
  GlHost& host_;
  GlHost::Button held_ = GlHost::Button::Left;
};

}  // namespace cl::gui::view3d
