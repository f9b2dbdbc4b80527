// The plots in the centre of the main window, as tabs: XY (with the error
// magnification and knot points), polar ballbar, contour error, tracking
// errors, control effort, learning curve, and the 3-D view.
#pragma once

#include <QString>
#include <QWidget>

#include <vector>

#include "runner/run_types.h"

class QCheckBox;
class QLabel;
class QDoubleSpinBox;
class QSlider;
class QTabWidget;

namespace cl::gui {

class ContourErrorPlot;
class EffortPlot;
class LearningPlot;
class PlotWidget;
class PolarPlot;
class TrackingPlot;
class XyPlot;

class CentralViews : public QWidget {
  Q_OBJECT
 public:
  explicit CentralViews(QWidget* parent = nullptr);
  ~CentralViews() override;

  void setResult(const RunOutputPtr& out);
  // Names for --view and the settings: xy, polar, time, tracking, effort, learning, 3d.
  bool setView(const QString& name);
  QString viewName() const;
  static QStringList viewNames();

  void setMagnification(double m);
  double magnification() const;

  std::vector<PlotWidget*> plots() const;
  // The plot of the current tab (nullptr on the 3-D tab).
  PlotWidget* currentPlot() const;
  // The widget of the current tab (a plot or the 3-D view).
  QWidget* currentView() const;
  XyPlot* xy() const { return xy_; }
  PolarPlot* polar() const { return polar_; }
  ContourErrorPlot* contour() const { return contour_; }
  TrackingPlot* tracking() const { return tracking_; }
  LearningPlot* learning() const { return learning_; }
  QTabWidget* tabs() const { return tabs_; }
  // Whether the 3-D view was built in (CONTOURLAB_BUILD_VTK).
  static bool has3D();
  // Renders the 3-D view for export; null image without VTK.
  QImage render3D(const QSize& size);

 signals:
  void viewChanged(const QString& name);
  void magnificationChanged(double m);

 private:
  QWidget* makeXyPage();
  QWidget* make3DPage();
  // Makes the 3-D view if it is built in and OpenGL works; false otherwise.
  bool ensure3D();

  QTabWidget* tabs_ = nullptr;
  XyPlot* xy_ = nullptr;
  PolarPlot* polar_ = nullptr;
  ContourErrorPlot* contour_ = nullptr;
  TrackingPlot* tracking_ = nullptr;
  EffortPlot* effort_ = nullptr;
  LearningPlot* learning_ = nullptr;
  QWidget* page3d_ = nullptr;
  QLabel* note3d_ = nullptr;
  QWidget* view3d_ = nullptr;  // PathView3D once made
  RunOutputPtr shown3d_;       // the result it shows (or will, once made)
  QSlider* magSlider_ = nullptr;
  QDoubleSpinBox* magSpin_ = nullptr;
  QCheckBox* knots_ = nullptr;
};

}  // namespace cl::gui
