// One number format on screen (issue 17.9): every numeric widget reads and
// writes numbers in the C locale without group separators, whatever the desktop's
// locale -- "0.5" and "1000000" in a spin box as in the tables and files, never
// "0,5" beside "0.5" or "10,000" beside "1000000".
#pragma once

#include <QLocale>
#include <QString>

class QWidget;

namespace cl::gui {

// QLocale::c() without group separators (also rejected when typed).
QLocale numericLocale();
// Sets numericLocale() on `w`; its children inherit it.
void useNumericLocale(QWidget* w);
// A number for a field or a label: up to `digits` significant digits, plain
// decimals from 1e-6 to 1e9 (0.000092706, not 9.2706e-05), exponent outside.
QString formatNumber(double v, int digits = 8);

}  // namespace cl::gui
