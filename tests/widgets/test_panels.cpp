// Panels are built from the parameter descriptions, and editing one re-runs
// the scenario with the new value.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QGroupBox>
#include <QLineEdit>
#include <QScrollBar>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSlider>

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "document/scenario_document.h"
#include "estimate/contour_estimator.h"
#include "panels/control_panel.h"
#include "panels/cutting_panel.h"
#include "panels/machine_panel.h"
#include "gcode/path_import.h"
#include "panels/path_panel.h"
#include "panels/model_picker.h"
#include "panels/param_form.h"
#include "panels/slider_spin.h"
#include "runner/sim_runner.h"
#include "widget_test_util.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/run_status.h"

using namespace cl;
using namespace cl::gui;

TEST(Panels, FormHasOneLabelledEditorPerParameter) {
  const ModelDesc& pid = *findModel(axisControllerDescs(), "pid");
  ParamForm form(pid);
  QStringList labels;
  for (QLabel* l : form.findChildren<QLabel*>()) labels << l->text();
  for (const ParamDesc& p : pid.params) {
    QWidget* ed = form.editor(p.key);
    ASSERT_NE(ed, nullptr) << p.key;
    EXPECT_TRUE(ed->toolTip().contains(QString::fromStdString(p.doc).toHtmlEscaped())) << p.key;
    EXPECT_TRUE(labels.contains(ParamForm::labelFor(p))) << p.key;
  }
  EXPECT_EQ(ParamForm::labelFor(*pid.find("kp")), "Proportional gain [u/mm]");
  // Tunable gains have a slider beside the spin box, others do not.
  auto* kp = qobject_cast<SliderSpin*>(form.editor("kp"));
  ASSERT_NE(kp, nullptr);
  EXPECT_NE(kp->slider(), nullptr);
  auto* filter = qobject_cast<SliderSpin*>(form.editor("derivative_filter_s"));
  ASSERT_NE(filter, nullptr);
  EXPECT_EQ(filter->slider(), nullptr);
}

TEST(Panels, SliderAndSpinBoxStayInStep) {
  const ModelDesc& pid = *findModel(axisControllerDescs(), "pid");
  ParamForm form(pid);
  std::vector<double> edits;
  QObject::connect(&form, &ParamForm::numberEdited, [&](const QString& k, double v) {
    if (k == "kp") edits.push_back(v);
  });
  auto* kp = qobject_cast<SliderSpin*>(form.editor("kp"));
  kp->slider()->setValue(800);
  ASSERT_EQ(edits.size(), 1u);
  const SliderScale scale = SliderScale::forParam(*pid.find("kp"), 5.0);
  EXPECT_DOUBLE_EQ(edits[0], scale.fromPos(800));
  EXPECT_DOUBLE_EQ(kp->spin()->value(), edits[0]);
  kp->spin()->setValue(12.5);
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_EQ(edits[1], 12.5);
  EXPECT_NEAR(kp->slider()->value(), SliderScale::forParam(*pid.find("kp"), 12.5).toPos(12.5), 1);
  // Showing a value does not count as an edit.
  kp->setValue(3.0);
  EXPECT_EQ(edits.size(), 2u);
  EXPECT_EQ(kp->spin()->value(), 3.0);
}

TEST(Panels, PickersListTheWholeTable) {
  ModelPicker est(estimatorDescs(), "None");
  EXPECT_EQ(est.combo()->count(), static_cast<int>(estimatorDescs().size()) + 1);
  ModelPicker cc(contourControllerDescs());
  EXPECT_EQ(cc.combo()->count(), static_cast<int>(contourControllerDescs().size()));
  cc.setConfig("ccc", defaultValues(*findModel(contourControllerDescs(), "ccc")));
  ASSERT_NE(cc.form(), nullptr);
  EXPECT_EQ(&cc.form()->desc(), findModel(contourControllerDescs(), "ccc"));
  // The neuro controller's Train button exists exactly when the table has it.
  ScenarioDocument doc;
  ControlPanel panel(&doc);
  EXPECT_EQ(panel.trainButton() != nullptr, findModel(contourControllerDescs(), "neuro") != nullptr);
  EXPECT_EQ(panel.compareList()->count(), static_cast<int>(estimatorDescs().size()));
}

