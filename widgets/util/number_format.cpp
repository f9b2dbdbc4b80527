#include "util/number_format.h"

#include <QWidget>

#include <algorithm>
#include <cmath>

namespace cl::gui {

namespace {

// Plain decimals inside this range; fields and readouts share it.
constexpr double kPlainMin = 1e-6;
constexpr double kPlainMax = 1e9;

QString superscript(int n) {
  static const QString digits = QString::fromUtf8("⁰¹²³⁴⁵⁶⁷⁸⁹");
  QString s = n < 0 ? QString::fromUtf8("⁻") : QString();
  for (QChar c : QString::number(std::abs(n))) s += digits[c.digitValue()];
  return s;
}

}  // namespace

QLocale numericLocale() {
  QLocale l = QLocale::c();
  l.setNumberOptions(QLocale::OmitGroupSeparator | QLocale::RejectGroupSeparator);
  return l;
}

void useNumericLocale(QWidget* w) { w->setLocale(numericLocale()); }

QString formatNumber(double v, int digits) {
  if (!std::isfinite(v)) return std::isnan(v) ? QString("n/a") : QString(v > 0 ? "inf" : "-inf");
  if (v == 0) return "0";
  const double a = std::fabs(v);
  if (a < kPlainMin || a >= kPlainMax) return QString::number(v, 'g', digits);
  // Fixed decimals enough for `digits` significant ones, trailing zeros dropped.
  const int mag = static_cast<int>(std::floor(std::log10(a)));
  const int decimals = std::max(0, digits - 1 - mag);
  QString s = QString::number(v, 'f', decimals);
  if (s.contains('.')) {
    while (s.endsWith('0')) s.chop(1);
    if (s.endsWith('.')) s.chop(1);
  }
  return s;
}

QString formatReadout(double v, int sig) {
  if (!std::isfinite(v)) return QString::fromUtf8("–");
  sig = std::clamp(sig, 1, 15);
  if (v == 0) return "0";
  const double a = std::fabs(v);
  if (a < kPlainMin || a >= kPlainMax) {
    // d.ddd×10ⁿ, the mantissa rounded first (9.9996e-7 is 1.000×10⁻⁶).
    int e = static_cast<int>(std::floor(std::log10(a)));
    double m = v / std::pow(10.0, e);
    if (std::fabs(QString::number(m, 'f', sig - 1).toDouble()) >= 10.0) {
      ++e;
      m /= 10.0;
    }
    return QString::number(m, 'f', sig - 1) + QString::fromUtf8("×10") + superscript(e);
  }
  if (v == std::round(v)) return QString::number(v, 'f', 0);
  // Decimals for `sig` significant digits; the rounding may carry into a new
  // digit (9.9996 -> 10.000), which then needs one decimal less.
  const int mag = static_cast<int>(std::floor(std::log10(a)));
  int decimals = std::max(0, sig - 1 - mag);
  QString s = QString::number(v, 'f', decimals);
  if (decimals > 0 && std::fabs(s.toDouble()) >= std::pow(10.0, mag + 1)) s = QString::number(v, 'f', decimals - 1);
  return s;
}

}  // namespace cl::gui
