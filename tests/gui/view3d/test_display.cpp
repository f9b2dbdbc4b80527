// Display tests of the 3-D view (need an X server with OpenGL: run under xvfb-run).
// They render real pictures and look where the path must be: the tube has the colour
// of its contour error there, the background is light, mouse drags move the camera and
// presets look along the expected axes. Set CONTOURLAB_VIEW3D_PNG_DIR to keep the PNGs.
#include "colormap.h"
#include "path_view_3d.h"
#include "view3d_test_data.h"

#include <QApplication>
#include <QColor>
#include <QDir>
#include <QImage>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <cmath>
#include <optional>

using cl::gui::PathView3D;
using cl::gui::View3DData;
namespace vt = cl::gui::view3d_test;

namespace {

using Vec3 = std::array<double, 3>;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// Pixel of a world point in an image rendered with camera c (parallel projection).
QPointF project(const PathView3D::Camera& c, const Vec3& p, const QSize& img) {
  const Vec3 dir = unit({c.focalPoint[0] - c.position[0], c.focalPoint[1] - c.position[1],
                         c.focalPoint[2] - c.position[2]});
  const Vec3 right = unit(cross(dir, c.viewUp));
  const Vec3 up = cross(right, dir);
  const Vec3 q{p[0] - c.focalPoint[0], p[1] - c.focalPoint[1], p[2] - c.focalPoint[2]};
  const double mmPerPx = 2 * c.parallelScale / img.height();
  return {img.width() / 2.0 + dot(q, right) / mmPerPx, img.height() / 2.0 - dot(q, up) / mmPerPx};
}

int hueOf(const cl::gui::view3d::Rgb& c) { return QColor::fromRgbF(c.r, c.g, c.b).hsvHue(); }

int hueDistance(int a, int b) {
  const int d = std::abs(a - b) % 360;
  return std::min(d, 360 - d);
}

// A saturated pixel of hue `hue` (±20°) within `radius` px of `at`, if there is one.
std::optional<QRgb> findHue(const QImage& img, QPointF at, int hue, int radius) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const QPoint p(static_cast<int>(std::lround(at.x())) + dx,
                     static_cast<int>(std::lround(at.y())) + dy);
      if (!img.rect().contains(p)) {
        continue;
      }
      const QColor c = img.pixelColor(p);
      if (c.hsvSaturation() > 90 && c.value() > 60 && hueDistance(c.hsvHue(), hue) <= 20) {
        return c.rgb();
      }
    }
  }
  return std::nullopt;
}

void keep(const QImage& img, const QString& name) {
  const QString dir = qEnvironmentVariable("CONTOURLAB_VIEW3D_PNG_DIR");
  if (!dir.isEmpty()) {
    QDir().mkpath(dir);
    img.save(dir + "/" + name + ".png");
  }
}

void sendMouse(QWidget* w, QEvent::Type t, QPoint p, Qt::MouseButton b, Qt::MouseButtons bs,
               Qt::KeyboardModifiers mods = Qt::NoModifier) {
  QMouseEvent ev(t, QPointF(p), w->mapToGlobal(QPointF(p)), b, bs, mods);
  QCoreApplication::sendEvent(w, &ev);
}

void drag(QWidget* w, Qt::MouseButton b, QPoint from, QPoint to,
          Qt::KeyboardModifiers mods = Qt::NoModifier) {
  sendMouse(w, QEvent::MouseButtonPress, from, b, b, mods);
  for (int i = 1; i <= 10; ++i) {
    sendMouse(w, QEvent::MouseMove, from + (to - from) * i / 10, Qt::NoButton, b, mods);
  }
  sendMouse(w, QEvent::MouseButtonRelease, to, b, Qt::NoButton, mods);
}

}  // namespace

class View3DDisplayTest : public QObject {
  Q_OBJECT

 private slots:
  void tubeHasErrorColoursWherePathIs();
  void backgroundIsLightAndScalarBarShown();
  void micrometresChangesOnlyTheScalarBar();
  void liveUpdateKeepsCamera();
  void presetsLookAlongAxes();
  void mouseDragsMoveCamera();
  void widgetPaintsOnScreen();
  void millionSamplesAreDecimated();
  void badImageSizeGivesNullImage();
  void fittedViewFollowsResize();
  void emptyAndMalformedDataRender();
};

