#include "panels/slider_spin.h"

#include <QHBoxLayout>
#include <QLocale>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>

#include "util/param.h"

namespace cl::gui {

namespace {

// Spin boxes need finite bounds; beyond these no parameter of the project goes.
constexpr double kBig = 1e12;

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

SliderScale SliderScale::forParam(const ParamDesc& d, double current) {
  SliderScale s;
  s.log = d.logScale;
  const double ref = std::fabs(current) > 0 ? std::fabs(current) : (std::fabs(d.def) > 0 ? std::fabs(d.def) : 1.0);
  double lo = finiteOr(d.min, -ref * 10), hi = finiteOr(d.max, ref * 10);
  if (s.log) {
    // Four decades below the top (or the value, if lower) are as far as tuning goes.
    if (!std::isfinite(d.max)) hi = ref * 1e3;
    s.zeroAtStart = lo <= 0;
    if (lo <= 0) lo = std::min(hi * 1e-4, std::max(ref * 1e-2, hi * 1e-8));
    if (!(hi > lo)) hi = lo * 10;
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
    // Three significant digits: a slider gives 5.01, not 5.0118723.
    const double e = std::pow(10.0, std::floor(std::log10(v)) - 2);
    return std::round(v / e) * e;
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
}

QString NumberSpin::textFromValue(double v) const { return locale().toString(v, 'g', 8); }

double NumberSpin::valueFromText(const QString& text) const {
  bool ok = false;
  const double v = locale().toDouble(text.trimmed(), &ok);
  return ok ? v : value();
}

QValidator::State NumberSpin::validate(QString& text, int& pos) const {
  (void)pos;
  const QString t = text.trimmed();
  if (t.isEmpty() || t == "-" || t == "+" || t.endsWith('e') || t.endsWith('E') || t.endsWith("e-") ||
      t.endsWith("E-"))
    return QValidator::Intermediate;
  bool ok = false;
  const double v = locale().toDouble(t, &ok);
  if (!ok) return QValidator::Invalid;
  return v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

SliderSpin::SliderSpin(const ParamDesc& desc, bool withSlider, QWidget* parent) : QWidget(parent), desc_(desc) {
  auto* lay = new QHBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->setSpacing(6);
  spin_ = new NumberSpin(this);
  // Exclusive minima (time constants > 0) get the smallest positive step above it.
  double lo = finiteOr(desc.min, -kBig);
  if (desc.minExclusive) lo = lo == 0 ? 1e-12 : std::nextafter(lo, kBig);
  spin_->setRange(lo, finiteOr(desc.max, kBig));
  if (desc.step > 0) {
    spin_->setStepType(QAbstractSpinBox::DefaultStepType);
    spin_->setSingleStep(desc.step);
  }
  spin_->setMinimumWidth(84);
  spin_->setValue(desc.def);
  lay->addWidget(spin_, withSlider ? 0 : 1);
  if (withSlider) {
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setRange(0, SliderScale::kSteps);
    slider_->setMinimumWidth(60);
    lay->addWidget(slider_, 1);
    connect(slider_, &QSlider::valueChanged, this, &SliderSpin::fromSlider);
    // A new range centred on the value once the user lets go of the handle.
    connect(slider_, &QSlider::sliderReleased, this, [this]() { placeSlider(spin_->value()); });
  }
  connect(spin_, &QDoubleSpinBox::valueChanged, this, &SliderSpin::fromSpin);
  placeSlider(desc.def);
}

double SliderSpin::value() const { return spin_->value(); }

void SliderSpin::setValue(double v) {
  if (spin_->value() != v) {
    const QSignalBlocker block(spin_);
    spin_->setValue(v);
  }
  if (!slider_ || !slider_->isSliderDown()) placeSlider(v);
}

void SliderSpin::placeSlider(double v) {
  if (!slider_) return;
  if (!scale_.covers(v) || scale_.hi == scale_.lo || !slider_->isSliderDown()) scale_ = SliderScale::forParam(desc_, v);
  const QSignalBlocker block(slider_);
  slider_->setValue(scale_.toPos(v));
}

void SliderSpin::fromSlider(int pos) {
  const double v = scale_.fromPos(pos);
  {
    const QSignalBlocker block(spin_);
    spin_->setValue(v);
  }
  emit edited(spin_->value());
}

void SliderSpin::fromSpin(double v) {
  placeSlider(v);
  emit edited(v);
}

}  // namespace cl::gui
