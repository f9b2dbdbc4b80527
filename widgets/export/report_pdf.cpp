#include "export/report_pdf.h"

#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "io/results_io.h"
#include "panels/results_panel.h"
#include "plots/palette.h"
#include "plots/polar_plot.h"
#include "plots/series_plot.h"
#include "plots/xy_plot.h"
#include "plots/learning_plot.h"
#include "report/ballbar_page.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

// 96 device units per inch: one unit is one screen pixel, so a plot laid out at
// N pixels keeps the proportions (fonts in points, lines in pixels) it has on screen.
constexpr int kDpi = 96;

QFont font(double pt, bool bold = false, bool italic = false) {
  QFont f("Sans Serif");
  f.setPointSizeF(pt);
  f.setBold(bold);
  f.setItalic(italic);
  return f;
}

// Top-to-bottom layout over pages with a footer on each.
class PageFlow {
 public:
  PageFlow(QPdfWriter& w, QCPPainter& p, QString footer)
      : writer_(w), p_(p), footer_(std::move(footer)), width_(w.width()), bottom_(w.height() - 24) {}

  double width() const { return width_; }
  double y() const { return y_; }
  void advance(double h) { y_ += h; }
  // Starts a new page unless h more units fit on this one.
  void ensure(double h) {
    if (y_ > 0 && y_ + h > bottom_) newPage();
  }
  void newPage() {
    drawFooter();
    writer_.newPage();
    ++page_;
    y_ = 0;
  }
  void finish() { drawFooter(); }
  // Height of wrapped text in the painter's current font.
  double textHeight(const QString& text, double w, int flags = Qt::TextWordWrap) const {
    return p_.boundingRect(QRectF(0, 0, w, 1e6), flags, text).height();
  }
  // Wrapped text at the current position; returns its height.
  double paragraph(const QString& text, const QFont& f, double spaceAfter) {
    p_.setFont(f);
    const double h = textHeight(text, width_);
    ensure(h);
    p_.setPen(Qt::black);
    p_.drawText(QRectF(0, y_, width_, h), Qt::TextWordWrap, text);
    y_ += h + spaceAfter;
    return h;
  }

 private:
  void drawFooter() {
    p_.setFont(font(8));
    p_.setPen(QColor(110, 110, 110));
    p_.drawText(QRectF(0, writer_.height() - 14, width_, 14), Qt::AlignLeft | Qt::AlignBottom, footer_);
    p_.drawText(QRectF(0, writer_.height() - 14, width_, 14), Qt::AlignRight | Qt::AlignBottom,
                QString("page %1").arg(page_));
  }

  QPdfWriter& writer_;
  QCPPainter& p_;
  QString footer_;
  double width_, bottom_;
  double y_ = 0;
  int page_ = 1;
};

void drawTable(PageFlow& flow, QCPPainter& p, const ReportTable& t, int number) {
  const QFont cellFont = font(8.5), headFont = font(8.5, true);
  const int ncol = static_cast<int>(t.header.size());
  if (ncol == 0) return;
  const double pad = 4;
  // Number columns as wide as their widest cell; the label columns share the rest.
  std::vector<double> w(static_cast<std::size_t>(ncol), 0.0);
  auto natural = [&](int c, const QString& s, const QFont& f) {
    w[static_cast<std::size_t>(c)] = std::max(w[static_cast<std::size_t>(c)], QFontMetricsF(f, p.device()).horizontalAdvance(s) + 2 * pad);
  };
  for (int c = 0; c < ncol; ++c) natural(c, t.header[c], headFont);
  for (const QStringList& r : t.rows)
    for (int c = 0; c < ncol && c < r.size(); ++c) natural(c, r[c], cellFont);
  const int nl = std::clamp(t.labelColumns, 0, ncol);
  double numbers = 0, labels = 0;
  for (int c = 0; c < ncol; ++c) (c < nl ? labels : numbers) += w[static_cast<std::size_t>(c)];
  const double room = flow.width() - numbers;
  if (nl > 0 && room > 0)
    for (int c = 0; c < nl; ++c) w[static_cast<std::size_t>(c)] *= room / std::max(labels, 1.0);
  else if (numbers + labels > flow.width())
    for (double& x : w) x *= flow.width() / (numbers + labels);

  auto rowHeight = [&](const QStringList& cells, const QFont& f) {
    p.setFont(f);
    double h = 0;
    for (int c = 0; c < ncol && c < cells.size(); ++c)
      h = std::max(h, flow.textHeight(cells[c], w[static_cast<std::size_t>(c)] - 2 * pad));
    return h + 2 * pad - 2;
  };
  auto drawRow = [&](const QStringList& cells, const QFont& f, bool head, bool shade) {
    const double h = rowHeight(cells, f);
    const double y = flow.y();
    if (head) p.fillRect(QRectF(0, y, flow.width(), h), QColor(225, 230, 238));
    else if (shade) p.fillRect(QRectF(0, y, flow.width(), h), QColor(245, 246, 248));
    p.setFont(f);
    p.setPen(Qt::black);
    double x = 0;
    for (int c = 0; c < ncol; ++c) {
      const double cw = w[static_cast<std::size_t>(c)];
      const int align = (c < nl ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter | Qt::TextWordWrap;
      if (c < cells.size()) p.drawText(QRectF(x + pad, y, cw - 2 * pad, h), align, cells[c]);
      x += cw;
    }
    p.setPen(QPen(QColor(180, 180, 180), 0.6));
    p.drawLine(QPointF(0, y + h), QPointF(flow.width(), y + h));
    flow.advance(h);
  };

  const QString caption = QString("Table %1. %2").arg(number).arg(t.caption);
  p.setFont(font(9, false, true));
  const double ch = flow.textHeight(caption, flow.width());
  // Caption, header and the first row stay together.
  flow.ensure(ch + 4 + rowHeight(t.header, headFont) + (t.rows.empty() ? 0 : rowHeight(t.rows[0], cellFont)));
  flow.paragraph(caption, font(9, false, true), 4);
  drawRow(t.header, headFont, true, false);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double h = rowHeight(t.rows[i], cellFont);
    const double y0 = flow.y();
    flow.ensure(h);
    if (flow.y() < y0) drawRow(t.header, headFont, true, false);  // the header again on a new page
    drawRow(t.rows[i], cellFont, false, i % 2 == 1);
  }
  flow.advance(16);
}

