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
  void showEvent(QShowEvent* e) override;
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
  void layOutAt(const QSize& size);

  QCustomPlot* plot_ = nullptr;

 private:
  void doReplot();
  void onMouseMove(QMouseEvent* e);

  QString title_;
  QTimer timer_;
  QElapsedTimer sinceLast_;
  bool autoFit_ = true;
  bool rebuilding_ = false;
  bool dirty_ = false;  // a replot was asked for while hidden
  int replots_ = 0;
  QSize aspectRect_;
  QCPItemStraightLine* hLine_ = nullptr;
  QCPItemStraightLine* vLine_ = nullptr;
  QCPItemText* readout_ = nullptr;
  QCPItemText* message_ = nullptr;
};

}  // namespace cl::gui