void View3DDisplayTest::tubeHasErrorColoursWherePathIs() {
  vt::HelixSpec h;
  PathView3D view;
  view.resize(800, 600);
  view.setMagnification(100);
  view.setData(vt::helixData(h));
  for (auto preset : {PathView3D::Preset::XY, PathView3D::Preset::Isometric}) {
    view.setPreset(preset);
    const QImage img = view.renderImage(QSize(800, 600));
    QVERIFY(!img.isNull());
    QCOMPARE(img.size(), QSize(800, 600));
    keep(img, preset == PathView3D::Preset::XY ? "helix_xy" : "helix_iso");
    const auto cam = view.camera();
    // Where the magnified tool path is drawn: nearest + M (actual - nearest).
    for (double u : {0.03, 0.5, 0.97}) {
      const Vec3 n = vt::helixPoint(h, u);
      const Vec3 a = vt::helixActual(h, u);
      const Vec3 shown{n[0] + 100 * (a[0] - n[0]), n[1] + 100 * (a[1] - n[1]),
                       n[2] + 100 * (a[2] - n[2])};
      const int hue = hueOf(cl::gui::view3d::errorColour(vt::helixError(h, u) / h.errMax));
      const QPointF px = project(cam, shown, img.size());
      QVERIFY2(img.rect().contains(px.toPoint()), "path point outside the picture");
      QVERIFY2(findHue(img, px, hue, 3).has_value(),
               qPrintable(QString("no tube of hue %1 at u=%2 (%3, %4)")
                              .arg(hue)
                              .arg(u)
                              .arg(px.x())
                              .arg(px.y())));
    }
  }
  // The centre of the helix is empty in the XY view: no tube colour there.
  view.setPreset(PathView3D::Preset::XY);
  const QImage img = view.renderImage(QSize(800, 600));
  const QPointF centre = project(view.camera(), {0, 0, 0}, img.size());
  const QColor c = img.pixelColor(centre.toPoint());
  QVERIFY2(c.hsvSaturation() < 60, "tube colour found where there is no path");
}

void View3DDisplayTest::backgroundIsLightAndScalarBarShown() {
  vt::HelixSpec h;
  PathView3D view;
  view.resize(800, 600);
  view.setData(vt::helixData(h));
  const QImage img = view.renderImage(QSize(800, 600));
  QVERIFY(!img.isNull());
  // Light, opaque background in all four corners (not black, not transparent).
  for (QPoint p : {QPoint(2, 2), QPoint(797, 2), QPoint(2, 597), QPoint(797, 597)}) {
    const QColor c = img.pixelColor(p);
    QVERIFY2(c.lightness() > 200, qPrintable(QString("dark corner %1").arg(c.name())));
    QCOMPARE(c.alpha(), 255);
  }
  // The scalar bar on the right shows both ends of the colour scale.
  const QImage bar = img.copy(QRect(630, 0, 170, 600));
  const int low = hueOf(cl::gui::view3d::errorColour(0.0));
  const int high = hueOf(cl::gui::view3d::errorColour(1.0));
  bool sawLow = false, sawHigh = false;
  for (int y = 0; y < bar.height(); ++y) {
    for (int x = 0; x < bar.width(); ++x) {
      const QColor c = bar.pixelColor(x, y);
      if (c.hsvSaturation() > 150) {
        sawLow = sawLow || hueDistance(c.hsvHue(), low) < 8;
        sawHigh = sawHigh || hueDistance(c.hsvHue(), high) < 8;
      }
    }
  }
  QVERIFY(sawLow);
  QVERIFY(sawHigh);
}

void View3DDisplayTest::micrometresChangesOnlyTheScalarBar() {
  PathView3D view;
  view.resize(800, 600);
  view.setData(vt::helixData({}));
  view.setPreset(PathView3D::Preset::XZ);
  // One unit for the contour error everywhere (issue 17): µm unless asked otherwise.
  QVERIFY(view.micrometres());
  const QImage um = view.renderImage(QSize(800, 600));
  view.setMicrometres(false);
  QVERIFY(!view.micrometres());
  const QImage mm = view.renderImage(QSize(800, 600));
  keep(um, "helix_xz_um");
  QVERIFY(mm != um);
  // The path and the axes are where they were: the left half is unchanged.
  QCOMPARE(mm.copy(0, 0, 400, 600), um.copy(0, 0, 400, 600));
}

void View3DDisplayTest::liveUpdateKeepsCamera() {
  vt::HelixSpec h;
  PathView3D view;
  view.resize(800, 600);
  view.setData(vt::helixData(h));
  view.setPreset(PathView3D::Preset::YZ);
  const auto cam = view.camera();
  h.errMax = 0.02;  // a re-simulation with twice the error
  view.setData(vt::helixData(h));
  const auto cam2 = view.camera();
  QCOMPARE(cam2.position, cam.position);
  QCOMPARE(cam2.focalPoint, cam.focalPoint);
  QCOMPARE(cam2.parallelScale, cam.parallelScale);
  QCOMPARE(view.sampleCount(), h.samples);
}

