// PathView3D: the Qt side of the 3-D view. VTK renders into Qt's OpenGL contexts
// (PLATFORM.md, "VTK with Qt 6"): on screen through GlView, for renderImage through an
// off-screen context of our own, each with its own renderer over one shared Scene.
#include "path_view_3d.h"

#include "camera_math.h"
#include "gl_view.h"
#include "path_geometry.h"
#include "scene.h"

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

#include <QElapsedTimer>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QResizeEvent>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace cl::gui {

namespace v3 = view3d;

namespace {

constexpr double kBarPx = 170;         // right part of the viewport left to the scalar bar
constexpr double kTubeRadiusPx = 2.0;  // tube radius on screen (px at 1000 px height)
constexpr int kMaxImageSide = 16384;

// Answers VTK's questions about a Qt context: "make it current", "is it current".
class ContextLink {
 public:
  ContextLink(vtkGenericOpenGLRenderWindow* win, std::function<void()> makeCurrent,
              std::function<QOpenGLContext*()> context)
      : win_(win), makeCurrent_(std::move(makeCurrent)), context_(std::move(context)) {
    ids_.push_back(win->AddObserver(vtkCommand::WindowMakeCurrentEvent, this,
                                    &ContextLink::onMakeCurrent));
    ids_.push_back(
        win->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &ContextLink::onIsCurrent));
  }
  ~ContextLink() {
    for (const unsigned long id : ids_) {
      win_->RemoveObserver(id);
    }
  }
  ContextLink(const ContextLink&) = delete;
  ContextLink& operator=(const ContextLink&) = delete;

 private:
  void onMakeCurrent(vtkObject*, unsigned long, void*) { makeCurrent_(); }
  void onIsCurrent(vtkObject*, unsigned long, void* callData) {
    QOpenGLContext* ctx = context_();
    *static_cast<bool*>(callData) = ctx != nullptr && QOpenGLContext::currentContext() == ctx;
  }

  vtkGenericOpenGLRenderWindow* win_;
  std::function<void()> makeCurrent_;
  std::function<QOpenGLContext*()> context_;
  std::vector<unsigned long> ids_;
};

// samples: multisampling of VTK's framebuffer. Mesa's software rasteriser pays for it
// in every pixel, so the interactive view goes without and exported pictures use 4.
void prepareWindow(vtkGenericOpenGLRenderWindow* win, int samples) {
  win->SetOwnContext(false);
  win->SetFrameBlitModeToNoBlit();
  win->SetMultiSamples(samples);
  win->SetReadyForRendering(false);
}

// Renders `win` (its context is current) and copies the picture into `fbo`.
void renderInto(vtkGenericOpenGLRenderWindow* win, unsigned int fbo, int w, int h) {
  vtkOpenGLState* st = win->GetState();
  st->Reset();
  st->Push();
  win->SetReadyForRendering(true);
  win->Render();
  win->SetReadyForRendering(false);
  st->Pop();
  // VTK drew into its own framebuffer; without this blit the target stays black.
  QOpenGLExtraFunctions* f = QOpenGLContext::currentContext()->extraFunctions();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
  if (vtkOpenGLFramebufferObject* rendered = win->GetRenderFramebuffer()) {
    const int* last = rendered->GetLastSize();
    win->BlitDisplayFramebuffer(0, 0, 0, last[0], last[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT,
                                GL_LINEAR);
  }
  // Opaque alpha, or the compositor lets whatever is behind the widget show through.
  f->glDisable(GL_SCISSOR_TEST);
  f->glViewport(0, 0, w, h);
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0.F, 0.F, 0.F, 1.F);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // Leave the target bound for reading too: QOpenGLWidget::grabFramebuffer reads the
  // current read framebuffer after paintGL, which VTK may have left on its own.
  f->glBindFramebuffer(GL_FRAMEBUFFER, fbo);
}

}  // namespace

struct PathView3D::Impl final : v3::GlHost {
  // The off-screen context of renderImage (created on first use, kept for the next).
  struct Offscreen {
    QOffscreenSurface surface;
    QOpenGLContext context;
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    std::unique_ptr<ContextLink> link;
    bool ready = false;
  };

  PathView3D* q;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  std::unique_ptr<ContextLink> link;
  std::unique_ptr<Offscreen> off;
  v3::Scene scene;  // after the windows: it detaches from them when destroyed
  v3::PathGeometry geom;
  v3::DecimationSettings settings;
  v3::PolylineOut refOut, actOut;
  v3::GlView* gl = nullptr;
  QTimer redecimate;

