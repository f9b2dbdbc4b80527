// One colour per model everywhere (plots, legends, tables): a fixed colour for
// every name the project knows, and a stable colour from a qualitative palette
// for any other name, so a model added later still keeps its colour from plot
// to plot and from run to run.
#pragma once

#include <QColor>
#include <QIcon>
#include <QString>

#include <string_view>

namespace cl::gui {

// Names: "reference", "actual", "real" (the exact contour error), "control" (the
// estimate the contour controller used), "x", "y", "z" (axes), estimator and
// controller types ("tangent", "knot_point", ...), anything else.
QColor modelColor(std::string_view name);
// The GUI label of a model name ("knot_point" -> "knot point").
QString modelLabel(std::string_view name);
// A small square of the model's colour with a dark outline, for lists and tables
// (coloured text is hard to read for the light colours of the palette).
QIcon modelSwatch(std::string_view name);

}  // namespace cl::gui
