// The one-page circular test (ballbar) report, as a ballbar package prints it: the
// polar plot of each direction with the radial deviation about the least-squares
// circle of both magnified on a ring scale, the ISO 230-4 figures and the ranked
// diagnosis. Drawn with QPainter only (Qt GUI, no widgets), so that the CLI can write
// it with an offscreen QGuiApplication and the GUI's report can add it as a page.
#pragma once

#include <QPainter>
#include <QRectF>
#include <QString>

#include "ballbar/circular_test.h"

namespace cl::report {

// Draws the page into `area` (device units of the painter; any size, laid out in
// proportion to its width). `title` heads the page.
void drawBallbarPage(QPainter& p, const QRectF& area, const analysis::CircularTestResult& r, const QString& title);

// Writes the page as a one-page A4 PDF to `file` (atomically). Needs a
// QGuiApplication (fonts); the CLI makes one on the offscreen platform.
bool writeBallbarPdf(const analysis::CircularTestResult& r, const QString& title, const QString& file,
                     QString* error = nullptr);

// The ring scale of the polar plots: micrometres per division (1, 2 or 5 times a
// power of ten) so that the largest |dr| about the LSQ circle of both fits in 3.
double ballbarDivisionUm(const analysis::CircularTestResult& r);

// The radial deviation of run i about the LSQ circle of both directions, mm, with
// the angle of each sample (deg, about the nominal centre).
void deviationAboutLsq(const analysis::CircularTestResult& r, std::size_t run, std::vector<double>& angleDeg,
                       std::vector<double>& dr);

// The colours of the two directions (ccw, cw), shared with the GUI's polar view.
QColor directionColor(int direction);

}  // namespace cl::report
