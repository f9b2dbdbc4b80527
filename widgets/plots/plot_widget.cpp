#include "plots/plot_widget.h"

#include <QEvent>
#include <QFileInfo>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "util/number_format.h"

namespace cl::gui {

PlotWidget::PlotWidget(const QString& title, QWidget* parent) : QWidget(parent), title_(title) {
  setObjectName(title);
  plot_ = new QCustomPlot(this);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(plot_);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setNoAntialiasingOnDrag(true);
  // Solid lines as one polyline instead of segment by segment (QCP 2.1): the
  // dominant cost of long traces.
  plot_->setPlottingHint(QCP::phFastPolylines, true);
  plot_->setMinimumSize(240, 180);

  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, &PlotWidget::doReplot);
  sinceLast_.start();

  // A range change we did not make ourselves is the user zooming or panning: keep
  // their view from then on, and re-thin the data to the new range.
  auto onRange = [this]() {
    if (rebuilding_ || inAspect_) return;
    autoFit_ = false;
    requestReplot();
  };
  connect(plot_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, onRange);
  connect(plot_->yAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, onRange);
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) { fitView(); });
  connect(plot_, &QCustomPlot::mouseMove, this, &PlotWidget::onMouseMove);
  // Equal scales are kept after every layout (a resize, a new legend row), before
  // anything is drawn: QCustomPlot lays out, then we set the ranges, then it draws.
  connect(plot_, &QCustomPlot::afterLayout, this, &PlotWidget::keepAspectAfterLayout);
  plot_->installEventFilter(this);

  // Crosshair and readout on the buffered overlay layer: moving the mouse redraws
  // only that layer, never the (possibly long) traces.
  QCPLayer* overlay = plot_->layer("overlay");
  const QPen crossPen(QColor(90, 90, 90, 160), 0, Qt::DashLine);
  hLine_ = new QCPItemStraightLine(plot_);
  vLine_ = new QCPItemStraightLine(plot_);
  for (QCPItemStraightLine* l : {hLine_, vLine_}) {
    l->setLayer(overlay);
    l->setPen(crossPen);
    l->setVisible(false);
    l->setSelectable(false);
  }
  readout_ = new QCPItemText(plot_);
  readout_->setLayer(overlay);
  readout_->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  readout_->position->setType(QCPItemPosition::ptAxisRectRatio);
  readout_->position->setCoords(0.01, 0.01);
  readout_->setTextAlignment(Qt::AlignLeft);
  readout_->setPadding(QMargins(4, 2, 4, 2));
  readout_->setBrush(QColor(255, 255, 255, 220));
  readout_->setPen(QPen(QColor(160, 160, 160)));
  readout_->setFont(QFont(font().family(), 9));
  readout_->setVisible(false);
  readout_->setSelectable(false);

  message_ = new QCPItemText(plot_);
  message_->position->setType(QCPItemPosition::ptAxisRectRatio);
  message_->position->setCoords(0.5, 0.3);
  message_->setPositionAlignment(Qt::AlignCenter);
  message_->setFont(QFont(font().family(), 12));
  message_->setColor(QColor(90, 90, 90));
  message_->setVisible(false);
  message_->setSelectable(false);

  stale_ = new QCPItemText(plot_);
  stale_->setLayer(overlay);
  stale_->position->setType(QCPItemPosition::ptAxisRectRatio);
  stale_->position->setCoords(0.5, 0.0);
  stale_->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
  stale_->setPadding(QMargins(8, 3, 8, 3));
  stale_->setBrush(QColor(255, 236, 236, 235));
  stale_->setPen(QPen(QColor(176, 0, 32)));
  stale_->setColor(QColor(176, 0, 32));
  stale_->setFont(QFont(font().family(), 10, QFont::Bold));
  stale_->setVisible(false);
  stale_->setSelectable(false);
}

void PlotWidget::setStaleNote(const QString& text) {
  if (text == stale_->text() && stale_->visible() == (!text.isEmpty() && helpersOn_)) return;
  stale_->setText(text);
  stale_->setVisible(!text.isEmpty() && helpersOn_);
  plot_->layer("overlay")->replot();
}

