#include "panels/param_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

#include "panels/compact.h"
#include "panels/points_editor.h"
#include "panels/slider_spin.h"
#include "util/field_error.h"
#include "util/help_text.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

// Integer parameters with ranges beyond int (seeds) are edited as numbers.
bool fitsInt(const ParamDesc& p) {
  return std::isfinite(p.min) && std::isfinite(p.max) && p.min >= -2e9 && p.max <= 2e9;
}

}  // namespace

QString ParamForm::labelFor(const ParamDesc& p) {
  QString l = qs(p.label);
  if (!p.unit.empty()) l += " [" + qs(p.unit) + "]";
  return l;
}

QString ParamForm::tooltipFor(const ParamDesc& p) {
  QString t = "<p>" + helpHtml(p.doc) + "</p><p><i>" + qs(p.key);
  const std::string range = p.rangeText();
  if (!range.empty()) t += ": " + qs(range).toHtmlEscaped();
  if (p.kind == ParamKind::Choice) {
    QStringList c;
    for (const auto& s : p.choices) c << qs(s);
    t += ": one of " + c.join(", ");
  }
  if (p.logScale) t += " (log-scale slider)";
  if (p.required) t += "; required in a scenario file";
  return t + "</i></p>";
}

QString ParamForm::arrayProblem(const ParamDesc& p, const QString& text) {
  if (!p.array || text.trimmed().isEmpty()) return QString();
  const Json j = Json::parse(text.toStdString(), nullptr, false);
  const bool point = p.doc.find("[x, y] or [x, y, z]") != std::string::npos && p.key != "points";
  auto numbers = [](const Json& a) {
    if (!a.is_array()) return false;
    for (const Json& x : a)
      if (!x.is_number()) return false;
    return true;
  };
  if (point) {
    if (j.is_discarded() || !numbers(j) || j.size() < 2 || j.size() > 3)
      return "Not a point: write [x, y] or [x, y, z] in mm, e.g. [10, 0]. The path keeps its last valid value.";
    return QString();
  }
  if (j.is_discarded() || !j.is_array())
    return "Not a list: write it in brackets, e.g. [1, 2, 3]. The path keeps its last valid value.";
  if (p.key == "segments") return QString();
  if (p.key == "points") {
    for (const Json& x : j)
      if (!numbers(x) || x.size() < 2 || x.size() > 3)
        return "Every point needs [x, y] or [x, y, z] in mm. The path keeps its last valid value.";
    return QString();
  }
  if (!numbers(j)) return "Every entry must be a number. The path keeps its last valid value.";
  return QString();
}

QString ParamForm::errorOf(const std::string& key) const {
  if (auto* ss = qobject_cast<SliderSpin*>(editor(key))) return ss->error();
  return fieldError(editor(key));
}

void ParamForm::showError(const std::string& key, const QString& why) {
  if (QWidget* ed = editor(key); ed && !qobject_cast<SliderSpin*>(ed)) setFieldError(ed, why);
  auto it = errors_.find(key);
  if (it == errors_.end()) return;
  it->second->setText(why);
  it->second->setVisible(!why.isEmpty());
}

