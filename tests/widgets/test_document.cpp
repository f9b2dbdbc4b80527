// Scenario edits through the document: undo/redo, merging of one key's edits,
// model type changes, starter paths for every drawable type, file rebasing.
#include <gtest/gtest.h>

#include <numbers>

#include <QAction>

#include "control/contour_controller.h"
#include "document/rebase.h"
#include "document/scenario_document.h"
#include "geometry/path_json.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "widget_test_util.h"

using namespace cl;
using namespace cl::gui;

namespace {
const Target kXController{Block::AxisController, 0};
double kpX(const ScenarioDocument& d) { return d.scenario().axes[0].controller.values.get("kp"); }
}  // namespace

TEST(Document, EditUndoRedo) {
  ScenarioDocument doc;
  doc.load(test::defaultScenario(), "default.json");
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(kpX(doc), 5.0);
  doc.setNumber(kXController, "kp", 7.5);
  EXPECT_EQ(kpX(doc), 7.5);
  EXPECT_TRUE(doc.isModified());
  doc.undoStack()->undo();
  EXPECT_EQ(kpX(doc), 5.0);
  EXPECT_FALSE(doc.isModified());
  doc.undoStack()->redo();
  EXPECT_EQ(kpX(doc), 7.5);
}

TEST(Document, EditsOfOneKeyMergeIntoOneStep) {
  ScenarioDocument doc;
  doc.load(test::defaultScenario(), "default.json");
  for (double v : {6.0, 6.5, 7.0, 8.0}) doc.setNumber(kXController, "kp", v);
  EXPECT_EQ(doc.undoStack()->count(), 1);
  doc.setNumber(kXController, "kd", 0.2);  // another key: another step
  EXPECT_EQ(doc.undoStack()->count(), 2);
  doc.undoStack()->undo();
  doc.undoStack()->undo();
  EXPECT_EQ(kpX(doc), 5.0);
  EXPECT_EQ(doc.scenario().axes[0].controller.values.get("kd"), 0.1);
}

TEST(Document, NoChangeIsNoStep) {
  ScenarioDocument doc;
  doc.load(test::defaultScenario(), "default.json");
  doc.setNumber(kXController, "kp", 5.0);
  EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(Document, ModelTypeChangeTakesDefaultsAndUndoes) {
  ScenarioDocument doc;
  doc.load(test::defaultScenario(), "default.json");
  const Target plantX{Block::Plant, 0};
  doc.setModelType(plantX, "mass_friction");
  EXPECT_EQ(doc.scenario().axes[0].plant.type, "mass_friction");
  EXPECT_EQ(doc.scenario().axes[0].plant.values.get("mass_kg"), 0.45);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.scenario().axes[0].plant.type, "type1");
  EXPECT_EQ(doc.scenario().axes[0].plant.values.get("time_constant_s"), 0.045);
  EXPECT_EQ(doc.scenario().axes[0].plant.values.get("coulomb"), 0.2);
}

TEST(Document, AxisCountAddsAZCopyOfY) {
  ScenarioDocument doc;
  doc.load(test::defaultScenario(), "default.json");
  doc.setAxisCount(3);
  ASSERT_EQ(doc.scenario().naxes(), 3);
  EXPECT_EQ(doc.scenario().axes[2].name, "z");
  EXPECT_EQ(doc.scenario().axes[2].plant.values.get("gain_per_s"), 11.5);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.scenario().naxes(), 2);
}

TEST(Document, StarterPathsOfEveryGeometricTypeBuild) {
  const Json current = {{"type", "circle"}, {"center", {5, 5}}, {"radius", 4}};
  for (const ModelDesc* d : pathTypeDescs()) {
    if (d->type == "gcode" || d->type == "dxf" || d->type == "csv") continue;
    Scenario s = test::defaultScenario().scenario;
    s.path = starterPath(d->type, current);
    EXPECT_EQ(s.path.value("type", std::string()), d->type);
    std::unique_ptr<geo::Curve> c;
    ASSERT_NO_THROW(c = buildScenarioPath(s)) << d->type << ": " << s.path.dump();
    ASSERT_TRUE(c) << d->type;
    // Each starter builds a curve of its own type, not a fallback of another one
    // (a circle is a full arc of the circle's radius).
    const std::string kind(c->kind());
    if (d->type == "circle") {
      EXPECT_EQ(kind, "arc");
      EXPECT_NEAR(c->length(), 2 * std::numbers::pi * 4, 1e-9);
    } else if (d->type == "circular_test") {
      // Both directions, each a full turn plus a lead arc at either end (lead_deg).
      EXPECT_EQ(kind, "composite");
      const double lead = s.path.at("lead_deg").get<double>() * std::numbers::pi / 180;
      EXPECT_NEAR(c->length(), 2 * 4 * (2 * std::numbers::pi + 2 * lead), 1e-9);
    } else {
      EXPECT_EQ(kind, d->type) << s.path.dump();
    }
  }
}

