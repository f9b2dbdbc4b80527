#include "tuning/variable_list.h"

#include <QHeaderView>

#include <algorithm>
#include <cmath>
#include <optional>

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "io/scenario_io.h"
#include "tune/variables.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

enum Col { ColKey, ColMin, ColMax, ColLog, ColCount };

// The numeric keys of a model's description, as dotted scenario keys.
void addKeys(std::vector<std::string>& out, const std::string& prefix, const ModelDesc* d) {
  if (!d) return;
  for (const ParamDesc& p : d->params)
    if (p.kind == ParamKind::Real || p.kind == ParamKind::Integer) out.push_back(prefix + p.key);
}

std::vector<std::string> tunableKeys(const Scenario& s) {
  std::vector<std::string> keys;
  for (const AxisSpec& a : s.axes)
    addKeys(keys, "axes." + a.name + ".controller.", findModel(axisControllerDescs(), a.controller.type));
  if (s.contourController.type != "none")
    addKeys(keys, "contour.controller.", findModel(contourControllerDescs(), s.contourController.type));
  return keys;
}

std::optional<tune::ParamTarget> targetOf(const Scenario& s, const Json& written, const std::string& key) {
  try {
    return tune::resolveTarget(s, written, key);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

QTableWidgetItem* cell(const QString& text, bool editable, bool checkable = false) {
  auto* it = new QTableWidgetItem(text);
  if (!editable) it->setFlags(it->flags() & ~Qt::ItemIsEditable);
  if (checkable) {
    it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
    it->setCheckState(Qt::Unchecked);
  }
  return it;
}

}  // namespace

QString shortKey(const std::string& key) {
  const QStringList parts = QString::fromStdString(key).split('.');
  if (parts.size() == 4 && parts[0] == "axes") return parts[1] + " " + parts[3];
  if (parts.size() == 3 && parts[0] == "contour") return "contour " + parts[2];
  return QString::fromStdString(key);
}

VariableList::VariableList(QWidget* parent) : QTableWidget(0, ColCount, parent) {
  setHorizontalHeaderLabels({"variable", "min", "max", "log"});
  horizontalHeaderItem(ColKey)->setToolTip("Tick the scenario keys the optimiser may change");
  horizontalHeaderItem(ColMin)->setToolTip("Lower bound (double-click to edit)");
  horizontalHeaderItem(ColMax)->setToolTip("Upper bound (double-click to edit)");
  horizontalHeaderItem(ColLog)->setToolTip("Search on a log scale (needs min > 0)");
  verticalHeader()->setVisible(false);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // The key takes what is left and elides ("x derivative_fi…"; the tooltip has it whole).
  horizontalHeader()->setSectionResizeMode(ColKey, QHeaderView::Stretch);
  setTextElideMode(Qt::ElideRight);
  setWordWrap(false);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setMinimumSize(160, 120);
  setToolTip("Variables: the numeric keys of the axis controllers and the contour controller");
  connect(this, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* it) {
    if (filling_ || it->row() >= static_cast<int>(keys_.size()) || it->column() == ColKey) return;
    userBounds_[static_cast<std::size_t>(it->row())] = true;
  });
}

std::vector<std::string> VariableList::keys() const { return keys_; }

std::vector<std::string> VariableList::tickedKeys() const {
  std::vector<std::string> k;
  for (int i = 0; i < static_cast<int>(keys_.size()); ++i)
    if (item(i, ColKey)->checkState() == Qt::Checked) k.push_back(keys_[static_cast<std::size_t>(i)]);
  return k;
}

void VariableList::setTicked(const std::string& key, bool on) {
  for (int i = 0; i < static_cast<int>(keys_.size()); ++i)
    if (keys_[static_cast<std::size_t>(i)] == key) item(i, ColKey)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
}

void VariableList::setBounds(const std::string& key, double min, double max, bool log) {
  for (int i = 0; i < static_cast<int>(keys_.size()); ++i) {
    if (keys_[static_cast<std::size_t>(i)] != key) continue;
    item(i, ColMin)->setText(formatNumber(min));
    item(i, ColMax)->setText(formatNumber(max));
    item(i, ColLog)->setCheckState(log ? Qt::Checked : Qt::Unchecked);
    userBounds_[static_cast<std::size_t>(i)] = true;
  }
}

bool VariableList::sync(const Scenario& s) {
  const std::vector<std::string> k = tunableKeys(s);
  const bool changed = k != keys_;
  if (changed) rebuild(k);
  const Json written = io::scenarioToJson(s);
  for (int i = 0; i < static_cast<int>(keys_.size()); ++i) refreshRow(s, written, i);
  return changed;
}