void drawFigure(PageFlow& flow, QCPPainter& p, const ReportFigure& f, int number) {
  const int w = static_cast<int>(flow.width());
  const int h = static_cast<int>(std::lround(flow.width() * f.aspect));
  const QString caption = QString("Figure %1. %2").arg(number).arg(f.caption);
  p.setFont(font(9, false, true));
  const double ch = flow.textHeight(caption, flow.width());
  flow.ensure(h + 6 + ch);
  p.save();
  p.translate(0, flow.y());
  p.setClipRect(QRectF(0, 0, w, h));
  f.plot->paintOn(&p, QSize(w, h));
  p.restore();
  flow.advance(h + 6);
  flow.paragraph(caption, font(9, false, true), 18);
}

}  // namespace

bool writeReportPdf(const Report& r, const QString& file, QString* error) {
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly)) {
    if (error) *error = "cannot write " + file + ": " + out.errorString();
    return false;
  }
  {
    QPdfWriter writer(&out);
    writer.setResolution(kDpi);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(18, 15, 18, 12),
                                     QPageLayout::Millimeter));
    writer.setTitle(r.title);
    writer.setCreator("ContourLab");
    QCPPainter p;
    if (!p.begin(&writer)) {
      if (error) *error = "cannot write " + file + ": the PDF writer did not start";
      return false;
    }
    p.setRenderHint(QPainter::Antialiasing);
    PageFlow flow(writer, p, "ContourLab report: " + r.title);
    flow.paragraph(r.title, font(17, true), 2);
    flow.paragraph(QLocale::c().toString(r.date, "yyyy-MM-dd HH:mm"), font(9), 10);
    p.setPen(QPen(QColor(150, 150, 150), 0.8));
    p.drawLine(QPointF(0, flow.y()), QPointF(flow.width(), flow.y()));
    flow.advance(10);
    for (const QString& para : r.paragraphs)
      if (!para.trimmed().isEmpty()) flow.paragraph(para, font(10), 8);
    flow.advance(6);
    int n = 0;
    for (const ReportTable& t : r.tables) drawTable(flow, p, t, ++n);
    n = 0;
    for (const ReportFigure& f : r.figures)
      if (f.plot) drawFigure(flow, p, f, ++n);
    for (const auto& page : r.pages) {
      if (!page) continue;
      flow.newPage();
      p.save();
      page(p, QRectF(0, 0, flow.width(), writer.height() - 30));
      p.restore();
    }
    flow.finish();
    p.end();
  }
  if (!out.commit()) {
    if (error) *error = "cannot write " + file + ": " + out.errorString();
    return false;
  }
  return true;
}