QString PlotWidget::staleNote() const { return stale_->visible() ? stale_->text() : QString(); }

PlotWidget::~PlotWidget() = default;

void PlotWidget::styleAxes(const QString& xLabel, const QString& yLabel) {
  const QFont labelFont(font().family(), 10);
  const QFont tickFont(font().family(), 9);
  for (QCPAxis* ax : {plot_->xAxis, plot_->yAxis}) {
    ax->setLabelFont(labelFont);
    ax->setTickLabelFont(tickFont);
    ax->grid()->setPen(QPen(QColor(215, 215, 215), 0, Qt::SolidLine));
    ax->grid()->setSubGridVisible(false);
  }
  plot_->xAxis->setLabel(xLabel);
  plot_->yAxis->setLabel(yLabel);
  plot_->legend->setFont(tickFont);
  plot_->legend->setBrush(QColor(255, 255, 255, 225));
  plot_->legend->setBorderPen(QPen(QColor(170, 170, 170)));
  plot_->legend->setVisible(true);
}

void PlotWidget::legendOnTop(int columns) {
  plot_->axisRect()->insetLayout()->take(plot_->legend);
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(0, 0, plot_->legend);
  plot_->legend->setFillOrder(QCPLegend::foColumnsFirst);
  plot_->legend->setWrap(columns);
  plot_->legend->setMargins(QMargins(6, 4, 6, 4));
  plot_->plotLayout()->setRowStretchFactor(0, 0.001);
}

