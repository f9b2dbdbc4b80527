#include "panels/results_panel.h"

#include <QHeaderView>
#include <QLabel>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <set>

#include "io/results_io.h"
#include "panels/compact.h"
#include "plots/palette.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

// Every number of the table in the window's one readout format (4 significant
// digits, plain decimals; util/number_format.h).
QString num(double v) { return formatReadout(v, 4); }

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A row for a metrics key that the fixed rows do not cover (a paper value):
// "iterations.N.peak_mm" reads "Pass N peak", lengths show in µm, areas in mm².
MetricRow rowForKey(const std::string& key) {
  const bool mm = endsWith(key, "_mm"), mm2 = endsWith(key, "_mm2");
  const QString unit = mm ? "µm" : mm2 ? "mm²" : "";
  const double scale = mm ? 1000.0 : 1.0;
  const QStringList parts = qs(key).split('.');
  if (parts.size() == 3 && parts[0] == "iterations") {
    bool ok = false;
    const int pass = parts[1].toInt(&ok);
    if (ok) {
      QString what = parts[2];
      what.remove(QRegularExpression("_mm2?$"));
      if (what == "ise") what = "ISE";
      return {QString("Pass %1 %2").arg(pass).arg(what), key, unit, scale};
    }
  }
  return {qs(key), key, unit, scale};
}

}  // namespace

std::vector<MetricRow> metricRows(const RunOutput& out) {
  std::vector<MetricRow> rows;
  const Json& m = out.metrics;
  rows.push_back({"Contour error peak", "contour_error.peak_mm", "µm", 1000});
  rows.push_back({"Contour error mean", "contour_error.mean_mm", "µm", 1000});
  rows.push_back({"Contour error RMS", "contour_error.rms_mm", "µm", 1000});
  rows.push_back({"Contour error ISE", "contour_error.ise_mm2", "mm²", 1});
  if (m.contains("estimators"))
    for (auto it = m["estimators"].begin(); it != m["estimators"].end(); ++it) {
      const QString n = modelLabel(it.key());
      rows.push_back({n + ": E_peak", "estimators." + it.key() + ".peak_diff_mm", "µm", 1000});
      rows.push_back({n + ": E_ISE", "estimators." + it.key() + ".ise_diff_mm2", "mm²", 1});
    }
  for (const AxisSpec& a : out.scenario.axes) {
    rows.push_back({qs(a.name) + " tracking error peak", "tracking_error." + a.name + ".peak_mm", "µm", 1000});
    rows.push_back({qs(a.name) + " tracking error RMS", "tracking_error." + a.name + ".rms_mm", "µm", 1000});
  }
  for (const AxisSpec& a : out.scenario.axes)
    rows.push_back({qs(a.name) + " control effort RMS", "effort." + a.name + ".rms", "u", 1});
  const std::size_t passes = m.contains("iterations") ? m["iterations"].size() : 0;
  if (passes > 1) {
    rows.push_back({"First pass peak", "iterations.1.peak_mm", "µm", 1000});
    rows.push_back({QString("Pass %1 peak").arg(passes), "iterations." + std::to_string(passes) + ".peak_mm", "µm", 1000});
  }
  rows.push_back({"Path length", "path.length_mm", "mm", 1});
  rows.push_back({"Duration", "path.duration_s", "s", 1});
  rows.push_back({"Max chord error", "path.max_chord_error_mm", "µm", 1000});
  rows.push_back({"Samples", "samples", "", 1});
  // Paper keys that none of the rows above shows.
  const Json& paper = out.scenario.paper;
  if (paper.is_object() && paper.contains("values")) {
    std::set<std::string> have;
    for (const MetricRow& r : rows) have.insert(r.key);
    for (auto it = paper["values"].begin(); it != paper["values"].end(); ++it)
      if (!have.count(it.key())) rows.push_back(rowForKey(it.key()));
  }
  return rows;
}

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  compactMargins(lay);
  header_ = new QLabel("No result yet.", this);
  header_->setWordWrap(true);
  lay->addWidget(header_);
  paperNote_ = new QLabel(this);
  paperNote_->setWordWrap(true);
  paperNote_->setVisible(false);
  lay->addWidget(paperNote_);
  table_ = new QTableWidget(0, 4, this);
  table_->setHorizontalHeaderLabels({"Quantity", "Ours", "Paper", "Ratio"});
  table_->horizontalHeaderItem(3)->setToolTip("Ours / paper");
  table_->setWordWrap(true);
  table_->verticalHeader()->setVisible(false);
  // A quantity wraps onto as many lines as a narrow dock needs, never "...".
  table_->setTextElideMode(Qt::ElideNone);
  // Row heights and the number columns' widths are fitted once per result and per
  // resize (fitColumns), not by the headers' ResizeToContents modes: those measure
  // every cell again after each of the 56 cell updates of a result (4.6 ms of the
  // 20 ms from edit to plot, for a 20,000-sample run).
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  // The quantity takes what the numbers leave, never less than a readable
  // column (fitColumns); the table scrolls sideways rather than squash it.
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Interactive);
  for (int c = 1; c < 4; ++c) table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::Fixed);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setAlternatingRowColors(true);
  lay->addWidget(table_, 1);
}