  Preset preset = Preset::Isometric;
  bool cameraSet = false;
  bool autoFit = true;  // the camera is a fit, not the user's: refit when resized
  bool micro = true;  // one unit for the contour error everywhere: µm
  bool glReady = false;
  int vw = 0, vh = 0;  // viewport in device pixels
  v3::CameraPose decimatedAt;
  int decimatedH = 0;
  double frameMs = 0.0;

  explicit Impl(PathView3D* owner) : q(owner) {
    prepareWindow(window, 0);
    interactor->SetRenderWindow(window);
    interactor->SetInteractorStyle(style);
    // Renders happen in paintGL only: a camera move asks Qt for a repaint.
    interactor->EnableRenderOff();
    interactor->AddObserver(vtkCommand::RenderEvent, this, &Impl::onRenderRequest);
    gl = new v3::GlView(*this, owner);
    gl->setFormat(defaultSurfaceFormat());
    link = std::make_unique<ContextLink>(
        window,
        [this] {
          // QOpenGLWidget::makeCurrent also binds the widget's framebuffer behind
          // VTK's state cache, after which VTK attaches its buffers to Qt's FBO; VTK
          // only asks while rendering in paintGL, where the context is current.
          if (QOpenGLContext::currentContext() != gl->context()) {
            gl->makeCurrent();
          }
        },
        [this] { return gl->context(); });
    scene.attach(window);
    interactor->Initialize();
    redecimate.setSingleShot(true);
    redecimate.setInterval(150);
    QObject::connect(&redecimate, &QTimer::timeout, owner, [this] {
      rebuild();
      gl->update();
    });
  }