void PlotWidget::setMessage(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

QString PlotWidget::readout(double x, double y) const {
  return QString("x = %1\ny = %2").arg(formatReadout(x, 6), formatReadout(y, 6));
}

int PlotWidget::plottedPoints() const {
  int n = 0;
  for (int i = 0; i < plot_->plottableCount(); ++i)
    if (QCPPlottableInterface1D* d = plot_->plottable(i)->interface1D()) n += d->dataCount();
  return n;
}

bool PlotWidget::eventFilter(QObject* o, QEvent* e) {
  if (o == plot_ && e->type() == QEvent::Leave) hideCrosshair();
  return QWidget::eventFilter(o, e);
}

void PlotWidget::hideCrosshair() {
  if (!readout_->visible() && !hLine_->visible()) return;
  hLine_->setVisible(false);
  vLine_->setVisible(false);
  readout_->setVisible(false);
  plot_->layer("overlay")->replot();
}

bool PlotWidget::crosshairVisible() const { return readout_->visible() || hLine_->visible(); }

void PlotWidget::setScreenHelpersVisible(bool on) {
  helpersOn_ = on;
  stale_->setVisible(on && !stale_->text().isEmpty());
  if (!on) {
    hLine_->setVisible(false);
    vLine_->setVisible(false);
    readout_->setVisible(false);
  }
}

double PlotWidget::pixelsPerUnitX() const {
  const double r = plot_->xAxis->range().size();
  return r > 0 ? plot_->axisRect()->width() / r : 0.0;
}

double PlotWidget::pixelsPerUnitY() const {
  const double r = plot_->yAxis->range().size();
  return r > 0 ? plot_->axisRect()->height() / r : 0.0;
}

void PlotWidget::onMouseMove(QMouseEvent* e) {
  if (!helpersOn_) return;
  const QPointF pos = e->position();
  const bool inside = plot_->axisRect()->rect().contains(pos.toPoint());
  const double x = plot_->xAxis->pixelToCoord(pos.x());
  const double y = plot_->yAxis->pixelToCoord(pos.y());
  const QString text = inside ? readout(x, y) : QString();
  const bool show = !text.isEmpty();
  hLine_->setVisible(show);
  vLine_->setVisible(show);
  readout_->setVisible(show);
  if (show) {
    hLine_->point1->setCoords(x - 1, y);
    hLine_->point2->setCoords(x + 1, y);
    vLine_->point1->setCoords(x, y - 1);
    vLine_->point2->setCoords(x, y + 1);
    readout_->setText(text);
  }
  plot_->layer("overlay")->replot();
}

double PlotWidget::applyEqualAspect(bool fit, double x0, double x1, double y0, double y1) {
  box_[0] = x0;
  box_[1] = x1;
  box_[2] = y0;
  box_[3] = y1;
  rebuildRect_ = plot_->axisRect()->rect().size();
  return setAspectRanges(fit);
}

double PlotWidget::setAspectRanges(bool fit) {
  const QRect rect = plot_->axisRect()->rect();
  const double w = std::max(rect.width(), 50), h = std::max(rect.height(), 50);
  const double x0 = box_[0], x1 = box_[1], y0 = box_[2], y1 = box_[3];
  const bool valid = x1 >= x0 && y1 >= y0;
  double cx, cy, upp;
  if (fit && valid) {
    cx = (x0 + x1) / 2;
    cy = (y0 + y1) / 2;
    upp = std::max({(x1 - x0) / w, (y1 - y0) / h, 1e-9}) * 1.1;
    if (x1 - x0 < 1e-9 && y1 - y0 < 1e-9) upp = 20.0 / std::min(w, h);
  } else {
    cx = plot_->xAxis->range().center();
    cy = plot_->yAxis->range().center();
    // The same layout: the user's zoom (x decides); a new one (a resize): the
    // scale that was shown, so the drawing keeps its size on screen.
    upp = rect.size() == aspectRect_ || !(upp_ > 0) ? plot_->xAxis->range().size() / w : upp_;
  }
  aspectRect_ = rect.size();
  upp_ = upp;
  plot_->xAxis->setRange(cx - upp * w / 2, cx + upp * w / 2);
  plot_->yAxis->setRange(cy - upp * h / 2, cy + upp * h / 2);
  return 1.0 / upp;
}

void PlotWidget::keepAspectAfterLayout() {
  if (!equalAspect_ || inAspect_) return;
  inAspect_ = true;
  // New ranges give new tick labels, whose widths move the axis rect: lay out
  // again until the rect stays put (one more pass in practice).
  for (int i = 0; i < 3; ++i) {
    const QSize before = plot_->axisRect()->rect().size();
    const double upp = plot_->xAxis->range().size() / std::max(before.width(), 50);
    const double uppY = plot_->yAxis->range().size() / std::max(before.height(), 50);
    if (before == aspectRect_ && std::fabs(upp - uppY) <= 1e-9 * std::max(upp, uppY)) break;
    setAspectRanges(autoFit_);
    plot_->plotLayout()->update(QCPLayoutElement::upPreparation);
    plot_->plotLayout()->update(QCPLayoutElement::upMargins);
    plot_->plotLayout()->update(QCPLayoutElement::upLayout);
  }
  inAspect_ = false;
}

bool PlotWidget::axisRectChanged() const { return plot_->axisRect()->rect().size() != rebuildRect_; }

void PlotWidget::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  // QCustomPlot redraws at the new size at once (equal scales kept after its
  // layout); the data are thinned again for the new pixel size on the timer.
  if (isVisible()) requestReplot();
}

void PlotWidget::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (dirty_) requestReplot();
}

void PlotWidget::requestReplot() {
  // Hidden plots (other tabs) are rebuilt when they are shown, not per result.
  if (!isVisible()) {
    dirty_ = true;
    return;
  }
  if (timer_.isActive()) return;
  const qint64 left = kReplotMs - sinceLast_.elapsed();
  timer_.start(static_cast<int>(std::max<qint64>(0, left)));
}

void PlotWidget::replotNow() {
  timer_.stop();
  doReplot();
}

void PlotWidget::fitView() {
  autoFit_ = true;
  requestReplot();
}

void PlotWidget::doReplot() {
  dirty_ = false;
  rebuilding_ = true;
  rebuild(autoFit_);
  plot_->replot(QCustomPlot::rpImmediateRefresh);
  if (needsSecondPass()) {
    rebuild(autoFit_);
    plot_->replot(QCustomPlot::rpImmediateRefresh);
  }
  rebuilding_ = false;
  sinceLast_.restart();
  ++replots_;
  emit replotted();
}

