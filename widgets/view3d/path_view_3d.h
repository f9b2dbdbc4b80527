// The 3-D view of reference and actual paths (issue 8). VTK stays inside the
// implementation (pimpl); this header has Qt and the standard library only, so the
// rest of the GUI compiles without VTK headers.
#pragma once

#include <QImage>
#include <QSize>
#include <QWidget>

#include <array>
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

 signals:
  void cameraChanged();

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace cl::gui