ParamForm::ParamForm(const ModelDesc& desc, QWidget* parent) : QWidget(parent), desc_(desc) {
  // One number format in every field, whatever the desktop's locale.
  useNumericLocale(this);
  form_ = new QFormLayout(this);
  form_->setContentsMargins(0, 0, 0, 0);
  // Labels wrap inside their column instead of pushing the editor onto a row of
  // its own: every row reads the same way in a narrow dock.
  form_->setRowWrapPolicy(QFormLayout::DontWrapRows);
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form_->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  if (desc.params.empty()) {
    auto* l = new QLabel("No parameters.", this);
    l->setEnabled(false);
    form_->addRow(l);
  }
  for (const ParamDesc& p : desc.params) {
    QWidget* ed = makeEditor(p);
    editors_[p.key] = ed;
    ed->setToolTip(tooltipFor(p));
    QWidget* field = ed;
    if (p.optional && p.kind != ParamKind::Text) {
      // An optional setting (saturation, ...) is off until its box is ticked.
      field = new QWidget(this);
      auto* h = new QHBoxLayout(field);
      h->setContentsMargins(0, 0, 0, 0);
      auto* on = new QCheckBox(field);
      on->setToolTip("Off: the parameter is left out (" + qs(p.key) + " absent)");
      h->addWidget(on);
      h->addWidget(ed, 1);
      ed->setEnabled(false);
      enablers_[p.key] = on;
      const QString key = qs(p.key);
      connect(on, &QCheckBox::toggled, this, [this, ed, key, &p](bool checked) {
        ed->setEnabled(checked);
        if (!checked) {
          emit cleared(key);
        } else if (auto* ss = qobject_cast<SliderSpin*>(ed)) {
          emit numberEdited(key, ss->value());
        } else if (auto* sp = qobject_cast<QSpinBox*>(ed)) {
          emit numberEdited(key, sp->value());
        } else {
          emit numberEdited(key, p.def);
        }
      });
    }
    // The reason a typed value is not used, under its field (hidden while fine).
    auto* holder = new QWidget(this);
    auto* v = new QVBoxLayout(holder);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(2);
    field->setParent(holder);
    v->addWidget(field);
    auto* err = new QLabel(holder);
    err->setWordWrap(true);
    err->setStyleSheet("color: #b00020;");
    err->hide();
    v->addWidget(err);
    errors_[p.key] = err;
    if (auto* ss = qobject_cast<SliderSpin*>(ed)) {
      const std::string k = p.key;
      connect(ss, &SliderSpin::errorChanged, this, [this, k](const QString& why) { showError(k, why); });
    }
    field = holder;
    auto* label = new QLabel(labelFor(p), this);
    label->setWordWrap(true);
    label->setMinimumWidth(96);
    label->setToolTip(tooltipFor(p));
    if (p.required) {
      // Must be given in a scenario file (no default): shown in bold.
      QFont f = label->font();
      f.setBold(true);
      label->setFont(f);
    }
    label->setBuddy(ed);
    form_->addRow(label, field);
  }
}

QWidget* ParamForm::makeEditor(const ParamDesc& p) {
  const QString key = qs(p.key);
  switch (p.kind) {
    case ParamKind::Real: {
      auto* e = new SliderSpin(p, p.tunable, this);
      connect(e, &SliderSpin::edited, this, [this, key](double v) { emit numberEdited(key, v); });
      return e;
    }
    case ParamKind::Integer: {
      if (!fitsInt(p)) {
        auto* e = new SliderSpin(p, false, this);
        e->spin()->setDecimals(0);
        e->setInteger(true);
        connect(e, &SliderSpin::edited, this, [this, key](double v) { emit numberEdited(key, std::round(v)); });
        return e;
      }
      auto* e = new QSpinBox(this);
      // Any whole number can be typed; out of range it is marked and kept (not
      // clamped back without a word).
      e->setRange(-1000000000, 1000000000);
      e->setValue(static_cast<int>(p.def));
      e->setKeyboardTracking(false);
      shownInt_[p.key] = p.def;
      connect(e, &QSpinBox::valueChanged, this, [this, key, &p](int v) {
        if (!p.inRange(v)) {
          showError(p.key, QString("%1 is out of range: %2 needs %3. The run keeps %4 until this is fixed.")
                               .arg(v)
                               .arg(qs(p.label), qs(p.rangeText()).replace("value", qs(p.key)))
                               .arg(formatNumber(shownInt_[p.key])));
          return;
        }
        showError(p.key, QString());
        shownInt_[p.key] = v;
        emit numberEdited(key, v);
      });
      return e;
    }
    case ParamKind::Bool: {
      auto* e = new QCheckBox(this);
      e->setChecked(p.def != 0);
      connect(e, &QCheckBox::toggled, this, [this, key](bool v) { emit numberEdited(key, v ? 1.0 : 0.0); });
      return e;
    }
    case ParamKind::Choice: {
      auto* e = new QComboBox(this);
      shrinkableCombo(e, 8);
      for (const auto& c : p.choices) e->addItem(qs(c));
      e->setCurrentText(qs(p.defText));
      connect(e, &QComboBox::currentTextChanged, this, [this, key](const QString& v) { emit textEdited(key, v); });
      return e;
    }
    case ParamKind::Text: {
      if (p.key == "points" && p.array) {
        auto* e = new PointsEditor(this);
        connect(e, &PointsEditor::edited, this, [this, key](const QString& j) { emit textEdited(key, j); });
        return e;
      }
      auto* e = new QLineEdit(this);
      e->setText(qs(p.defText));
      if (p.optional) e->setPlaceholderText("(not set)");
      if (p.array && p.doc.find("[x, y] or [x, y, z]") != std::string::npos) e->setPlaceholderText("[x, y]");
      connect(e, &QLineEdit::editingFinished, this, [this, key, e, &p]() {
        if (!e->isModified() && errorOf(p.key).isEmpty()) return;
        const QString why = arrayProblem(p, e->text());
        showError(p.key, why);
        if (!why.isEmpty()) return;  // the user's text stays, marked, until fixed
        e->setModified(false);
        emit textEdited(key, e->text());
      });
      return e;
    }
  }
  return new QWidget(this);
}