QImage PlotWidget::renderImage(const QSize& size) {
  const HelperGuard noHelpers(this);
  const QSize old = plot_->size();
  layOutAt(size);
  QImage img = plot_->toPixmap(size.width(), size.height()).toImage();
  layOutAt(old);
  return img;
}

void PlotWidget::paintOn(QCPPainter* painter, const QSize& size) {
  const HelperGuard noHelpers(this);
  const QSize old = plot_->size();
  layOutAt(size);
  // As QCustomPlot's own PDF export: no pixmap caching, and hairlines become real
  // widths so they scale with the page instead of printing one device dot wide.
  painter->setMode(QCPPainter::pmVectorized);
  painter->setMode(QCPPainter::pmNoCaching);
  painter->setMode(QCPPainter::pmNonCosmetic);
  plot_->toPainter(painter, size.width(), size.height());
  layOutAt(old);
}

// A hidden widget gets its resize event only when shown, and QCustomPlot takes its
// viewport from that event: set the viewport too, so a plot on a hidden tab is laid
// out (and an equal-aspect plot keeps its circles round) at the size asked for.
void PlotWidget::layOutAt(const QSize& size) {
  plot_->resize(size);
  plot_->setViewport(QRect(QPoint(0, 0), size));
  replotNow();
}

bool PlotWidget::exportTo(const QString& file, const ImageExport& opt, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (opt.width < 16 || opt.height < 16 || opt.width > 20000 || opt.height > 20000)
    return fail(QString("image size %1 x %2 is outside 16 ... 20000 pixels").arg(opt.width).arg(opt.height));
  if (opt.dpi < 24 || opt.dpi > 2400) return fail(QString("%1 dpi is outside 24 ... 2400").arg(opt.dpi));
  const HelperGuard noHelpers(this);
  // Lay the plot out at the export size so ticks and thinning match the file. A
  // PNG is exactly width x height pixels: the dpi scales what is drawn (text and
  // lines dpi/96 times larger on a layout dpi/96 times smaller), not the image.
  const double scale = opt.format == ImageFormat::Png ? opt.dpi / 96.0 : 1.0;
  const QSize layout(static_cast<int>(std::ceil(opt.width / scale - 1e-9)),
                     static_cast<int>(std::ceil(opt.height / scale - 1e-9)));
  const QSize old = plot_->size();
  layOutAt(layout);
  bool ok = false;
  switch (opt.format) {
    case ImageFormat::Png: {
      QImage img(opt.width, opt.height, QImage::Format_ARGB32);
      img.fill(Qt::white);
      const int dpm = static_cast<int>(std::lround(opt.dpi / 0.0254));
      img.setDotsPerMeterX(dpm);
      img.setDotsPerMeterY(dpm);
      {
        QCPPainter painter(&img);
        // As QCustomPlot's own raster export: hairlines scale with the drawing.
        if (scale > 1.0) painter.setMode(QCPPainter::pmNonCosmetic);
        painter.scale(scale, scale);
        plot_->toPainter(&painter, layout.width(), layout.height());
      }
      // Written to a temporary file and renamed: a failed export leaves nothing.
      QSaveFile f(file);
      ok = f.open(QIODevice::WriteOnly) && img.save(&f, "PNG") && f.commit();
      break;
    }
    case ImageFormat::Pdf:
      ok = plot_->savePdf(file, opt.width, opt.height, QCP::epNoCosmetic, "ContourLab", title_);
      break;
    case ImageFormat::Svg: {
      QSvgGenerator gen;
      gen.setFileName(file);
      gen.setSize(QSize(opt.width, opt.height));
      gen.setViewBox(QRect(0, 0, opt.width, opt.height));
      gen.setResolution(opt.dpi);
      gen.setTitle(title_);
      gen.setDescription("ContourLab plot");
      QCPPainter painter;
      ok = painter.begin(&gen);
      if (ok) {
        plot_->toPainter(&painter, opt.width, opt.height);
        ok = painter.end();
      }
      ok = ok && QFileInfo(file).size() > 0;
      break;
    }
  }
  layOutAt(old);
  return ok ? true : fail("could not write " + file);
}

}  // namespace cl::gui
