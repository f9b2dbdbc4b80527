#include "util/number_format.h"

#include <QWidget>

#include <cmath>

namespace cl::gui {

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
  if (a < 1e-6 || a >= 1e9) return QString::number(v, 'g', digits);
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

}  // namespace cl::gui