QWidget* ParamForm::editor(const std::string& key) const {
  auto it = editors_.find(key);
  return it == editors_.end() ? nullptr : it->second;
}

void ParamForm::setValues(const ParamValues& values) {
  for (const ParamDesc& p : desc_.params) {
    QWidget* ed = editors_[p.key];
    const bool set = p.kind == ParamKind::Choice || p.kind == ParamKind::Text ? true : values.has(p.key);
    if (auto it = enablers_.find(p.key); it != enablers_.end()) {
      auto* on = static_cast<QCheckBox*>(it->second);
      const QSignalBlocker b(on);
      on->setChecked(values.has(p.key));
      ed->setEnabled(values.has(p.key));
    }
    switch (p.kind) {
      case ParamKind::Real:
      case ParamKind::Integer:
        if (auto* ss = qobject_cast<SliderSpin*>(ed)) {
          ss->setValue(set ? values.get(p.key) : p.def);
        } else if (auto* sp = qobject_cast<QSpinBox*>(ed)) {
          const double v = set ? values.get(p.key) : p.def;
          // A bad value the document did not take stays in view, marked.
          if (!errorOf(p.key).isEmpty() && v == shownInt_[p.key]) break;
          showError(p.key, QString());
          shownInt_[p.key] = v;
          const QSignalBlocker b(sp);
          sp->setValue(static_cast<int>(v));
        }
        break;
      case ParamKind::Bool: {
        auto* cb = static_cast<QCheckBox*>(ed);
        const QSignalBlocker b(cb);
        cb->setChecked((set ? values.get(p.key) : p.def) != 0);
        break;
      }
      case ParamKind::Choice: {
        auto* cb = static_cast<QComboBox*>(ed);
        const QSignalBlocker b(cb);
        bool has = false;
        for (const auto& [k, v] : values.texts()) has = has || k == p.key;
        cb->setCurrentText(qs(has ? values.text(p.key) : p.defText));
        break;
      }
      case ParamKind::Text: {
        bool has = false;
        for (const auto& [k, v] : values.texts()) has = has || k == p.key;
        const QString t = qs(has ? values.text(p.key) : p.defText);
        if (auto* pe = qobject_cast<PointsEditor*>(ed)) {
          pe->setJson(t);
          break;
        }
        auto* le = static_cast<QLineEdit*>(ed);
        if (!errorOf(p.key).isEmpty()) break;  // the user's text stays until fixed
        if (le->text() != t && !le->hasFocus()) {
          const QSignalBlocker b(le);
          le->setText(t);
        }
        break;
      }
    }
  }
}

}  // namespace cl::gui
