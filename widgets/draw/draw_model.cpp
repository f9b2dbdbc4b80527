#include "draw/draw_model.h"

#include <algorithm>

#include "document/scenario_document.h"

namespace cl::gui {

DrawModel::DrawModel(ScenarioDocument* doc, QObject* parent) : QObject(parent), doc_(doc) {
  connect(doc_, &ScenarioDocument::changed, this, &DrawModel::syncFromDocument);
  connect(doc_, &ScenarioDocument::documentReset, this, [this]() {
    basePath_.reset();
    pts_.clear();
    z_.clear();
    selected_ = -1;
    // A new document starts a new drawing of the first kind, unless its path is
    // itself a drawing (then its kind).
    kind_ = "polyline";
    syncFromDocument();
    emit pointsChanged();
  });
}

bool DrawModel::drawable(const std::string& t) { return t == "polyline" || t == "bezier" || t == "bspline"; }

void DrawModel::setSelected(int i) {
  if (i < -1 || i >= static_cast<int>(pts_.size())) i = -1;
  if (i == selected_) return;
  selected_ = i;
  emit pointsChanged();
}

Json DrawModel::pathJson() const {
  Json pts = Json::array();
  const bool flat = std::all_of(z_.begin(), z_.end(), [](double z) { return z == 0.0; });
  for (std::size_t i = 0; i < pts_.size(); ++i) {
    Json p = Json::array({pts_[i].x(), pts_[i].y()});
    if (!flat) p.push_back(z_[i]);
    pts.push_back(p);
  }
  Json j = {{"type", kind_.toStdString()}, {"points", pts}};
  if (kind_ == "bspline") j["degree"] = std::min<long long>(3, static_cast<long long>(pts_.size()) - 1);
  return j;
}

void DrawModel::insertPoint(int i, const QPointF& p, std::optional<double> zIn) {
  i = std::clamp(i, 0, static_cast<int>(pts_.size()));
  if (pts_.empty() && !basePath_) basePath_ = doc_->scenario().path;
  // A new point between others takes the height of its neighbour.
  const double z = zIn ? *zIn : zAt(std::min(i, static_cast<int>(z_.size())) - 1);
  pts_.insert(pts_.begin() + i, p);
  z_.insert(z_.begin() + i, z);
  selected_ = i;
  push();
}

void DrawModel::movePoint(int i, const QPointF& p) {
  if (i < 0 || i >= static_cast<int>(pts_.size())) return;
  pts_[static_cast<std::size_t>(i)] = p;
  push();
}

void DrawModel::removePoint(int i) {
  if (i < 0 || i >= static_cast<int>(pts_.size())) return;
  pts_.erase(pts_.begin() + i);
  z_.erase(z_.begin() + i);
  if (selected_ >= static_cast<int>(pts_.size())) selected_ = static_cast<int>(pts_.size()) - 1;
  push();
}

void DrawModel::setKind(const QString& kind) {
  if (!drawable(kind.toStdString()) || kind == kind_) return;
  kind_ = kind;
  if (complete()) doc_->setPath(pathJson(), "Draw as " + kind);
  emit pointsChanged();
}

void DrawModel::startNew() {
  // The path the new drawing replaces, restored if it ends up with too few points.
  if (complete() && drawable(doc_->scenario().path.value("type", std::string())))
    basePath_.reset();
  else
    basePath_ = doc_->scenario().path;
  pts_.clear();
  z_.clear();
  selected_ = -1;
  emit pointsChanged();
}

void DrawModel::push() {
  pushing_ = true;
  if (complete()) doc_->replacePath(pathJson());
  else if (basePath_) doc_->replacePath(*basePath_);
  pushing_ = false;
  emit pointsChanged();
}

void DrawModel::syncFromDocument() {
  if (pushing_) return;
  const Json& path = doc_->scenario().path;
  const std::string type = path.is_object() ? path.value("type", std::string()) : std::string();
  if (!drawable(type) || !path.contains("points") || !path["points"].is_array()) {
    // Not a drawing: keep a drawing in progress that has too few points.
    if (complete()) {
      pts_.clear();
      z_.clear();
      selected_ = -1;
      emit pointsChanged();
    }
    return;
  }
  std::vector<QPointF> pts;
  std::vector<double> zs;
  for (const Json& p : path["points"])
    if (p.is_array() && p.size() >= 2 && p[0].is_number() && p[1].is_number()) {
      pts.emplace_back(p[0].get<double>(), p[1].get<double>());
      zs.push_back(p.size() >= 3 && p[2].is_number() ? p[2].get<double>() : 0.0);
    }
  const QString kind = QString::fromStdString(type);
  if (pts == pts_ && zs == z_ && kind == kind_) return;
  pts_ = std::move(pts);
  z_ = std::move(zs);
  kind_ = kind;
  basePath_.reset();
  if (selected_ >= static_cast<int>(pts_.size())) selected_ = -1;
  emit pointsChanged();
}

}  // namespace cl::gui
