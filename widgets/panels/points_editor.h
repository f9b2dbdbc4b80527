// The control points of a path (polyline, Bezier, B-spline, NURBS) as a table:
// one row per point, X / Y (/ Z) columns, rows added and deleted with buttons
// (issue 17.11), instead of one line of raw JSON. Every change emits the new
// point list as the JSON text the document stores.
#pragma once

#include <QWidget>

class QPushButton;
class QTableWidget;

namespace cl::gui {

class PointsEditor : public QWidget {
  Q_OBJECT
 public:
  explicit PointsEditor(QWidget* parent = nullptr);

  // Shows `json` (an array of [x, y] or [x, y, z]) without emitting; false if it
  // is not one (the table is then left as it was).
  bool setJson(const QString& json);
  // The table as JSON ("[[0, 0], [10, 5]]"); empty when a cell is not a number.
  QString json() const;
  QTableWidget* table() const { return table_; }
  int rows() const;
  void addRow();
  void deleteSelectedRows();

 signals:
  void edited(const QString& json);

 private:
  void onCellChanged();
  void setColumns(int n);

  QTableWidget* table_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* del_ = nullptr;
  bool loading_ = false;
};

}  // namespace cl::gui