void View3DDisplayTest::presetsLookAlongAxes() {
  PathView3D view;
  view.resize(800, 600);
  view.setData(vt::helixData({}));
  QSignalSpy spy(&view, &PathView3D::cameraChanged);
  const double s = 1 / std::sqrt(3.0);
  struct Case {
    PathView3D::Preset p;
    Vec3 dir, up;
  };
  for (const Case& c : {Case{PathView3D::Preset::XY, {0, 0, -1}, {0, 1, 0}},
                        Case{PathView3D::Preset::XZ, {0, 1, 0}, {0, 0, 1}},
                        Case{PathView3D::Preset::YZ, {-1, 0, 0}, {0, 0, 1}},
                        Case{PathView3D::Preset::Isometric, {-s, s, -s}, {-1 / std::sqrt(6.0), 1 / std::sqrt(6.0), 2 / std::sqrt(6.0)}}}) {
    view.setPreset(c.p);
    const Vec3 d = view.viewDirection();
    const Vec3 up = view.camera().viewUp;
    for (int k = 0; k < 3; ++k) {
      QVERIFY(std::abs(d[k] - c.dir[k]) < 1e-9);
      QVERIFY(std::abs(up[k] - c.up[k]) < 1e-9);
    }
  }
  QCOMPARE(spy.count(), 4);
  // Reset after zooming: the same framing as the preset gave.
  view.setPreset(PathView3D::Preset::XY);
  const double fitted = view.camera().parallelScale;
  auto cam = view.camera();
  cam.parallelScale *= 0.1;
  view.setCamera(cam);
  view.resetCamera();
  QVERIFY(std::abs(view.camera().parallelScale - fitted) < 1e-9 * fitted);
}

