// Speed of the 3-D view on a 1,000,000-sample 3-axis path (issue 8). Run under Xvfb:
//   xvfb-run -a -s "-screen 0 1600x1000x24" ./build-view3d/tests/gui/view3d/view3d_bench
// setData = copy + magnify + screen-space decimation + VTK arrays; the frame figures
// include VTK's render of the tube and the blit into Qt's framebuffer (Mesa llvmpipe).
#include "decimate.h"
#include "path_geometry.h"
#include "path_view_3d.h"
#include "view3d_test_data.h"

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QTest>

namespace vt = cl::gui::view3d_test;
using cl::gui::PathView3D;

namespace {

const cl::gui::View3DData& millionSamples() {
  static const cl::gui::View3DData d = [] {
    vt::HelixSpec h;
    h.samples = 1'000'000;
    h.turns = 20;
    h.errMax = 0.02;
    return vt::helixData(h);
  }();
  return d;
}

void BM_SetData1M(benchmark::State& state) {
  PathView3D view;
  view.resize(1000, 700);
  view.setMagnification(50);
  view.setData(millionSamples());
  for (auto _ : state) {
    view.setData(millionSamples());
  }
  state.counters["shown_points"] = static_cast<double>(view.displayedPointCount());
}
BENCHMARK(BM_SetData1M)->Unit(benchmark::kMillisecond)->Iterations(10);

void BM_Decimate1M(benchmark::State& state) {
  cl::gui::view3d::PathGeometry g;
  g.setData(millionSamples());
  g.setMagnification(50);
  cl::gui::view3d::ViewWindow w{};
  w.center = {0, 0, 50};
  w.right = {1, 0, 0};
  w.up = {0, 0, 1};
  w.halfWidth = 40;
  w.halfHeight = 60;
  w.mmPerPixel = 0.12;
  cl::gui::view3d::PolylineOut ref, act;
  for (auto _ : state) {
    g.decimate(w, {}, ref, act);
  }
  state.counters["kept"] = static_cast<double>(act.size());
}
BENCHMARK(BM_Decimate1M)->Unit(benchmark::kMillisecond)->Iterations(10);

// One orbit step = a mouse move with the left button held, then one full frame.
void BM_OrbitFrame1M(benchmark::State& state) {
  PathView3D view;
  view.resize(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)) * 7 / 10);
  view.setMagnification(50);
  view.setData(millionSamples());
  view.show();
  if (!QTest::qWaitForWindowExposed(&view)) {
    state.SkipWithError("no window");
    return;
  }
  auto* gl = view.findChild<QOpenGLWidget*>();
  QPointF p(state.range(0) / 2.0, state.range(0) * 0.35);
  QMouseEvent press(QEvent::MouseButtonPress, p, gl->mapToGlobal(p), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(gl, &press);
  gl->repaint();
  double step = 3;
  double renderMs = 0;
  for (auto _ : state) {
    p.rx() += step;
    if (p.x() > 0.9 * static_cast<double>(state.range(0)) || p.x() < 0.1 * static_cast<double>(state.range(0))) {
      step = -step;
    }
    QMouseEvent move(QEvent::MouseMove, p, gl->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QCoreApplication::sendEvent(gl, &move);
    // grabFramebuffer runs paintGL now (VTK render + blit) and reads the picture back,
    // so every iteration is one complete frame (the read-back adds a little).
    benchmark::DoNotOptimize(gl->grabFramebuffer());
    renderMs += view.lastFrameMs();
  }
  state.counters["vtk_render_ms"] =
      renderMs / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["shown_points"] = static_cast<double>(view.displayedPointCount());
}
BENCHMARK(BM_OrbitFrame1M)->Unit(benchmark::kMillisecond)->Iterations(60)->Arg(1000)->Arg(500);

void BM_RenderImage1M(benchmark::State& state) {
  PathView3D view;
  view.resize(1000, 700);
  view.setMagnification(50);
  view.setData(millionSamples());
  for (auto _ : state) {
    benchmark::DoNotOptimize(view.renderImage(QSize(1600, 1000)));
  }
}
BENCHMARK(BM_RenderImage1M)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(PathView3D::defaultSurfaceFormat());
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
