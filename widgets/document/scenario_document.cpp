#include "document/scenario_document.h"

#include <algorithm>
#include <cmath>

#include <QFileInfo>

#include "document/edit_command.h"
#include "estimate/contour_estimator.h"
#include "geometry/path_json.h"
#include "sim/scenario.h"

namespace cl::gui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

// A value as an undo text shows it: short, one line.
QString shortText(const QString& t) {
  QString s = t.simplified();
  if (s.isEmpty()) return "(none)";
  return s.size() > 28 ? s.left(26) + "…" : s;
}

QString modelName(const ModelDesc* d, const std::string& type) {
  if (d && !d->label.empty()) return qs(d->label);
  return type.empty() || type == "none" ? QString("none") : qs(type);
}

// The label of a key in a block ("proportional gain"), lower case as it follows
// the block's name; the key itself when the block does not declare it.
QString keyLabel(const Scenario& s, const Target& t, const std::string& key) {
  const ModelDesc* d = descAt(s, t);
  const ParamDesc* p = d ? d->find(key) : nullptr;
  if (!p || p->label.empty()) return qs(key);
  QString l = qs(p->label);
  // "Proportional gain" -> "proportional gain", but "K_T" and "PID" stay.
  if (l.size() > 1 && l[0].isUpper() && l[1].isLower()) l[0] = l[0].toLower();
  return l;
}

// The value of a key as the document holds it now, as text.
QString currentText(const Scenario& s, const Target& t, const std::string& key) {
  if (t.block == Block::Path) {
    if (!s.path.is_object() || !s.path.contains(key)) return "(none)";
    const Json& v = s.path[key];
    if (v.is_number()) return numberText(v.get<double>());
    if (v.is_boolean()) return v.get<bool>() ? "on" : "off";
    return shortText(qs(pathValueToText(v)));
  }
  const ParamValues* pv = valuesAt(s, t);
  if (!pv) return "(none)";
  for (const auto& [k, v] : pv->texts())
    if (k == key) return shortText(qs(v));
  if (!pv->has(key)) return "off";
  const ModelDesc* d = descAt(s, t);
  const ParamDesc* p = d ? d->find(key) : nullptr;
  if (p && p->kind == ParamKind::Bool) return pv->get(key) != 0 ? "on" : "off";
  return numberText(pv->get(key));
}

}  // namespace

QString numberText(double v) { return QString::number(v, 'g', 6); }

QString changeText(const QString& what, const QString& from, const QString& to) {
  return what + " " + from + " → " + to;
}

ScenarioDocument::ScenarioDocument(QObject* parent) : QObject(parent) {}

std::shared_ptr<const geo::Curve> ScenarioDocument::pathHint() const {
  return hint_ && hintJson_ == s_.path ? hint_ : nullptr;
}

namespace {

// One load as an undo step: the document before and after, file name included.
class LoadCommand : public QUndoCommand {
 public:
  LoadCommand(ScenarioDocument* doc, ScenarioDocument::State before, ScenarioDocument::State after,
              const QString& text)
      : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { doc_->restore(before_); }
  void redo() override { doc_->restore(after_); }

 private:
  ScenarioDocument* doc_;
  ScenarioDocument::State before_, after_;
};

}  // namespace

void ScenarioDocument::load(io::LoadedScenario ls, const QString& file) {
  State after{std::move(ls.scenario), file, Json(), std::move(ls.path)};
  after.hintJson = after.scenario.path;
  if (!loaded_) {
    // Nothing to go back to: the history starts here.
    loaded_ = true;
    undo_.clear();
    restore(after);
    undo_.setClean();
    return;
  }
  const QString name = after.scenario.name.empty() ? QFileInfo(file).fileName() : qs(after.scenario.name);
  undo_.push(new LoadCommand(this, state(), std::move(after), "Open " + (name.isEmpty() ? QString("scenario") : name)));
  undo_.setClean();
}

void ScenarioDocument::restore(const State& st) {
  s_ = st.scenario;
  file_ = st.file;
  hintJson_ = st.hintJson;
  hint_ = st.hint;
  emit fileNameChanged(file_);
  emit documentReset();
  emit changed();
}

void ScenarioDocument::markSaved(const QString& file) {
  file_ = file;
  undo_.setClean();
  emit fileNameChanged(file_);
}

void ScenarioDocument::replace(const Scenario& s) {
  s_ = s;
  emit changed();
}