void View3DDisplayTest::mouseDragsMoveCamera() {
  PathView3D view;
  view.resize(640, 480);
  view.setData(vt::helixData({}));
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  auto* gl = view.findChild<QOpenGLWidget*>();
  QVERIFY(gl != nullptr);
  QSignalSpy spy(&view, &PathView3D::cameraChanged);

  // Left drag orbits: the direction of projection turns.
  const Vec3 d0 = view.viewDirection();
  drag(gl, Qt::LeftButton, QPoint(320, 240), QPoint(420, 240));
  const Vec3 d1 = view.viewDirection();
  QVERIFY2(dot(d0, d1) < 0.95, "left drag did not orbit");
  QVERIFY(spy.count() > 0);

  // Middle drag pans: same direction, the focal point moves.
  const auto c1 = view.camera();
  drag(gl, Qt::MiddleButton, QPoint(320, 240), QPoint(320, 300));
  const auto c2 = view.camera();
  QVERIFY(dot(view.viewDirection(), d1) > 1 - 1e-9);
  QVERIFY(c2.focalPoint != c1.focalPoint);

  // The wheel zooms in (forward) and out (backward).
  const double s0 = view.camera().parallelScale;
  QWheelEvent in(QPointF(320, 240), gl->mapToGlobal(QPointF(320, 240)), QPoint(), QPoint(0, 120),
                 Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(gl, &in);
  const double s1 = view.camera().parallelScale;
  QVERIFY(s1 < s0);
  QWheelEvent out(QPointF(320, 240), gl->mapToGlobal(QPointF(320, 240)), QPoint(),
                  QPoint(0, -120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(gl, &out);
  QVERIFY(view.camera().parallelScale > s1);

  // Right drag upwards zooms in too.
  const double s2 = view.camera().parallelScale;
  drag(gl, Qt::RightButton, QPoint(320, 300), QPoint(320, 200));
  QVERIFY(view.camera().parallelScale < s2);

  // Key 1 = XY preset.
  QTest::keyClick(gl, Qt::Key_1);
  QVERIFY(std::abs(view.viewDirection()[2] + 1) < 1e-9);
}

void View3DDisplayTest::widgetPaintsOnScreen() {
  vt::HelixSpec h;
  PathView3D view;
  view.resize(640, 480);
  view.setMagnification(100);
  view.setData(vt::helixData(h));
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  auto* gl = view.findChild<QOpenGLWidget*>();
  QVERIFY(gl != nullptr);
  view.setPreset(PathView3D::Preset::XY);
  // grabFramebuffer runs paintGL: VTK's picture must arrive in Qt's framebuffer.
  const QImage shot = gl->grabFramebuffer();
  keep(shot, "widget_xy");
  QVERIFY(!shot.isNull());
  QVERIFY(shot.pixelColor(3, 3).lightness() > 200);
  const auto cam = view.camera();
  const Vec3 n = vt::helixPoint(h, 0.5);
  const Vec3 a = vt::helixActual(h, 0.5);
  const Vec3 shown{n[0] + 100 * (a[0] - n[0]), n[1] + 100 * (a[1] - n[1]), n[2] + 100 * (a[2] - n[2])};
  const int hue = hueOf(cl::gui::view3d::errorColour(0.5));
  QVERIFY(findHue(shot, project(cam, shown, shot.size()), hue, 3).has_value());
  QVERIFY(view.lastFrameMs() > 0);
}

void View3DDisplayTest::millionSamplesAreDecimated() {
  vt::HelixSpec h;
  h.samples = 1'000'000;
  h.turns = 20;
  PathView3D view;
  view.resize(800, 600);
  view.setMagnification(50);
  view.setData(vt::helixData(h));
  QCOMPARE(view.sampleCount(), h.samples);
  // Screen-space decimation at 1/4 pixel: a chord of length L on a circle of radius R
  // deviates L^2 / (8 R), so the helix needs at least arc / sqrt(8 R tol) points, and
  // Douglas-Peucker should not need many times more.
  const double mmPerPx = 2 * view.camera().parallelScale / 600;
  const double tol = 0.25 * mmPerPx;
  const double rMax = h.radius + 50 * h.errMax;
  const double arc = h.turns * std::hypot(2 * M_PI * rMax, h.pitch);
  const double atLeast = arc / std::sqrt(8 * rMax * tol);
  const auto kept = static_cast<double>(view.displayedPointCount());
  QVERIFY2(kept >= 0.95 * atLeast && kept <= 4 * atLeast + 100,
           qPrintable(QString("%1 points, bound %2").arg(kept).arg(atLeast)));
  const QImage img = view.renderImage(QSize(800, 600));
  keep(img, "helix_1M_iso");
  const auto cam = view.camera();
  const Vec3 n = vt::helixPoint(h, 0.97);
  const Vec3 a = vt::helixActual(h, 0.97);
  const Vec3 shown{n[0] + 50 * (a[0] - n[0]), n[1] + 50 * (a[1] - n[1]), n[2] + 50 * (a[2] - n[2])};
  const int hue = hueOf(cl::gui::view3d::errorColour(0.97));
  QVERIFY(findHue(img, project(cam, shown, img.size()), hue, 3).has_value());
}

void View3DDisplayTest::fittedViewFollowsResize() {
  vt::HelixSpec h;
  PathView3D view;
  view.resize(300, 600);  // tall and narrow: the width limits the fit
  view.setData(vt::helixData(h));
  view.setPreset(PathView3D::Preset::XY);
  const double narrow = view.camera().parallelScale;
  view.resize(1200, 600);  // wide: the height limits now, the path gets bigger
  // (A widget never shown gets its resize event late: the picture fits it anyway.)
  const QImage img = view.renderImage(QSize(1200, 600));
  const double wide = view.camera().parallelScale;
  QVERIFY2(wide < 0.7 * narrow, qPrintable(QString("%1 vs %2").arg(wide).arg(narrow)));
  // Every sample of the path is inside the picture at the new size.
  const auto cam = view.camera();
  for (int i = 0; i <= 20; ++i) {
    QVERIFY(img.rect().contains(project(cam, vt::helixActual(h, i / 20.0), img.size()).toPoint()));
  }
  // Once the user has moved the camera, a resize leaves it alone.
  auto c = view.camera();
  c.parallelScale *= 0.5;
  view.setCamera(c);
  view.resize(900, 600);
  view.renderImage(QSize(900, 600));
  QCOMPARE(view.camera().parallelScale, c.parallelScale);
}

void View3DDisplayTest::badImageSizeGivesNullImage() {
  PathView3D view;
  view.setData(vt::helixData({}));
  QVERIFY(view.renderImage(QSize(0, 100)).isNull());
  QVERIFY(view.renderImage(QSize(100, -1)).isNull());
  QVERIFY(view.renderImage(QSize(100000, 100)).isNull());
  QVERIFY(!view.saveScreenshot("/nonexistent-dir/x.png", QSize(200, 100)));
}

void View3DDisplayTest::emptyAndMalformedDataRender() {
  PathView3D view;
  view.resize(400, 300);
  // Nothing yet: still a picture (background and nothing else).
  QImage img = view.renderImage(QSize(400, 300));
  QVERIFY(!img.isNull());
  QVERIFY(img.pixelColor(200, 150).lightness() > 200);
  // Lengths that do not match and a NaN tail: drawn up to the last good sample.
  View3DData d = vt::helixData({});
  d.nearest.pop_back();
  d.error.clear();
  d.actual[3000][1] = std::nan("");
  view.setData(d);
  QCOMPARE(view.sampleCount(), std::size_t{3000});
  img = view.renderImage(QSize(400, 300));
  QVERIFY(!img.isNull());
}

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(PathView3D::defaultSurfaceFormat());
  QApplication app(argc, argv);
  View3DDisplayTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_display.moc"