TEST(Document, PathValuesFromText) {
  EXPECT_EQ(pathValueFromText("[1, 2]"), Json::array({1, 2}));
  EXPECT_EQ(pathValueFromText("3.5"), Json(3.5));
  EXPECT_EQ(pathValueFromText("part.ngc"), Json("part.ngc"));
  EXPECT_EQ(pathValueFromText("[1, 2"), Json("[1, 2"));  // not JSON: kept as typed
  EXPECT_EQ(pathValueToText(Json::array({1, 2})), "[1,2]");
  EXPECT_EQ(pathValueToText(Json("a.dxf")), "a.dxf");
}

TEST(Document, RebaseKeepsRelativeFilesPointingAtTheSameFile) {
  Json p = {{"type", "composite"},
            {"segments", Json::array({Json{{"type", "gcode"}, {"file", "parts/a.ngc"}},
                                      Json{{"type", "dxf"}, {"file", "/abs/b.dxf"}}})}};
  rebaseFiles(p, "/work/x", "/work");
  EXPECT_EQ(p["segments"][0]["file"], "x/parts/a.ngc");
  EXPECT_EQ(p["segments"][1]["file"], "/abs/b.dxf");
  rebaseFiles(p, "/work", "/work/y/z");
  EXPECT_EQ(p["segments"][0]["file"], "/work/x/parts/a.ngc");  // outside the new folder: absolute
}

// Issue 17.4: undo texts name the quantity as the panels do, with both values.
TEST(Document, UndoTextsAreHuman) {
  ScenarioDocument doc;
  doc.load(test::defaultScenario(), "default.json");
  doc.setNumber(kXController, "kp", 7.0);
  EXPECT_EQ(doc.undoStack()->undoText(), "X-axis proportional gain 5 → 7");
  // A drag of the same key is one step whose text spans the whole drag.
  doc.setNumber(kXController, "kp", 8.5);
  EXPECT_EQ(doc.undoStack()->count(), 1);
  EXPECT_EQ(doc.undoStack()->undoText(), "X-axis proportional gain 5 → 8.5");
  doc.setModelType(Target{Block::ContourController, 0}, "ccc");
  // Models by their names, not their ids ("ccc").
  EXPECT_EQ(doc.undoStack()->undoText(),
            QString::fromStdString("Contour controller " + findModel(contourControllerDescs(), "none")->label + " → " +
                                   findModel(contourControllerDescs(), "ccc")->label));
  doc.setNumber(Target{Block::Feed, 0}, "rate_mm_s", 40);
  EXPECT_TRUE(doc.undoStack()->undoText().startsWith("Feed ")) << doc.undoStack()->undoText().toStdString();
  EXPECT_TRUE(doc.undoStack()->undoText().endsWith(" → 40"));
  for (int i = 0; i < doc.undoStack()->count(); ++i) {
    EXPECT_FALSE(doc.undoStack()->text(i).contains("axes.")) << doc.undoStack()->text(i).toStdString();
    EXPECT_FALSE(doc.undoStack()->text(i).startsWith("Set ")) << doc.undoStack()->text(i).toStdString();
  }
  QAction* undo = doc.undoStack()->createUndoAction(&doc, "&Undo");
  EXPECT_EQ(undo->text(), "&Undo " + doc.undoStack()->undoText());
}

// Issue 17.3: a load after the first is one undo step that brings back the
// scenario it replaced (a drawn path here), its file name and its edits.
TEST(Document, ALoadIsOneUndoableStep) {
  ScenarioDocument doc;
  doc.load(test::defaultScenario(), "default.json");
  EXPECT_EQ(doc.undoStack()->count(), 0);  // nothing to go back to before the first
  const Json drawn = {{"type", "polyline"}, {"points", {{0, 0}, {10, 0}, {10, 7}}}};
  doc.setPath(drawn, "Draw");
  doc.setNumber(kXController, "kp", 9.0);
  ASSERT_TRUE(doc.isModified());
  io::LoadedScenario other = test::defaultScenario();
  other.scenario.name = "other";
  other.scenario.path = Json{{"type", "circle"}, {"center", {0, 0}}, {"radius", 3}};
  other.path = nullptr;
  int resets = 0;
  QObject::connect(&doc, &ScenarioDocument::documentReset, [&]() { ++resets; });
  doc.load(std::move(other), "other.json");
  EXPECT_EQ(doc.scenario().name, "other");
  EXPECT_EQ(doc.fileName(), "other.json");
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(doc.undoStack()->count(), 3);
  EXPECT_EQ(doc.undoStack()->undoText(), "Open other");
  doc.undoStack()->undo();  // the load, in one step
  EXPECT_EQ(doc.fileName(), "default.json");
  EXPECT_EQ(doc.scenario().path, drawn);
  EXPECT_EQ(kpX(doc), 9.0);
  EXPECT_TRUE(doc.isModified());
  EXPECT_EQ(resets, 2);
  doc.undoStack()->redo();
  EXPECT_EQ(doc.scenario().name, "other");
  EXPECT_FALSE(doc.isModified());
}
