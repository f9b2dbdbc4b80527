// The control points of a path drawn in the XY plot (polyline, Bezier or
// B-spline). The undo commands change it; it writes the path into the document
// (without an undo step of its own) whenever the points make a valid path.
// While a new drawing has too few points, the document keeps the path it had
// before the drawing began.
#pragma once

#include <QObject>
#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

#include "util/json_doc.h"

namespace cl::gui {

class ScenarioDocument;

class DrawModel : public QObject {
  Q_OBJECT
 public:
  explicit DrawModel(ScenarioDocument* doc, QObject* parent = nullptr);

  static bool drawable(const std::string& pathType);
  const std::vector<QPointF>& points() const { return pts_; }
  QString kind() const { return kind_; }
  int selected() const { return selected_; }
  void setSelected(int i);
  // Enough points for the kind (2 for all three kinds; a B-spline's degree is
  // min(3, points - 1)).
  bool complete() const { return pts_.size() >= 2; }
  Json pathJson() const;

  // Changed by the undo commands only.
  // `z` is the height of a 3-D point; without it the point takes its neighbour's.
  void insertPoint(int i, const QPointF& p, std::optional<double> z = std::nullopt);
  double zAt(int i) const { return i >= 0 && i < static_cast<int>(z_.size()) ? z_[static_cast<std::size_t>(i)] : 0.0; }
  void movePoint(int i, const QPointF& p);
  void removePoint(int i);

  // Another kind for the same points: an undoable edit of the document's path.
  void setKind(const QString& kind);
  // Starts an empty drawing of the current kind (an undoable edit when the
  // document's path is a drawing).
  void startNew();

 signals:
  void pointsChanged();

 private:
  void push();
  void syncFromDocument();

  ScenarioDocument* doc_;
  std::vector<QPointF> pts_;
  std::vector<double> z_;  // heights of 3-D control points, kept through 2-D edits
  QString kind_ = "polyline";
  int selected_ = -1;
  std::optional<Json> basePath_;  // the document's path before this drawing began
  bool pushing_ = false;
};

}  // namespace cl::gui