ReportTable metricsTable(const RunOutput& out) {
  const Json& paper = out.scenario.paper;
  const bool hasPaper = paper.is_object() && paper.contains("values");
  ReportTable t;
  t.caption = "Metrics of the run" + QString(hasPaper ? ", with the paper's numbers and the ratio ours / paper" : "") + ".";
  t.header = hasPaper ? QStringList{"Quantity", "Ours", "Paper", "Ours / paper"} : QStringList{"Quantity", "Ours"};
  // As the Results dock shows them (formatReadout: 4 significant digits, "–" when
  // not finite), so the report and the window agree digit for digit.
  auto num = [](double v) { return formatReadout(v, 4); };
  for (const MetricRow& row : metricRows(out)) {
    const Json* ours = io::metricAt(out.metrics, row.key);
    const double ov = ours && ours->is_number() ? ours->get<double>() : NAN;
    QStringList cells{row.unit.isEmpty() ? row.label : row.label + " [" + row.unit + "]", num(ov * row.scale)};
    if (hasPaper) {
      QString pv, ratio;
      if (paper["values"].contains(row.key) && paper["values"][row.key].is_number()) {
        const double pn = paper["values"][row.key].get<double>();
        pv = num(pn * row.scale);
        ratio = pn != 0 && std::isfinite(ov) ? formatReadout(ov / pn, 3) : QString("–");
      }
      cells << pv << ratio;
    }
    t.rows.push_back(cells);
  }
  return t;
}

Report runReport(const RunOutput& out, const ReportPlots& views, const QString& title) {
  Report r;
  const Scenario& s = out.scenario;
  r.title = !title.isEmpty() ? title
                             : QString::fromStdString(s.name.empty() ? std::string("Untitled scenario") : s.name);
  if (!s.description.empty()) r.paragraphs << QString::fromStdString(s.description);
  QString setup = QString("Estimator: %1. Contour controller: %2. %3 axes, %4 samples at T = %5 ms, %6 pass(es).")
                      .arg(modelLabel(s.estimator), modelLabel(s.contourController.type))
                      .arg(s.naxes())
                      .arg(out.result.metrics.samples)
                      .arg(s.T() * 1000.0, 0, 'g', 4)
                      .arg(s.iterations());
  // A capture (widgets/capture) was measured: say what was recorded, not a set-up.
  if (out.metrics.is_object() && out.metrics.value("source", std::string()) == "capture") {
    const Json cap = out.metrics.value("capture", Json::object());
    setup = QString("Measured: %1, %2 axes, %3 samples, nominal period %4 ms, %5 s.")
                .arg(QFileInfo(QString::fromStdString(cap.value("file", std::string("a capture")))).fileName())
                .arg(s.naxes())
                .arg(out.result.metrics.samples)
                .arg(s.T() * 1000.0, 0, 'g', 4)
                .arg(out.result.trace.size() > 1 ? out.result.trace.t.back() - out.result.trace.t.front() : 0.0, 0,
                     'g', 5);
  }
  r.paragraphs << setup;
  const Json& paper = s.paper;
  if (paper.is_object() && paper.contains("values")) {
    QString note = "Paper: " + QString::fromStdString(paper.value("source", std::string("(source not given)"))) + ".";
    if (paper.contains("note")) note += " " + QString::fromStdString(paper.value("note", std::string()));
    r.paragraphs << note;
  }
  r.tables.push_back(metricsTable(out));

  if (views.xy)
    r.figures.push_back({views.xy, QString("XY path: reference and actual tool path, the contour error magnified "
                                           "×%1 around the reference along the error vector.")
                                       .arg(views.xy->magnification(), 0, 'g', 4)});
  r.figures.push_back({views.contour, "Contour error against time: the real error and every compared estimate."});
  if (views.polar && views.polar->data())
    r.figures.push_back({views.polar, views.polar->circularTest()
                                          ? "Polar (ballbar) view: radial deviation of both directions about their "
                                            "least-squares circle against the angle, magnified, with the ISO 230-4 "
                                            "figures (the diagnosis is on the ballbar page)."
                                          : "Polar (ballbar) view: radial deviation from the nominal circle against the "
                                            "angle, magnified, with the ISO 230-4 style figures.",
                         1.35});  // taller than wide: the figures box sits above the disk
  r.figures.push_back({views.tracking, "Tracking error of each axis against time."});
  // A circular test: the ballbar page of both directions, the same page the CLI's
  // ballbar.pdf holds (a copy, so the report does not depend on the plot's life).
  if (views.polar && views.polar->circularTest()) {
    auto test = std::make_shared<const analysis::CircularTestResult>(*views.polar->circularTest());
    const QString heading = "Circular test: " + r.title;
    r.pages.push_back(
        [test, heading](QPainter& p, const QRectF& area) { report::drawBallbarPage(p, area, *test, heading); });
  }
  if (out.result.metrics.iterations.size() > 1)
    r.figures.push_back({views.learning, "Learning curve: peak and ISE of the contour error after each pass."});
  return r;
}

}  // namespace cl::gui
