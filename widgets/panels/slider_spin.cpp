#include "panels/slider_spin.h"

#include <QHBoxLayout>
#include <QLocale>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>

#include "util/field_error.h"
#include "util/number_format.h"
#include "util/param.h"

namespace cl::gui {

namespace {

// Spin boxes need finite bounds; beyond these no parameter of the project goes.
constexpr double kBig = 1e12;

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

SliderScale SliderScale::forParam(const ParamDesc& d, double current, double span) {
  SliderScale s;
  s.log = d.logScale;
  const double ref = std::fabs(current) > 0 ? std::fabs(current) : (std::fabs(d.def) > 0 ? std::fabs(d.def) : 1.0);
  double lo = finiteOr(d.min, -ref * 10), hi = finiteOr(d.max, ref * 10);
  if (s.log) {
    s.zeroAtStart = !(d.min > 0);
    // Centred on the value (on the default while the gain is 0), clipped to the bounds.
    lo = ref / span;
    hi = ref * span;
    if (std::isfinite(d.max) && hi > d.max) hi = d.max;
    if (d.min > 0 && lo < d.min) lo = d.minExclusive ? std::nextafter(d.min, hi) : d.min;
    if (!(hi > lo)) hi = lo * span;
  } else if (!(hi > lo)) {
    hi = lo + 1;
  }
  // A range of millions is useless on a 1000-step linear slider: centre a
  // window on the value instead.
  if (!s.log && hi - lo > 1e4 * ref) {
    lo = std::max(lo, current - 10 * ref);
    hi = std::min(hi, current + 10 * ref);
  }
  s.lo = lo;
  s.hi = hi;
  return s;
}

int SliderScale::toPos(double v) const {
  if (log) {
    if (zeroAtStart && v < lo) return 0;
    const double first = zeroAtStart ? 1.0 : 0.0;
    const double f = (std::log10(std::max(v, lo)) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return std::clamp(static_cast<int>(std::lround(first + f * (kSteps - first))), 0, kSteps);
  }
  return std::clamp(static_cast<int>(std::lround((v - lo) / (hi - lo) * kSteps)), 0, kSteps);
}

double SliderScale::fromPos(int pos) const {
  if (log) {
    if (zeroAtStart && pos <= 0) return 0.0;
    const double first = zeroAtStart ? 1.0 : 0.0;
    const double f = (pos - first) / (kSteps - first);
    const double v = std::pow(10.0, std::log10(lo) + f * (std::log10(hi) - std::log10(lo)));
    // As many digits as one step changes: 5.01 on a x0.1...x10 slider, 5.002 on
    // a fine one, not 5.0118723.
    const double relStep = std::log(hi / lo) / (kSteps - first);
    const double e = std::pow(10.0, std::floor(std::log10(v * relStep)));
    const double r = std::round(v / e) * e;
    return std::clamp(r, lo, hi);
  }
  const double v = lo + (hi - lo) * pos / kSteps;
  const double e = std::pow(10.0, std::floor(std::log10(std::max(hi - lo, 1e-300))) - 3);
  return std::round(v / e) * e;
}

NumberSpin::NumberSpin(QWidget* parent) : QDoubleSpinBox(parent) {
  setDecimals(12);
  setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  setKeyboardTracking(false);
  setAccelerated(true);
  useNumericLocale(this);
}

QString NumberSpin::textFromValue(double v) const { return formatNumber(v, 8); }

double NumberSpin::valueFromText(const QString& text) const {
  bool ok = false;
  const double v = numericLocale().toDouble(text.trimmed(), &ok);
  return ok ? v : value();
}

QValidator::State NumberSpin::validate(QString& text, int& pos) const {
  (void)pos;
  const QString t = text.trimmed();
  if (t.isEmpty() || t == "-" || t == "+" || t.endsWith('e') || t.endsWith('E') || t.endsWith("e-") ||
      t.endsWith("E-"))
    return QValidator::Intermediate;
  bool ok = false;
  const double v = numericLocale().toDouble(t, &ok);
  if (!ok) return QValidator::Invalid;
  return v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

SliderSpin::SliderSpin(const ParamDesc& desc, bool withSlider, QWidget* parent) : QWidget(parent), desc_(desc) {
  auto* lay = new QHBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->setSpacing(6);
  spin_ = new NumberSpin(this);
  // Any number may be typed; fromSpin() checks the parameter's range, so a bad
  // value is marked and kept, not replaced by the spin box's clamp or fixup.
  spin_->setRange(-kBig, kBig);
  if (desc.step > 0) {
    spin_->setStepType(QAbstractSpinBox::DefaultStepType);
    spin_->setSingleStep(desc.step);
  }
  spin_->setMinimumWidth(84);
  spin_->setValue(desc.def);
  shown_ = desc.def;
  lay->addWidget(spin_, withSlider ? 0 : 1);
  if (withSlider) {
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setRange(0, SliderScale::kSteps);
    slider_->setMinimumWidth(60);
    slider_->setToolTip(desc.logScale ? QString("Drag: x0.1 ... x10 around the value; Shift+drag: fine (x0.8 ... "
                                                "x1.25). Type an exact value in the field.")
                                      : QString("Drag to set; type an exact value in the field."));
    slider_->installEventFilter(this);
    lay->addWidget(slider_, 1);
    connect(slider_, &QSlider::valueChanged, this, &SliderSpin::fromSlider);
    // A new range centred on the value once the user lets go of the handle.
    connect(slider_, &QSlider::sliderReleased, this, [this]() { placeSlider(spin_->value()); });
  }
  connect(spin_, &QDoubleSpinBox::valueChanged, this, &SliderSpin::fromSpin);
  placeSlider(desc.def);
}

double SliderSpin::value() const { return spin_->value(); }

QString SliderSpin::error() const { return fieldError(spin_); }

void SliderSpin::setValue(double v) {
  // The document did not take the bad value, so it still shows the old one:
  // the user's text stays (marked) until they fix it or something else changes.
  if (!error().isEmpty() && v == shown_) return;
  setError(QString());
  shown_ = v;
  if (spin_->value() != v) {
    const QSignalBlocker block(spin_);
    spin_->setValue(v);
  }
  if (!slider_ || !slider_->isSliderDown()) placeSlider(v);
}

void SliderSpin::setError(const QString& why) {
  if (why == error()) return;
  setFieldError(spin_, why);
  emit errorChanged(why);
}

void SliderSpin::placeSlider(double v, double span) {
  if (!slider_) return;
  if (!scale_.covers(v) || scale_.hi == scale_.lo || !slider_->isSliderDown() || span != SliderScale::kSpan)
    scale_ = SliderScale::forParam(desc_, v, span);
  const QSignalBlocker block(slider_);
  slider_->setValue(scale_.toPos(v));
}

bool SliderSpin::eventFilter(QObject* watched, QEvent* e) {
  if (watched == slider_ && e->type() == QEvent::MouseButtonPress) {
    // Shift at the press: this drag moves over a narrow range around the value.
    const auto* me = static_cast<QMouseEvent*>(e);
    const bool fine = me->modifiers() & Qt::ShiftModifier;
    placeSlider(spin_->value(), fine ? SliderScale::kFineSpan : SliderScale::kSpan);
  }
  return QWidget::eventFilter(watched, e);
}

void SliderSpin::fromSlider(int pos) {
  const double v = scale_.fromPos(pos);
  {
    const QSignalBlocker block(spin_);
    spin_->setValue(v);
  }
  setError(QString());
  shown_ = spin_->value();
  emit edited(spin_->value());
}

void SliderSpin::fromSpin(double v) {
  QString why;
  if (!std::isfinite(v) || !desc_.inRange(v))
    why = QString("%1 is out of range: %2 needs %3. The run keeps %4 until this is fixed.")
              .arg(formatNumber(v), QString::fromStdString(desc_.label),
                   QString::fromStdString(desc_.rangeText()).replace("value", QString::fromStdString(desc_.key)),
                   formatNumber(shown_));
  else if (integer_ && v != std::round(v))
    why = QString("%1 is not a whole number. The run keeps %2 until this is fixed.")
              .arg(formatNumber(v), formatNumber(shown_));
  if (!why.isEmpty()) {
    setError(why);
    return;
  }
  setError(QString());
  shown_ = v;
  placeSlider(v);
  emit edited(v);
}

}  // namespace cl::gui