void ScenarioDocument::replacePath(const Json& path) {
  if (s_.path == path) return;
  s_.path = path;
  emit changed();
}

void ScenarioDocument::edit(const QString& text, const std::function<void(Scenario&)>& change,
                            const QString& mergeKey) {
  Scenario after = s_;
  change(after);
  // Scenario has no operator==; its JSON form compares every field that matters.
  if (io::scenarioToJson(after) == io::scenarioToJson(s_) && after.baseDir == s_.baseDir) return;
  undo_.push(new EditScenarioCommand(this, s_, std::move(after), text, mergeKey));
}

void ScenarioDocument::setNumber(const Target& t, const std::string& key, double v) {
  const QString name = qs(targetName(s_, t) + "." + key);
  const ModelDesc* d0 = descAt(s_, t);
  const ParamDesc* p0 = d0 ? d0->find(key) : nullptr;
  const QString what = qs(targetLabel(s_, t)) + " " + keyLabel(s_, t, key);
  const QString to = p0 && p0->kind == ParamKind::Bool ? QString(v != 0 ? "on" : "off") : numberText(v);
  edit(changeText(what, currentText(s_, t, key), to), [&](Scenario& s) {
    if (t.block == Block::Path) {
      const ModelDesc* d = descAt(s, t);
      const ParamDesc* p = d ? d->find(key) : nullptr;
      if (p && p->kind == ParamKind::Bool) s.path[key] = v != 0;
      else if (p && p->kind == ParamKind::Integer) s.path[key] = static_cast<long long>(std::llround(v));
      else s.path[key] = v;
      return;
    }
    if (ParamValues* pv = valuesAt(s, t)) pv->set(key, v);
  }, name);
}

void ScenarioDocument::setText(const Target& t, const std::string& key, const std::string& v) {
  // Text edits are discrete (a field committed, a row added or deleted in the
  // points table): each is its own step, they do not merge like a drag.
  const QString what = qs(targetLabel(s_, t)) + " " + keyLabel(s_, t, key);
  edit(changeText(what, currentText(s_, t, key), shortText(qs(v))), [&](Scenario& s) {
    if (t.block == Block::Path) {
      if (v.empty()) s.path.erase(key);
      else s.path[key] = pathValueFromText(v);
      return;
    }
    if (ParamValues* pv = valuesAt(s, t)) pv->setText(key, v);
  });
}

void ScenarioDocument::clearKey(const Target& t, const std::string& key) {
  edit("Switch off " + qs(targetLabel(s_, t)) + " " + keyLabel(s_, t, key), [&](Scenario& s) {
    if (t.block == Block::Path) s.path.erase(key);
    else if (ParamValues* pv = valuesAt(s, t)) pv->erase(key);
  });
}

void ScenarioDocument::setModelType(const Target& t, const std::string& type) {
  const ModelDesc* now = descAt(s_, t);
  const ModelDesc* next = findModel(tableAt(t), type);
  const QString what = qs(targetLabel(s_, t)) + (t.block == Block::Path ? " type" : "");
  edit(changeText(what, modelName(now, typeAt(s_, t)), modelName(next, type)), [&](Scenario& s) {
    if (t.block == Block::Path) {
      s.path = starterPath(type, s.path);
      return;
    }
    if (t.block == Block::Estimator) {
      s.estimator = type;
      const ModelDesc* d = findModel(estimatorDescs(), type);
      s.estimatorParams = d ? defaultValues(*d) : ParamValues{};
      return;
    }
    ModelConfig* m = modelAt(s, t);
    if (!m) return;
    m->type = type;
    const ModelDesc* d = descAt(s, t);
    m->values = d ? defaultValues(*d) : ParamValues{};
  });
}

void ScenarioDocument::setCompareEstimators(const std::vector<std::string>& names) {
  edit("Estimators compared on every run", [&](Scenario& s) { s.compareEstimators = names; });
}

void ScenarioDocument::setPath(const Json& path, const QString& what) {
  edit(what, [&](Scenario& s) { s.path = path; });
}

void ScenarioDocument::setAxisCount(int n) {
  n = std::clamp(n, 2, 3);
  edit(n == 3 ? "Add the Z axis" : "Remove the Z axis", [n](Scenario& s) {
    if (n == 3 && s.axes.size() == 2) {
      AxisSpec z = s.axes[1];
      // A new string, not an assignment of "z": GCC 12 reports a false -Wrestrict
      // on basic_string::replace for the latter.
      z.name = std::string(1, 'z');
      s.axes.push_back(z);
    } else if (n == 2 && s.axes.size() == 3) {
      s.axes.pop_back();
    }
  });
}

