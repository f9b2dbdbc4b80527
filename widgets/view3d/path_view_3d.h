// The 3-D view of reference and actual paths (issue 8). VTK stays inside the
// implementation (pimpl); this header has Qt and the standard library only, so the
// rest of the GUI compiles without VTK headers.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <QSurfaceFormat>
#include <QWidget>

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace cl::gui {

// What the view shows. All arrays in mm; `actual`, `nearest` and `error` have one
// entry per sample; `reference` is the path itself as a polyline fine enough to draw.
struct View3DData {
  std::vector<std::array<double, 3>> reference;
  std::vector<std::array<double, 3>> actual;   // true tool positions
  std::vector<std::array<double, 3>> nearest;  // nearest path point of each sample
  std::vector<double> error;                   // real contour error per sample, mm (>= 0)
};

class PathView3D : public QWidget {
  Q_OBJECT
 public:
  enum class Preset { XY, XZ, YZ, Isometric };

  explicit PathView3D(QWidget* parent = nullptr);
  ~PathView3D() override;

  // Replaces the data (a new simulation result). Keeps the camera unless it was
  // never set.
  void setData(const View3DData& data);
  // Error magnification M (1 ... 10000): the actual path is drawn at
  // nearest + M (actual - nearest), the same M as the XY plot.
  void setMagnification(double m);
  // Scalar bar in micrometres instead of millimetres.
  void setMicrometres(bool on);
  void setPreset(Preset p);
  void resetCamera();
  // Renders the current view off-screen at the given size (for export and tests).
  QImage renderImage(const QSize& size);

  // --- Added for issue 8 (export, session files, tests) ---
  // The OpenGL format VTK needs (3.2 core, depth 24). The application should make it
  // the default before creating QApplication:
  //   QSurfaceFormat::setDefaultFormat(cl::gui::PathView3D::defaultSurfaceFormat());
  static QSurfaceFormat defaultSurfaceFormat();
  // renderImage(size) saved as PNG; false when rendering or writing failed.
  bool saveScreenshot(const QString& file, const QSize& size);

  // The camera (parallel projection; parallelScale = half the visible height in mm).
  struct Camera {
    std::array<double, 3> position{};
    std::array<double, 3> focalPoint{};
    std::array<double, 3> viewUp{};
    double parallelScale = 1.0;
  };
  Camera camera() const;
  void setCamera(const Camera& c);
  // Unit direction of projection (from the camera towards the focal point).
  std::array<double, 3> viewDirection() const;

  double magnification() const;
  bool micrometres() const;
  // Samples of the actual path given to setData, and points left after decimation.
  std::size_t sampleCount() const;
  std::size_t displayedPointCount() const;
  // Wall time of the last on-screen frame (VTK render and blit), ms.
  double lastFrameMs() const;

 signals:
  void cameraChanged();

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace cl::gui
