#include "panels/points_editor.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

#include "util/field_error.h"
#include "util/json_doc.h"
#include "util/number_format.h"

namespace cl::gui {

PointsEditor::PointsEditor(QWidget* parent) : QWidget(parent) {
  useNumericLocale(this);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(0, 2, this);
  table_->setHorizontalHeaderLabels({"X [mm]", "Y [mm]"});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setMinimumHeight(120);
  table_->setMaximumHeight(220);
  lay->addWidget(table_);
  auto* row = new QHBoxLayout;
  // Short labels (the tooltips say more): the Path form must not widen when a path
  // becomes a polyline, or the dock, and with it the XY view, would move while drawing.
  add_ = new QPushButton("Add", this);
  add_->setToolTip("Adds a point after the selected one (or at the end), half-way to the next");
  del_ = new QPushButton("Delete", this);
  del_->setToolTip("Deletes the selected points");
  // The style's 80 px floor for a text button would make the pair 166 px wide.
  for (QPushButton* b : {add_, del_}) b->setMinimumWidth(b->fontMetrics().horizontalAdvance(b->text()) + 20);
  row->addWidget(add_);
  row->addWidget(del_);
  row->addStretch(1);
  lay->addLayout(row);
  connect(add_, &QPushButton::clicked, this, &PointsEditor::addRow);
  connect(del_, &QPushButton::clicked, this, &PointsEditor::deleteSelectedRows);
  connect(table_, &QTableWidget::cellChanged, this, &PointsEditor::onCellChanged);
}

int PointsEditor::rows() const { return table_->rowCount(); }

void PointsEditor::setColumns(int n) {
  table_->setColumnCount(n);
  QStringList h{"X [mm]", "Y [mm]"};
  if (n == 3) h << "Z [mm]";
  table_->setHorizontalHeaderLabels(h);
}

bool PointsEditor::setJson(const QString& text) {
  const Json j = Json::parse(text.toStdString(), nullptr, false);
  if (j.is_discarded() || !j.is_array()) return false;
  int cols = 2;
  for (const Json& p : j) {
    if (!p.is_array() || p.size() < 2 || p.size() > 3) return false;
    for (const Json& c : p)
      if (!c.is_number()) return false;
    cols = std::max(cols, static_cast<int>(p.size()));
  }
  // The same points (the document echoing an edit): keep the selection and focus.
  const Json mine = Json::parse(json().toStdString(), nullptr, false);
  if (!mine.is_discarded() && mine == j && !hasFieldError(table_)) return true;
  loading_ = true;
  const QSignalBlocker b(table_);
  setColumns(cols);
  table_->setRowCount(static_cast<int>(j.size()));
  for (int r = 0; r < table_->rowCount(); ++r)
    for (int c = 0; c < cols; ++c) {
      const Json& p = j[static_cast<std::size_t>(r)];
      const double v = c < static_cast<int>(p.size()) ? p[static_cast<std::size_t>(c)].get<double>() : 0.0;
      auto* item = new QTableWidgetItem(formatNumber(v));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  setFieldError(table_, QString());
  loading_ = false;
  return true;
}

QString PointsEditor::json() const {
  const QLocale c = numericLocale();
  QStringList pts;
  for (int r = 0; r < table_->rowCount(); ++r) {
    QStringList xyz;
    for (int col = 0; col < table_->columnCount(); ++col) {
      const QTableWidgetItem* it = table_->item(r, col);
      bool ok = false;
      const double v = it ? c.toDouble(it->text().trimmed(), &ok) : 0.0;
      if (!ok) return QString();
      xyz << formatNumber(v, 12);
    }
    pts << "[" + xyz.join(", ") + "]";
  }
  return "[" + pts.join(", ") + "]";
}

void PointsEditor::onCellChanged() {
  if (loading_) return;
  const QString j = json();
  if (j.isEmpty()) {
    // Keep what was typed, say what is wrong; the path keeps its points.
    setFieldError(table_, "Every cell needs a number (e.g. 12.5); the path keeps its last valid points.");
    return;
  }
  setFieldError(table_, QString());
  emit edited(j);
}

void PointsEditor::addRow() {
  const int cols = table_->columnCount();
  int at = table_->rowCount();
  const auto sel = table_->selectionModel()->selectedRows();
  if (!sel.isEmpty()) at = sel.last().row() + 1;
  // Half-way between the neighbours, or one step beyond the last point.
  auto cell = [&](int r, int c) {
    const QTableWidgetItem* it = table_->item(r, c);
    return it ? numericLocale().toDouble(it->text()) : 0.0;
  };
  std::vector<double> v(static_cast<std::size_t>(cols), 0.0);
  const int n = table_->rowCount();
  for (int c = 0; c < cols; ++c) {
    if (n == 0) v[c] = 0;
    else if (at < n && at > 0) v[c] = (cell(at - 1, c) + cell(at, c)) / 2;
    else if (at == 0) v[c] = cell(0, c) - 1;
    else v[c] = n >= 2 ? 2 * cell(n - 1, c) - cell(n - 2, c) : cell(n - 1, c) + 1;
  }
  {
    const QSignalBlocker b(table_);
    table_->insertRow(at);
    for (int c = 0; c < cols; ++c) {
      auto* item = new QTableWidgetItem(formatNumber(v[static_cast<std::size_t>(c)]));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(at, c, item);
    }
  }
  table_->selectRow(at);
  onCellChanged();
}

void PointsEditor::deleteSelectedRows() {
  std::set<int> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows.insert(i.row());
  if (rows.empty() && table_->currentRow() >= 0) rows.insert(table_->currentRow());
  if (rows.empty()) return;
  {
    const QSignalBlocker b(table_);
    for (auto it = rows.rbegin(); it != rows.rend(); ++it) table_->removeRow(*it);
  }
  onCellChanged();
}

}  // namespace cl::gui