  ~Impl() override {
    if (off) {
      if (off->ready && off->context.makeCurrent(&off->surface)) {
        off->window->Finalize();
        off->context.doneCurrent();
      }
      scene.detach(off->window);
      off.reset();
    }
    if (glReady) {
      gl->makeCurrent();
      window->Finalize();
      gl->doneCurrent();
    }
    scene.detach(window);
    link.reset();
    delete gl;
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void onRenderRequest(vtkObject*, unsigned long, void*) { gl->update(); }

  // Viewport used for fitting and decimation before the widget has a size of its own.
  int viewW() const { return vw > 0 ? vw : std::max(q->width(), 320); }
  int viewH() const { return vh > 0 ? vh : std::max(q->height(), 240); }

  v3::CameraPose fit(const v3::Vec3& dir, const v3::Vec3& up, int w, int h) const {
    // Room for the tick labels and titles (left, below) and the scalar bar (right).
    const double s = std::max(1.0, h / 1000.0);
    v3::ViewportMargins m;
    m.left = 95 * s;
    m.bottom = 80 * s;
    m.top = 30 * s;
    m.right = kBarPx * s;
    return v3::fitPoseInViewport(dir, up, geom.bounds(), w, h, m);
  }

  void applyPreset() {
    const v3::PresetAxes a = v3::presetAxes(preset);
    scene.setPose(fit(a.dir, a.up, viewW(), viewH()));
    cameraSet = !geom.empty();
    autoFit = true;
  }

  // Fits the data again along the current direction of view.
  void refit() {
    const v3::CameraPose now = scene.pose();
    scene.setPose(fit(v3::viewDirection(now), now.up, viewW(), viewH()));
    cameraSet = !geom.empty();
    autoFit = true;
  }

  double tubeRadius(const v3::ViewWindow& w, int h) const {
    return kTubeRadiusPx * std::max(1.0, h / 1000.0) * w.mmPerPixel;
  }

  // Decimates for a viewport of w x h pixels at the current camera and hands the result
  // to the scene.
  void rebuildFor(int w, int h) {
    const v3::CameraPose pose = scene.pose();
    const v3::ViewWindow win = v3::viewWindow(pose, w, h);
    geom.decimate(win, settings, refOut, actOut);
    scene.setGeometry(refOut, actOut, tubeRadius(win, h));
    scene.setBounds(geom.bounds());
  }

  void rebuild() {
    rebuildFor(viewW(), viewH());
    decimatedAt = scene.pose();
    decimatedH = viewH();
  }

  // After the camera moved: keep the tube a constant width on screen at once, and
  // decimate again (a little later, once the motion settles) when the scale or the
  // part of space on screen changed a lot since the last decimation.
  void cameraMoved() {
    const v3::CameraPose p = scene.pose();
    const v3::ViewWindow w = v3::viewWindow(p, viewW(), viewH());
    scene.setTubeRadius(tubeRadius(w, viewH()));
    const double ratio = p.parallelScale / std::max(decimatedAt.parallelScale, 1e-12);
    const v3::Vec3 d0 = v3::viewDirection(decimatedAt), d1 = v3::viewDirection(p);
    const double turn = d0[0] * d1[0] + d0[1] * d1[1] + d0[2] * d1[2];
    double shift2 = 0;
    for (int k = 0; k < 3; ++k) {
      shift2 += (p.focal[k] - decimatedAt.focal[k]) * (p.focal[k] - decimatedAt.focal[k]);
    }
    if (ratio > 1.5 || ratio < 1 / 1.5 || turn < 0.985 ||
        std::sqrt(shift2) > 0.5 * p.parallelScale || decimatedH != viewH()) {
      redecimate.start();
    }
    autoFit = false;
    emit q->cameraChanged();
  }

  // --- GlHost ---
  void glInitialized() override {
    window->OpenGLInitContext();
    glReady = true;
  }

  void glResized(int w, int h) override {
    vw = w;
    vh = h;
    interactor->UpdateSize(w, h);
    window->SetSize(w, h);
    // A fitted view (data set before the widget had its final size) fits again.
    if (autoFit && cameraSet) {
      refit();
    }
    if (!geom.empty()) {
      redecimate.start();
    }
  }

  void glPaint(unsigned int fbo, int w, int h) override {
    QElapsedTimer t;
    t.start();
    scene.prepareRender();
    renderInto(window, fbo, w, h);
    frameMs = static_cast<double>(t.nsecsElapsed()) * 1e-6;
  }

  void glPointer(Action a, Button b, int x, int y, bool ctrl, bool shift) override {
    interactor->SetEventInformation(x, y, ctrl ? 1 : 0, shift ? 1 : 0);
    unsigned long ev = vtkCommand::MouseMoveEvent;
    switch (a) {
      case Action::Press:
        ev = b == Button::Left     ? vtkCommand::LeftButtonPressEvent
             : b == Button::Middle ? vtkCommand::MiddleButtonPressEvent
                                   : vtkCommand::RightButtonPressEvent;
        break;
      case Action::Release:
        ev = b == Button::Left     ? vtkCommand::LeftButtonReleaseEvent
             : b == Button::Middle ? vtkCommand::MiddleButtonReleaseEvent
                                   : vtkCommand::RightButtonReleaseEvent;
        break;
      case Action::Move:
        break;
      case Action::WheelForward:
        ev = vtkCommand::MouseWheelForwardEvent;
        break;
      case Action::WheelBackward:
        ev = vtkCommand::MouseWheelBackwardEvent;
        break;
    }
    const v3::CameraPose before = scene.pose();
    interactor->InvokeEvent(ev, nullptr);
    const v3::CameraPose after = scene.pose();
    if (after.position != before.position || after.focal != before.focal ||
        after.up != before.up || after.parallelScale != before.parallelScale) {
      cameraMoved();
    }
  }

  void glKey(int key) override {
    switch (key) {
      case Qt::Key_R:
        q->resetCamera();
        break;
      case Qt::Key_1:
        q->setPreset(Preset::XY);
        break;
      case Qt::Key_2:
        q->setPreset(Preset::XZ);
        break;
      case Qt::Key_3:
        q->setPreset(Preset::YZ);
        break;
      case Qt::Key_4:
        q->setPreset(Preset::Isometric);
        break;
      default:
        break;
    }
  }

  bool ensureOffscreen() {
    if (off) {
      return off->ready;
    }
    off = std::make_unique<Offscreen>();
    off->surface.setFormat(defaultSurfaceFormat());
    off->surface.create();
    off->context.setFormat(defaultSurfaceFormat());
    if (!off->surface.isValid() || !off->context.create() ||
        !off->context.makeCurrent(&off->surface)) {
      return false;
    }
    Offscreen* o = off.get();
    prepareWindow(o->window, 4);
    o->link = std::make_unique<ContextLink>(
        o->window,
        [o] {
          if (QOpenGLContext::currentContext() != &o->context) {
            o->context.makeCurrent(&o->surface);
          }
        },
        [o] { return &o->context; });
    o->window->OpenGLInitContext();
    scene.attach(o->window);
    o->ready = true;
    return true;
  }

  QImage renderOffscreen(const QSize& size) {
    const int w = size.width(), h = size.height();
    if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide || !ensureOffscreen() ||
        !off->context.makeCurrent(&off->surface)) {
      return {};
    }
    if (!cameraSet && !geom.empty()) {
      applyPreset();
    } else if (autoFit && cameraSet && !glReady) {
      // A widget that was never shown gets no resize events: fit to its size now.
      refit();
    }
    // What the widget shows stays in the picture: widen the view when the picture is
    // narrower than the widget.
    const v3::CameraPose keep = scene.pose();
    const double aspectView = static_cast<double>(viewW()) / viewH();
    const double aspectImage = static_cast<double>(w) / h;
    v3::CameraPose p = keep;
    p.parallelScale *= std::max(1.0, aspectView / aspectImage);
    scene.setPose(p);
    rebuildFor(w, h);
    off->window->SetSize(w, h);
    scene.prepareRender();
    QOpenGLFramebufferObject target(w, h);
    QImage img;
    if (target.isValid()) {
      renderInto(off->window, target.handle(), w, h);
      img = target.toImage(true);
    }
    off->context.doneCurrent();
    scene.setPose(keep);
    rebuild();
    gl->update();
    return img.convertToFormat(QImage::Format_RGB32);
  }
};

