// PDF reports (File > Export report, Tools > Compare > Report): a title, the date,
// paragraphs, tables and plots, laid out on A4 pages by Qt's own PDF writer. The
// plots are drawn as vector graphics (QCustomPlot painting straight onto the PDF
// painter), so they stay sharp at any zoom; text stays text.
#pragma once

#include <QDateTime>
#include <QPainter>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

#include "runner/run_types.h"

namespace cl::gui {

class ContourErrorPlot;
class LearningPlot;
class PlotWidget;
class PolarPlot;
class TrackingPlot;
class XyPlot;

struct ReportTable {
  QString caption;  // printed above the table as "Table N. caption"
  QStringList header;
  std::vector<QStringList> rows;
  // The first `labelColumns` columns are text (left aligned, they wrap); the
  // others are numbers (right aligned, as wide as their widest cell).
  int labelColumns = 1;
};

struct ReportFigure {
  PlotWidget* plot = nullptr;  // drawn at its current view (zoom, magnification)
  QString caption;             // printed below as "Figure N. caption"
  double aspect = 0.6;         // height / width
};

struct Report {
  QString title;
  QDateTime date = QDateTime::currentDateTime();
  QStringList paragraphs;  // plain text, one paragraph each
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
  // Whole pages after the figures, each drawn into the page's area (device units):
  // the ballbar page of a circular test (report/ballbar_page.h).
  std::vector<std::function<void(QPainter&, const QRectF&)>> pages;
};

// Writes the report to `file` atomically (nothing is left behind on failure). The
// document's Title (PDF info dictionary) is the report's title.
bool writeReportPdf(const Report& report, const QString& file, QString* error = nullptr);

// The Results dock's table of a run: quantity [unit], ours, and for paper presets
// the paper's number and the ratio ours / paper.
ReportTable metricsTable(const RunOutput& out);

// The plots a run report draws, as the window shows them. The report takes the
// plots, not the window: export/ sits below window/ in the dependency order.
struct ReportPlots {
  XyPlot* xy = nullptr;
  PolarPlot* polar = nullptr;
  ContourErrorPlot* contour = nullptr;
  TrackingPlot* tracking = nullptr;
  LearningPlot* learning = nullptr;
};

// The report of one run as the window shows it: its title (empty: the scenario's
// name), the scenario's description, the metrics table, and the plots that apply
// to it (XY magnified, contour error, polar for circles, tracking errors, the
// learning curve when there is more than one pass), and for a circular test the
// ballbar page (both directions, figures, ranked diagnosis) as the CLI's
// ballbar.pdf prints it. The plots must show `out`.
Report runReport(const RunOutput& out, const ReportPlots& plots, const QString& title = QString());

}  // namespace cl::gui