TEST(Panels, EditingAGainInTheControlDockRerunsWithIt) {
  MainWindow w(WindowOptions{false});
  w.show();
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  auto* kp = qobject_cast<SliderSpin*>(w.controlPanel()->axisPicker(1)->form()->editor("kp"));
  ASSERT_NE(kp, nullptr);
  EXPECT_EQ(kp->value(), 5.0);
  kp->spin()->setValue(8.25);
  EXPECT_EQ(w.document()->scenario().axes[1].controller.values.get("kp"), 8.25);
  ASSERT_TRUE(test::waitUntil([&] {
    return !w.runner()->busy() && w.runner()->latest()->scenario.axes[1].controller.values.get("kp") == 8.25;
  }));
  // Undo puts the old value back in the document, the panel and the next result.
  w.document()->undoStack()->undo();
  EXPECT_EQ(kp->value(), 5.0);
  ASSERT_TRUE(test::waitUntil([&] {
    return !w.runner()->busy() && w.runner()->latest()->scenario.axes[1].controller.values.get("kp") == 5.0;
  }));
}

TEST(Panels, ChoosingAContourControllerThatNeedsAnEstimatorSaysSo) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  ASSERT_TRUE(test::waitUntil([&] { return !w.runner()->busy(); }));
  QComboBox* cc = w.controlPanel()->contourPicker()->combo();
  cc->setCurrentIndex(cc->findData("ccc"));
  EXPECT_EQ(w.document()->scenario().contourController.type, "ccc");
  ASSERT_TRUE(test::waitUntil([&] { return !w.runner()->busy(); }));
  EXPECT_TRUE(w.runStatus()->isError());
  EXPECT_TRUE(w.runStatus()->message().contains("needs an estimator")) << w.runStatus()->message().toStdString();
  QComboBox* est = w.controlPanel()->estimatorPicker()->combo();
  est->setCurrentIndex(est->findData("knot_point"));
  ASSERT_TRUE(test::waitUntil([&] {
    return !w.runner()->busy() && w.runner()->latest()->scenario.contourController.type == "ccc";
  }));
  EXPECT_FALSE(w.runStatus()->isError());
}

TEST(Panels, TrainRunsThePassesWithProgressAndAgainOnASecondPress) {
  if (!findModel(contourControllerDescs(), "neuro")) GTEST_SKIP() << "no neuro controller in the table";
  MainWindow w(WindowOptions{false});
  w.show();
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
  ControlPanel* cp = w.controlPanel();
  ASSERT_FALSE(cp->trainButton()->isEnabled());  // not the neuro controller yet
  w.document()->setModelType(Target{Block::Estimator, 0}, "knot_point");
  w.document()->setModelType(Target{Block::ContourController, 0}, "neuro");
  ASSERT_TRUE(cp->trainButton()->isEnabled());
  cp->passesSpin()->setValue(3);
  cp->trainButton()->click();
  EXPECT_EQ(w.views()->viewName(), "learning");
  EXPECT_TRUE(w.runStatus()->progressBar()->isVisible());
  ASSERT_TRUE(test::waitUntil([&] {
    return !w.runner()->busy() && w.runner()->latest()->result.metrics.iterations.size() == 3;
  }));
  EXPECT_EQ(w.document()->scenario().iterations(), 3);
  EXPECT_FALSE(w.runStatus()->progressBar()->isVisible());
  // The same passes again: the document does not change, the net is trained anew.
  const quint64 first = w.runner()->latest()->id;
  cp->trainButton()->click();
  ASSERT_TRUE(test::waitUntil([&] { return !w.runner()->busy() && w.runner()->latest()->id > first; }));
  EXPECT_EQ(w.runner()->latest()->result.metrics.iterations.size(), 3u);
}