PathView3D::PathView3D(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>(this)) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(d_->gl);
  d_->scene.setErrorScale(0.0, false);
}

PathView3D::~PathView3D() = default;

QSurfaceFormat PathView3D::defaultSurfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setRedBufferSize(8);
  f.setGreenBufferSize(8);
  f.setBlueBufferSize(8);
  f.setAlphaBufferSize(8);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(0);
  f.setSamples(0);  // VTK multisamples its own framebuffer
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  return f;
}

void PathView3D::setData(const View3DData& in) {
  d_->geom.setData(in);
  d_->scene.setErrorScale(d_->geom.errorMax(), d_->micro);
  if (!d_->cameraSet) {
    d_->applyPreset();
  }
  d_->rebuild();
  d_->gl->update();
}

void PathView3D::setMagnification(double m) {
  d_->geom.setMagnification(m);
  d_->rebuild();
  d_->gl->update();
}

void PathView3D::setMicrometres(bool on) {
  d_->micro = on;
  d_->scene.setErrorScale(d_->geom.errorMax(), on);
  d_->gl->update();
}

void PathView3D::setPreset(Preset p) {
  d_->preset = p;
  d_->applyPreset();
  d_->rebuild();
  d_->gl->update();
  emit cameraChanged();
}

void PathView3D::resetCamera() {
  d_->refit();
  d_->rebuild();
  d_->gl->update();
  emit cameraChanged();
}

QImage PathView3D::renderImage(const QSize& size) { return d_->renderOffscreen(size); }

bool PathView3D::saveScreenshot(const QString& file, const QSize& size) {
  const QImage img = renderImage(size);
  return !img.isNull() && img.save(file, "PNG");
}

PathView3D::Camera PathView3D::camera() const {
  const v3::CameraPose p = d_->scene.pose();
  return {p.position, p.focal, p.up, p.parallelScale};
}

void PathView3D::setCamera(const Camera& c) {
  v3::CameraPose p;
  p.position = c.position;
  p.focal = c.focalPoint;
  p.up = c.viewUp;
  p.parallelScale = c.parallelScale > 0 ? c.parallelScale : 1.0;
  d_->scene.setPose(p);
  d_->cameraSet = true;
  d_->autoFit = false;
  d_->rebuild();
  d_->gl->update();
  emit cameraChanged();
}

std::array<double, 3> PathView3D::viewDirection() const {
  return v3::viewDirection(d_->scene.pose());
}

double PathView3D::magnification() const { return d_->geom.magnification(); }
bool PathView3D::micrometres() const { return d_->micro; }
std::size_t PathView3D::sampleCount() const { return d_->geom.samples(); }
std::size_t PathView3D::displayedPointCount() const { return d_->scene.tubeInputPoints(); }
double PathView3D::lastFrameMs() const { return d_->frameMs; }

void PathView3D::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  // Before the first paint the GL surface has no size of its own and the view is
  // fitted to this widget's size (renderImage of a widget never shown uses it too).
  if (!d_->glReady && d_->autoFit && d_->cameraSet) {
    d_->refit();
    d_->rebuild();
  }
}

}  // namespace cl::gui
