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
// A number for a field: up to `digits` significant digits, plain decimals from
// 1e-6 to 1e9 (0.000092706, not 9.2706e-05), exponent outside; it reads back
// exactly as typed (C locale), so fields and files agree.
QString formatNumber(double v, int digits = 8);

// A number for a readout -- the Results table, the status line, the plots'
// crosshair readouts: the value in its display unit (µm, mm/s, ms, ...) with
// `sig` significant digits in plain decimals, trailing zeros kept so a column
// reads at one precision (14.15, 7.940, 0.06399); whole numbers in full
// (1015 samples, 132650, a paper's 500); never a group separator nor "e-05".
// Only outside 1e-6 <= |v| < 1e9 (a numerically zero ISE of 6e-28) the power
// of ten is written out: "6.021×10⁻²⁸". Not finite: "–".
QString formatReadout(double v, int sig = 4);

}  // namespace cl::gui
