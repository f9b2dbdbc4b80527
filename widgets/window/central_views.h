// The plots in the centre of the main window, as tabs: XY (with the error
// magnification and knot points), polar ballbar, contour error, tracking
// errors, control effort, learning curve, and the 3-D view.
#pragma once

#include <QString>
#include <QWidget>

#include <vector>

#include "capture/overlay.h"
#include "export/report_pdf.h"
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
  // The simulated run laid over a shown capture (null: none), in the XY, polar,
  // contour-error and tracking views (widgets/capture/overlay.h).
  void setOverlay(const OverlayPtr& overlay);
  OverlayPtr overlay() const { return overlay_; }
  // Marks every view as showing an older result than the document's (empty: not
  // stale); a new result clears it.
  void setStale(const QString& why);
  QString staleNote() const { return stale_; }
  // A message above the plots that wraps and is never cut off (errors of the
  // status line); empty hides it.
  void setBanner(const QString& text, bool error);
  QString banner() const;
  // The plots the PDF report draws.
  ReportPlots reportPlots() const;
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
  // Each accessor first hands the plot the latest result if it has not had it
  // (plots on hidden tabs get a result only when shown or asked for).
  XyPlot* xy() const;
  PolarPlot* polar() const;
  ContourErrorPlot* contour() const;
  TrackingPlot* tracking() const;
  LearningPlot* learning() const;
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
  // Hands plot i (the order of plots()) the latest result if it has not had it.
  void deliver(int i) const;
  void deliverAll() const;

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
  bool pending3d_ = false;     // shown3d_ not yet handed to the made 3-D view
  RunOutputPtr latest_;        // the result every plot shows, or will when shown
  OverlayPtr overlay_;         // laid over latest_ (a capture's simulation), or null
  mutable bool pending_[6] = {false, false, false, false, false, false};
  QSlider* magSlider_ = nullptr;
  QDoubleSpinBox* magSpin_ = nullptr;
  QCheckBox* knots_ = nullptr;
  QLabel* banner_ = nullptr;
  QString stale_;
};

}  // namespace cl::gui