void VariableList::rebuild(const std::vector<std::string>& keys) {
  filling_ = true;
  keys_ = keys;
  userBounds_.assign(keys.size(), false);
  setRowCount(static_cast<int>(keys.size()));
  for (int i = 0; i < static_cast<int>(keys.size()); ++i) {
    setItem(i, ColKey, cell(shortKey(keys[static_cast<std::size_t>(i)]), false, true));
    setItem(i, ColMin, cell("", true));
    setItem(i, ColMax, cell("", true));
    setItem(i, ColLog, cell("", false, true));
  }
  filling_ = false;
}

void VariableList::refreshRow(const Scenario& s, const Json& written, int row) {
  const std::string& key = keys_[static_cast<std::size_t>(row)];
  const auto t = targetOf(s, written, key);
  if (!t) return;
  const double v = tune::currentValue(s, *t);
  const ParamDesc& d = *t->desc;
  filling_ = true;
  item(row, ColKey)->setToolTip(QString::fromStdString(key + ": " + d.label + (d.unit.empty() ? "" : " [" + d.unit + "]") +
                                                       ", now ") +
                                (std::isfinite(v) ? formatNumber(v, 6) : QString("not set")) + ". " +
                                QString::fromStdString(d.doc));
  if (!userBounds_[static_cast<std::size_t>(row)]) {
    // The current value /10 ... x10 on a log scale, inside the parameter's range;
    // a zero gain gets a linear range from its lower limit.
    const bool log = std::isfinite(v) && v > 0;
    double lo, hi;
    if (log) {
      lo = std::max(v / 10, d.min > 0 ? d.min : 0.0);
      hi = std::min(v * 10, d.max);
    } else {
      lo = std::isfinite(d.min) ? std::max(d.min, 0.0) : 0.0;
      hi = std::min(d.def > 0 ? 10 * d.def : 1.0, d.max);
    }
    item(row, ColMin)->setText(formatNumber(lo, 6));
    item(row, ColMax)->setText(formatNumber(hi, 6));
    item(row, ColLog)->setCheckState(log ? Qt::Checked : Qt::Unchecked);
  }
  filling_ = false;
}

void VariableList::preTick(const Scenario& s, int axis) {
  const Json written = io::scenarioToJson(s);
  const std::string axisPrefix = axis >= 0 && axis < s.naxes() ? "axes." + s.axes[axis].name + ".controller." : "-";
  for (int i = 0; i < static_cast<int>(keys_.size()); ++i) {
    const std::string& k = keys_[static_cast<std::size_t>(i)];
    bool on = false;
    if (k.starts_with(axisPrefix) || k.starts_with("contour.controller.")) {
      const auto t = targetOf(s, written, k);
      const double v = t ? tune::currentValue(s, *t) : 0.0;
      on = t && t->desc->tunable && std::isfinite(v) && v > 0;
    }
    item(i, ColKey)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
}

bool VariableList::variables(const Scenario& s, const Json& written, std::vector<tune::TuneVariable>& out,
                             QString* error) const {
  auto fail = [error](const QString& why) {
    if (error) *error = why;
    return false;
  };
  out.clear();
  for (int i = 0; i < static_cast<int>(keys_.size()); ++i) {
    if (item(i, ColKey)->checkState() != Qt::Checked) continue;
    tune::TuneVariable v;
    v.key = keys_[static_cast<std::size_t>(i)];
    const QString k = QString::fromStdString(v.key);
    bool ok1 = false, ok2 = false;
    v.min = numericLocale().toDouble(item(i, ColMin)->text().trimmed(), &ok1);
    v.max = numericLocale().toDouble(item(i, ColMax)->text().trimmed(), &ok2);
    v.log = item(i, ColLog)->checkState() == Qt::Checked;
    if (!ok1 || !ok2) return fail(k + ": min and max must be numbers");
    if (!(v.min < v.max)) return fail(k + ": max must be greater than min");
    if (v.log && !(v.min > 0)) return fail(k + ": a log-scale variable needs min > 0");
    try {
      v.targets.push_back(tune::resolveTarget(s, written, v.key));
    } catch (const InputError& e) {
      return fail(QString::fromStdString(e.message()));
    }
    const ParamDesc& d = *v.targets.front().desc;
    if (!d.inRange(v.min) || !d.inRange(v.max))
      return fail(k + ": the bounds must lie in the parameter's range " + QString::fromStdString(d.rangeText()));
    out.push_back(std::move(v));
  }
  if (out.empty()) return fail("Tick at least one variable.");
  return true;
}

}  // namespace cl::gui