namespace {

// The inputs of a panel that show no tooltip, by object name, class and nearby label.
QStringList inputsWithoutTooltip(QWidget* panel) {
  QStringList out;
  for (QWidget* w : panel->findChildren<QWidget*>()) {
    const bool input = qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w) ||
                       qobject_cast<QLineEdit*>(w) || qobject_cast<QAbstractButton*>(w) ||
                       qobject_cast<QAbstractSlider*>(w);
    if (!input || !w->isVisibleTo(panel)) continue;
    QWidget* p = w->parentWidget();
    // The parts of a compound editor (a spin box's line edit, a combo's view).
    if (qobject_cast<QAbstractSpinBox*>(p) || qobject_cast<QComboBox*>(p)) continue;
    if (qobject_cast<QScrollBar*>(w)) continue;
    if (!w->toolTip().isEmpty()) continue;
    // A slider-and-spin pair or a small compound widget carries one tooltip for both.
    if (p && p != panel && !qobject_cast<QGroupBox*>(p) && !p->toolTip().isEmpty()) continue;
    QString what = QString(w->metaObject()->className()) + " '" + w->objectName() + "'";
    if (auto* b = qobject_cast<QAbstractButton*>(w)) what += " \"" + b->text() + "\"";
    out << what;
  }
  return out;
}

}  // namespace

TEST(Panels, EveryInputOfTheDocksHasATooltip) {
  // A first-time user hovers to learn what a field does (issue 16): every spin box,
  // combo, text field, check box, slider and button of the docks says it.
  for (const char* file : {"resources/scenarios/default.json", "resources/scenarios/ballbar/combined.json"}) {
    MainWindow w(WindowOptions{false});
    w.resize(1600, 1000);
    w.show();
    ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile(file))));
    ASSERT_TRUE(test::waitUntil([&] { return w.runner()->latest() && !w.runner()->busy(); }));
    const std::pair<const char*, QWidget*> panels[] = {{"Path", w.pathPanel()},
                                                       {"Machine", w.machinePanel()},
                                                       {"Control", w.controlPanel()},
                                                       {"Cutting", w.cuttingPanel()}};
    for (const auto& [name, panel] : panels) {
      const QStringList missing = inputsWithoutTooltip(panel);
      EXPECT_TRUE(missing.isEmpty()) << file << ", " << name << " dock: " << missing.join("; ").toStdString();
    }
  }
}

TEST(Panels, PathFileDialogsAndDropsUseTheImporterTable) {
  // One table of path formats (core/gcode/path_import.h) for the CLI, the file
  // dialogs and drag-and-drop (issue 11): every extension it lists is offered by the
  // dialog's filter and recognised for a drop, in any case.
  const QString filter = pathFileFilter();
  for (const io::PathFormat& f : io::pathFormats())
    for (std::string_view e : f.extensions) {
      const QString ext = QString::fromUtf8(e);
      EXPECT_TRUE(filter.contains("*." + ext + " ") || filter.contains("*." + ext + ")")) << e;
      EXPECT_EQ(pathTypeForFile("/tmp/a." + ext), QString::fromUtf8(f.type)) << e;
      EXPECT_EQ(pathTypeForFile("/tmp/A." + ext.toUpper()), QString::fromUtf8(f.type)) << e;
      EXPECT_TRUE(pathExtensionsText().contains("." + ext)) << e;
    }
  EXPECT_TRUE(pathTypeForFile("/tmp/a.json").isEmpty());
  EXPECT_TRUE(pathFileFilter("gcode").startsWith("G-code (*.ngc"));
  EXPECT_FALSE(pathFileFilter("gcode").contains("*.dxf"));
}
