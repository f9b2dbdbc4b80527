// The Results dock: the metrics of the last run, and for paper presets the
// paper's numbers beside ours with the ratio ours / paper.
#pragma once

#include <QString>
#include <QWidget>

#include <vector>

#include "runner/run_types.h"

class QLabel;
class QTableWidget;

namespace cl::gui {

// One row of the table: a label, a dotted key into metrics.json, a unit and a
// display scale (mm shown as µm, ...).
struct MetricRow {
  QString label;
  std::string key;
  QString unit;
  double scale = 1.0;
};

// The rows for a result: contour error, estimators, tracking, effort, passes,
// path; then any paper key not among them.
std::vector<MetricRow> metricRows(const RunOutput& out);

class ResultsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ResultsPanel(QWidget* parent = nullptr);
  // title: the name to head the table with (empty: the scenario's name).
  void setResult(const RunOutputPtr& out, const QString& title = QString());
  // Marks the table as an older result than the document's (empty: not stale);
  // the next result clears it.
  void setStale(const QString& why);
  QString headerText() const;
  bool isStale() const { return !stale_.isEmpty(); }
  QTableWidget* table() const { return table_; }

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void showHeader();
  // Widths of the number columns (when they changed), then the quantity column and,
  // if its width or its labels changed, the row heights.
  void fitColumns(bool numbersChanged = false);
  bool labelsChanged_ = true;
  QLabel* header_ = nullptr;
  QString title_, details_, stale_;
  QLabel* paperNote_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace cl::gui
