// Base of our typed plot widgets. QCustomPlot stays behind this class: its header
// is included only by the plot .cpp files, never by a public header.
//
// Replotting is throttled on a single-shot timer: however many results or range
// changes arrive, the plot is rebuilt (data thinned to the current pixel width)
// and redrawn at most once per kReplotMs. The timer's delay is what is left of
// kReplotMs since the last replot, so a lone edit is drawn at once and a stream
// of edits at 25 frames per second.
#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <functional>

class QCustomPlot;
class QCPPainter;
class QCPItemStraightLine;
class QCPItemText;

namespace cl::gui {

enum class ImageFormat { Png, Pdf, Svg };

struct ImageExport {
  ImageFormat format = ImageFormat::Png;
  int width = 1200;   // layout size in pixels (at 96 dpi)
  int height = 800;
  int dpi = 96;       // PNG: raster scale dpi/96 and the file's resolution; SVG: resolution
};

class PlotWidget : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kReplotMs = 40;

  explicit PlotWidget(const QString& title, QWidget* parent = nullptr);
  ~PlotWidget() override;

  QString title() const { return title_; }
  // Writes the plot to a file; false with a message on failure.
  bool exportTo(const QString& file, const ImageExport& opt, QString* error = nullptr);
  // The plot drawn at the given size (tests, thumbnails).
  QImage renderImage(const QSize& size);
  // Draws the plot laid out at `size` pixels with its top left at the painter's
  // origin, as vector graphics (the PDF report); the widget keeps its own size.
  void paintOn(QCPPainter* painter, const QSize& size);

  // Schedules a rebuild and replot on the throttle timer.
  void requestReplot();
  // Rebuilds and replots now (export, screenshots).
  void replotNow();
  // Whether the next rebuild fits the view to the data (true until the user
  // zooms or pans; fitView() turns it back on).
  bool autoFit() const { return autoFit_; }
  void fitView();
  int replotCount() const { return replots_; }
  // Hides the crosshair and its readout (the mouse left, another result came).
  void hideCrosshair();
  bool crosshairVisible() const;
  // A note across the top of the plot (empty: none): "stale: the last run was
  // unstable, this is the last stable one". A screen helper, not in exports.
  void setStaleNote(const QString& text);
  QString staleNote() const;
  // Whether x and y keep one scale (the XY and polar plots): kept on every layout,
  // so a resize never turns a circle into an ellipse.
  bool equalAspect() const { return equalAspect_; }
  // Pixels per unit on x and on y at the current layout.
  double pixelsPerUnitX() const;
  double pixelsPerUnitY() const;
  // For tests: the number of points handed to QCustomPlot in the last rebuild.
  virtual int plottedPoints() const;

  QCustomPlot* customPlot() const { return plot_; }

 signals:
  void replotted();

 protected:
  // Re-sets the plot's data for the current axis ranges (thinning) and, when
  // fit is true, fits the ranges to the data first.
  virtual void rebuild(bool fit) = 0;
  // After a replot: true when the layout changed in a way the data depends on
  // (axis rect size for an equal-aspect plot); triggers one more rebuild.
  virtual bool needsSecondPass() { return false; }
  // Crosshair text at plot coordinates (x, y); empty hides the readout.
  virtual QString readout(double x, double y) const;
  // Screen helpers (the crosshair, a drawing's control points) are hidden while a
  // file or report is drawn: exports show data only.
  virtual void setScreenHelpersVisible(bool on);
  void showEvent(QShowEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  bool eventFilter(QObject* o, QEvent* e) override;
  // Keeps equal scales on every layout (the constructor of an XY-like plot).
  void setEqualAspect(bool on) { equalAspect_ = on; }
  // Sets up fonts, grid and legend the same way in every plot.
  void styleAxes(const QString& xLabel, const QString& yLabel);
  // Shows a message in the middle of the plot (empty = none): "no data", "needs a circle".
  void setMessage(const QString& text);
  // Moves the legend out of the plot area into a row above it, `columns` wide, so
  // it never hides data.
  void legendOnTop(int columns);
  void userChangedView() { autoFit_ = false; }
  // Equal scales on x and y: fits the box (fit, or no valid range yet) or keeps the
  // current centre and zoom, and makes one unit as many pixels on both axes.
  // Returns pixels per unit; remembers the axis rect size for needsSecondPass().
  double applyEqualAspect(bool fit, double x0, double x1, double y0, double y1);
  bool axisRectChanged() const;
  // Whether screen helpers may show (false while exporting).
  bool helpersVisible() const { return helpersOn_; }
  void layOutAt(const QSize& size);

  QCustomPlot* plot_ = nullptr;

 private:
  void doReplot();
  void onMouseMove(QMouseEvent* e);
  void keepAspectAfterLayout();
  double setAspectRanges(bool fit);
  // Hides the screen helpers for the lifetime of the guard (exports).
  struct HelperGuard {
    PlotWidget* w;
    explicit HelperGuard(PlotWidget* p) : w(p) { w->setScreenHelpersVisible(false); }
    ~HelperGuard() { w->setScreenHelpersVisible(true); }
    HelperGuard(const HelperGuard&) = delete;
    HelperGuard& operator=(const HelperGuard&) = delete;
  };

  QString title_;
  QTimer timer_;
  QElapsedTimer sinceLast_;
  bool autoFit_ = true;
  bool rebuilding_ = false;
  bool dirty_ = false;  // a replot was asked for while hidden
  int replots_ = 0;
  QSize aspectRect_;
  QSize rebuildRect_;  // the axis rect the last rebuild thinned for
  bool equalAspect_ = false;
  bool inAspect_ = false;
  // The data box of the last fit and the scale last applied (units per pixel), so
  // a new layout keeps the fit (auto-fit) or the zoom and centre (user's view).
  double box_[4] = {0, -1, 0, -1};
  double upp_ = 0;
  bool helpersOn_ = true;
  QCPItemStraightLine* hLine_ = nullptr;
  QCPItemStraightLine* vLine_ = nullptr;
  QCPItemText* readout_ = nullptr;
  QCPItemText* message_ = nullptr;
  QCPItemText* stale_ = nullptr;
};

}  // namespace cl::gui