void ResultsPanel::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  fitColumns();
}

void ResultsPanel::fitColumns(bool numbersChanged) {
  // Wide enough for "Contour error peak [µm]" on two lines.
  constexpr int kMinQuantity = 120;
  int numbers = 0;
  for (int c = 1; c < 4; ++c)
    if (!table_->isColumnHidden(c)) {
      if (numbersChanged) table_->resizeColumnToContents(c);
      numbers += table_->columnWidth(c);
    }
  const int room = table_->viewport()->width() - numbers;
  const int quantity = std::max(kMinQuantity, room);
  // The rows wrap only in the quantity column: their heights change with its width
  // or with its labels.
  if (quantity == table_->columnWidth(0) && !labelsChanged_) return;
  table_->setColumnWidth(0, quantity);
  table_->resizeRowsToContents();
  labelsChanged_ = false;
}

void ResultsPanel::showHeader() {
  QString h = QString("<b>%1</b><br>%2").arg(title_.toHtmlEscaped(), details_);
  if (!stale_.isEmpty()) h = QString("<span style='color:#b00020'><b>%1</b></span><br>").arg(stale_.toHtmlEscaped()) + h;
  header_->setText(h);
  table_->setEnabled(stale_.isEmpty());  // greyed: not the document's result
}

QString ResultsPanel::headerText() const { return header_->text(); }

void ResultsPanel::setStale(const QString& why) {
  stale_ = why;
  showHeader();
}

void ResultsPanel::setResult(const RunOutputPtr& out, const QString& title) {
  if (!out) return;
  title_ = title.isEmpty() ? qs(out->scenario.name) : title;
  // A capture (widgets/capture) was measured, not simulated: simulateMs is its analysis.
  const bool measured = out->metrics.is_object() && out->metrics.value("source", std::string()) == "capture";
  details_ = QString(measured ? "%1 samples, measured (analysed in %2 ms)" : "%1 samples, simulated in %2 ms")
                 .arg(out->result.metrics.samples)
                 .arg(formatReadout(out->simulateMs, 3));
  stale_.clear();
  showHeader();
  const Json& paper = out->scenario.paper;
  const bool hasPaper = paper.is_object() && paper.contains("values");
  table_->setColumnHidden(2, !hasPaper);
  table_->setColumnHidden(3, !hasPaper);
  paperNote_->setVisible(hasPaper);
  if (hasPaper)
    paperNote_->setText("Paper: " + qs(paper.value("source", std::string("(source not given)"))) +
                        (paper.contains("note") ? "<br><i>" + qs(paper.value("note", std::string())).toHtmlEscaped() + "</i>"
                                                : QString()));
  const std::vector<MetricRow> rows = metricRows(*out);
  if (table_->rowCount() != static_cast<int>(rows.size())) {
    table_->setRowCount(static_cast<int>(rows.size()));
    labelsChanged_ = true;
  }
  // The cells of the previous result are kept and given new texts (a live edit
  // changes the numbers, rarely the rows).
  auto cell = [this](int r, int c) {
    QTableWidgetItem* it = table_->item(r, c);
    if (!it) {
      it = new QTableWidgetItem;
      if (c > 0) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, it);
    }
    return it;
  };
  auto setText = [](QTableWidgetItem* it, const QString& t) {
    if (it->text() != t) it->setText(t);
  };
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const MetricRow& row = rows[static_cast<std::size_t>(r)];
    const Json* ours = io::metricAt(out->metrics, row.key);
    const double ov = ours && ours->is_number() ? ours->get<double>() : NAN;
    // The unit goes with the quantity, so the number columns stay narrow and the
    // quantity keeps its room in a narrow dock.
    const QString labelText = row.unit.isEmpty() ? row.label : row.label + " [" + row.unit + "]";
    QTableWidgetItem* label = cell(r, 0);
    if (label->text() != labelText) {
      label->setText(labelText);
      labelsChanged_ = true;
    }
    label->setToolTip(qs(row.key));
    setText(cell(r, 1), num(ov * row.scale));
    QString pv, ratio;
    if (hasPaper && paper["values"].contains(row.key) && paper["values"][row.key].is_number()) {
      const double p = paper["values"][row.key].get<double>();
      pv = num(p * row.scale);
      ratio = p != 0 && std::isfinite(ov) ? formatReadout(ov / p, 3) : QString("–");
    }
    setText(cell(r, 2), pv);
    setText(cell(r, 3), ratio);
  }
  fitColumns(true);
}

}  // namespace cl::gui