Json pathValueFromText(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return text;
  const char c = text[first];
  if (c == '[' || c == '{' || c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9')) {
    Json j = Json::parse(text, nullptr, false);
    if (!j.is_discarded()) return j;
  }
  return text;
}

std::string pathValueToText(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

Json starterPath(const std::string& type, const Json& current) {
  // Where the current path lies: its centre and a size, from whatever keys it has.
  double cx = 10, cy = 10, half = 10;
  auto fromPoints = [&](const Json& pts) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Json& p : pts)
      if (p.is_array() && p.size() >= 2 && p[0].is_number() && p[1].is_number()) {
        x0 = std::min(x0, p[0].get<double>());
        x1 = std::max(x1, p[0].get<double>());
        y0 = std::min(y0, p[1].get<double>());
        y1 = std::max(y1, p[1].get<double>());
      }
    if (x1 < x0) return;
    cx = (x0 + x1) / 2;
    cy = (y0 + y1) / 2;
    half = std::max({(x1 - x0) / 2, (y1 - y0) / 2, 1.0});
  };
  if (current.is_object()) {
    if (current.contains("center") && current.contains("radius") && current["radius"].is_number() &&
        current["center"].is_array() && current["center"].size() >= 2) {
      cx = current["center"][0].get<double>();
      cy = current["center"][1].get<double>();
      half = current["radius"].get<double>();
    } else if (current.contains("points")) {
      fromPoints(current["points"]);
    } else if (current.contains("from") && current.contains("to")) {
      fromPoints(Json::array({current["from"], current["to"]}));
    }
  }
  Json p = Json::object();
  p["type"] = type;
  if (const ModelDesc* d = findModel(pathTypeDescs(), type)) {
    for (const ParamDesc& k : d->params) {
      if (k.optional) continue;
      switch (k.kind) {
        case ParamKind::Real: p[k.key] = k.def; break;
        case ParamKind::Integer: p[k.key] = static_cast<long long>(k.def); break;
        case ParamKind::Bool: p[k.key] = k.def != 0; break;
        case ParamKind::Choice: p[k.key] = k.defText; break;
        case ParamKind::Text:
          if (!k.defText.empty()) p[k.key] = pathValueFromText(k.defText);
          break;
      }
    }
  }
  auto pt = [](double x, double y) { return Json::array({x, y}); };
  const double x0 = cx - half, x1 = cx + half, y0 = cy - half, y1 = cy + half;
  // Geometry keys get values around the current path; the rest keep their defaults.
  if (p.contains("radius")) p["radius"] = half;
  if (type == "line") {
    p["from"] = pt(x0, y0);
    p["to"] = pt(x1, y1);
  } else if (type == "circle" || type == "arc" || type == "helix" || type == "involute" ||
             type == "circular_test") {
    p["center"] = pt(cx, cy);
    if (type == "helix") p["center"] = Json::array({cx, cy, 0.0});
    if (type == "involute") p["base_radius"] = half / 8;
  } else if (type == "parabola") {
    p["h"] = cx;
    p["k"] = y0;
    p["x_from"] = x0;
    p["x_to"] = x1;
    p["a"] = (y1 - y0) / (half * half);
  } else if (type == "polyline" || type == "bezier" || type == "bspline" || type == "nurbs") {
    if (current.is_object() && current.contains("points") && current["points"].is_array() &&
        current["points"].size() >= 4)
      p["points"] = current["points"];
    else
      p["points"] = Json::array({pt(x0, y0), pt(x0 + half, y1), pt(x1 - half / 2, y0), pt(x1, y1)});
    if (type == "nurbs") p["weights"] = Json::array({1, 1, 1, 1});
    if (type == "nurbs" || type == "bspline")
      p["degree"] = std::min<long long>(3, static_cast<long long>(p["points"].size()) - 1);
    if (type == "nurbs") {
      Json w = Json::array();
      for (std::size_t i = 0; i < p["points"].size(); ++i) w.push_back(1.0);
      p["weights"] = w;
    }
  } else if (type == "composite") {
    p["segments"] = Json::array({current.is_object() && current.contains("type") ? current
                                                                                    : Json{{"type", "line"},
                                                                                           {"from", pt(x0, y0)},
                                                                                           {"to", pt(x1, y1)}}});
  }
  return p;
}

}  // namespace cl::gui
