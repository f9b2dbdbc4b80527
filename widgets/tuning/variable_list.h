// The optimiser's variables in the Tuning dock: a checkable list of the numeric
// keys of every axis controller and of the contour controller ("x kp", "contour
// gain"; the tooltip has the whole key, its unit, value and meaning), each with
// bounds and a log-scale box. Bounds start at the current value /10 ... x10 on a
// log scale (a zero gain: linear from its lower limit) and follow the value until
// the user edits them.
#pragma once

#include <QString>
#include <QTableWidget>

#include <string>
#include <vector>

#include "sim/scenario.h"
#include "tune/tune.h"
#include "util/json_doc.h"

namespace cl::gui {

// "axes.x.controller.kp" -> "x kp", "contour.controller.gain" -> "contour gain".
QString shortKey(const std::string& key);

class VariableList : public QTableWidget {
  Q_OBJECT
 public:
  explicit VariableList(QWidget* parent = nullptr);

  // The keys follow the scenario's controllers; bounds not edited follow the values.
  // Returns true when the list of keys changed.
  bool sync(const Scenario& s);
  // Ticks what the Control dock shows as sliders for the axis's controller (its
  // tunable gains that are set, > 0) and for the contour controller; unticks the rest.
  void preTick(const Scenario& s, int axis);

  std::vector<std::string> keys() const;
  std::vector<std::string> tickedKeys() const;
  void setTicked(const std::string& key, bool on);
  void setBounds(const std::string& key, double min, double max, bool log);

  // The ticked variables resolved against `s` (`written` its JSON); false with
  // *error when a bound is not a number, min >= max, a log scale has min <= 0, a
  // bound is outside the parameter's range, or nothing is ticked.
  bool variables(const Scenario& s, const Json& written, std::vector<tune::TuneVariable>& out,
                 QString* error) const;

 private:
  void rebuild(const std::vector<std::string>& keys);
  void refreshRow(const Scenario& s, const Json& written, int row);

  std::vector<std::string> keys_;
  std::vector<bool> userBounds_;
  bool filling_ = false;
};

}  // namespace cl::gui
