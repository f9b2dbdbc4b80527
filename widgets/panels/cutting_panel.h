// The Cutting dock (SPEC section 8, "cutting-force workbench"; seed 003): the
// end-mill and cut of `disturbance.cutting`, edited in a form built from
// cuttingDisturbanceDesc(), the force it predicts over two spindle revolutions
// at the scenario's feed, its average, and whether the simulation applies it.
#pragma once

#include <QWidget>

#include <string>

#include "util/json_doc.h"

class QCheckBox;
class QLabel;

namespace cl::gui {

class ParamForm;
class ScenarioDocument;
class SeriesPlot;

class CuttingPanel : public QWidget {
  Q_OBJECT
 public:
  explicit CuttingPanel(ScenarioDocument* doc, QWidget* parent = nullptr);
  void sync();

  QCheckBox* applyBox() const { return apply_; }
  ParamForm* form() const { return form_; }
  SeriesPlot* plot() const { return plot_; }
  QLabel* summary() const { return summary_; }

 private:
  // Sets (value non-null) or removes one key of the cut; applied to the scenario
  // when "apply" is on, kept in the draft otherwise.
  void edited(const std::string& key, const Json& value);
  void updateForces();

  // The cut being edited: the scenario's disturbance.cutting when applied, else
  // what the user set up last (seed 003 Table 5 test 1 to start with).
  Json draft_;

  ScenarioDocument* doc_;
  QCheckBox* apply_ = nullptr;
  ParamForm* form_ = nullptr;
  SeriesPlot* plot_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace cl::gui
