// Fields as a user meets them (issue 17.9-17.11): one number format whatever the
// locale, bad values marked and kept with the reason, points in a table with
// add/delete rows, help texts without raw Markdown.
#include <gtest/gtest.h>

#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSpinBox>
#include <QTableWidget>
#include <QTest>

#include "control/axis_controller.h"
#include "document/scenario_document.h"
#include "panels/control_panel.h"
#include "panels/model_picker.h"
#include "panels/param_form.h"
#include "panels/path_panel.h"
#include "panels/points_editor.h"
#include "panels/slider_spin.h"
#include "runner/sim_runner.h"
#include "sim/scenario.h"
#include "util/field_error.h"
#include "util/help_text.h"
#include "util/number_format.h"
#include "widget_test_util.h"
#include "window/main_window.h"

using namespace cl;
using namespace cl::gui;

namespace {

// Types `text` into a spin box or line edit as a user does, then Enter.
void typeInto(QWidget* w, const QString& text) {
  w->setFocus();
  if (auto* sb = qobject_cast<QAbstractSpinBox*>(w)) {
    sb->selectAll();
    QTest::keyClicks(sb, text);
  } else if (auto* le = qobject_cast<QLineEdit*>(w)) {
    le->selectAll();
    QTest::keyClicks(le, text);
  }
  QTest::keyClick(w, Qt::Key_Return);
}

ParamForm* pathForm(MainWindow& w) { return w.pathPanel()->findChild<ModelPicker*>()->form(); }

// With CONTOURLAB_SHOTS set, a picture of `w` for people to look at.
void shot(QWidget* w, const char* name) {
  if (!qEnvironmentVariableIsSet("CONTOURLAB_SHOTS")) return;
  w->grab().save(qEnvironmentVariable("CONTOURLAB_SHOTS") + "/" + name + ".png");
}

}  // namespace

TEST(Fields, NumbersReadTheSameInEveryLocale) {
  const QLocale before;
  QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
  {
    const ModelDesc& pid = *findModel(axisControllerDescs(), "pid");
    ParamForm form(pid);
    ParamValues v = defaultValues(pid);
    v.set("kp", 1000000.0);
    v.set("kd", 0.045);
    form.setValues(v);
    auto* kp = qobject_cast<SliderSpin*>(form.editor("kp"));
    auto* kd = qobject_cast<SliderSpin*>(form.editor("kd"));
    ASSERT_TRUE(kp && kd);
    EXPECT_EQ(kp->spin()->text(), "1000000");  // no "1.000.000" / "10,000"
    EXPECT_EQ(kd->spin()->text(), "0.045");    // no "0,045"
    // Small values in plain decimals, as the tables show them.
    EXPECT_EQ(formatNumber(9.2706e-05), "0.000092706");
    EXPECT_EQ(formatNumber(4047), "4047");
    // Typed with a point, read with a point.
    typeInto(kd->spin(), "0.5");
    EXPECT_EQ(kd->value(), 0.5);
  }
  QLocale::setDefault(before);
}

// Issue 17.10: radius -5 is marked, explained, kept as typed; the document keeps
// 10 until the field holds a valid value, and a valid one clears the mark.
TEST(Fields, ABadRadiusIsMarkedAndKeptNotReverted) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  w.show();
  ParamForm* form = pathForm(w);
  ASSERT_NE(form, nullptr);
  auto* radius = qobject_cast<SliderSpin*>(form->editor("radius"));
  ASSERT_NE(radius, nullptr);
  const int steps = w.document()->undoStack()->count();
  typeInto(radius->spin(), "-5");
  radius->spin()->clearFocus();  // leaving the field does not put 10 back
  EXPECT_EQ(radius->spin()->text(), "-5");
  EXPECT_EQ(w.document()->scenario().path["radius"], 10);
  EXPECT_EQ(w.document()->undoStack()->count(), steps);
  EXPECT_TRUE(hasFieldError(radius->spin()));
  EXPECT_TRUE(radius->error().contains("out of range")) << radius->error().toStdString();
  EXPECT_TRUE(radius->error().contains("0 < radius")) << radius->error().toStdString();
  EXPECT_TRUE(radius->spin()->toolTip().contains("out of range"));
  // The reason is also written under the field.
  bool inline_ = false;
  for (QLabel* l : form->findChildren<QLabel*>()) inline_ = inline_ || (l->isVisible() && l->text() == radius->error());
  EXPECT_TRUE(inline_);
  w.resize(1600, 1000);
  shot(w.pathPanel(), "path_dock_bad_radius");
  // Another edit elsewhere re-syncs the panels: the bad text stays.
  w.document()->setNumber(Target{Block::AxisController, 0}, "kp", 6.0);
  EXPECT_EQ(radius->spin()->text(), "-5");
  // Fixed: taken, unmarked.
  typeInto(radius->spin(), "12");
  EXPECT_EQ(w.document()->scenario().path["radius"], 12.0);
  EXPECT_FALSE(hasFieldError(radius->spin()));
  EXPECT_TRUE(radius->error().isEmpty());
}

TEST(Fields, AMalformedCentreIsMarkedAndKept) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  w.show();
  ParamForm* form = pathForm(w);
  auto* centre = qobject_cast<QLineEdit*>(form->editor("center"));
  ASSERT_NE(centre, nullptr);
  const Json before = w.document()->scenario().path["center"];
  typeInto(centre, "[3, oops]");
  centre->clearFocus();
  EXPECT_EQ(centre->text(), "[3, oops]");
  EXPECT_EQ(w.document()->scenario().path["center"], before);
  EXPECT_TRUE(hasFieldError(centre));
  EXPECT_TRUE(form->errorOf("center").contains("[x, y]")) << form->errorOf("center").toStdString();
  shot(w.pathPanel(), "path_dock_bad_centre");
  typeInto(centre, "[3, 4]");
  EXPECT_EQ(w.document()->scenario().path["center"], Json::array({3, 4}));
  EXPECT_FALSE(hasFieldError(centre));
}

// Issue 17.11: points of a polyline in a table with add / delete, not raw JSON.
TEST(Fields, PointsAreEditedInATable) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  w.document()->setPath(Json{{"type", "polyline"}, {"points", {{0, 0}, {10, 0}, {10, 5}}}}, "polyline");
  ParamForm* form = pathForm(w);
  auto* pe = qobject_cast<PointsEditor*>(form->editor("points"));
  ASSERT_NE(pe, nullptr);
  ASSERT_EQ(pe->rows(), 3);
  EXPECT_EQ(pe->table()->columnCount(), 2);
  EXPECT_EQ(pe->table()->item(2, 1)->text(), "5");
  // Edit a cell: the path follows.
  pe->table()->item(1, 0)->setText("12.5");
  EXPECT_EQ(w.document()->scenario().path["points"][1][0], 12.5);
  // Add after the last (continues the last step), delete the first.
  pe->table()->clearSelection();
  pe->addRow();
  ASSERT_EQ(pe->rows(), 4);
  EXPECT_EQ(w.document()->scenario().path["points"].size(), 4u);
  EXPECT_EQ(w.document()->scenario().path["points"][3], Json::array({7.5, 10}));
  pe->table()->selectRow(0);
  pe->deleteSelectedRows();
  EXPECT_EQ(w.document()->scenario().path["points"].size(), 3u);
  EXPECT_EQ(w.document()->scenario().path["points"][0], Json::array({12.5, 0}));
  w.show();
  shot(w.pathPanel(), "path_dock_points_table");
  // A cell that is not a number is marked; the path keeps its points.
  pe->table()->item(0, 1)->setText("x");
  EXPECT_TRUE(hasFieldError(pe->table()));
  EXPECT_EQ(w.document()->scenario().path["points"][0], Json::array({12.5, 0}));
  // Undo reaches the table too.
  w.document()->undoStack()->undo();
  EXPECT_EQ(w.document()->scenario().path["points"].size(), 4u);
  EXPECT_EQ(pe->rows(), 4);
}

TEST(Fields, HelpTextsShowNoRawMarkdown) {
  EXPECT_EQ(helpHtml(QString("a `turns` b, see `docs/gcode.md` & **c**")),
            "a <code>turns</code> b, see <code>docs/gcode.md</code> &amp; <b>c</b>");
  EXPECT_EQ(helpPlain("see `docs/gcode.md`"), "see docs/gcode.md");
  // Every model doc shown by a picker, every parameter tooltip: no backtick left.
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(QString::fromStdString(test::sourceFile("resources/scenarios/default.json"))));
  for (const char* type : {"circle", "line", "gcode", "polyline", "helix"}) {
    w.document()->setModelType(Target{Block::Path, 0}, type);
    for (QLabel* l : w.pathPanel()->findChildren<QLabel*>())
      EXPECT_FALSE(!l->isHidden() && l->text().contains('`')) << type << ": " << l->text().toStdString();
    for (QWidget* x : w.pathPanel()->findChildren<QWidget*>())
      EXPECT_FALSE(x->toolTip().contains('`')) << type << ": " << x->toolTip().toStdString();
  }
}

// The readout format of the Results table, the status line and the plots'
// readouts (util/number_format.h), against the values it is meant for.
TEST(Fields, ReadoutFormatIsPlainDecimalsWithFourSignificantDigits) {
  const struct {
    double v;
    const char* text;
  } table[] = {
      {14.1494, "14.15"},     {7.94, "7.940"},          {0.0639891, "0.06399"},   {6.25e-05, "0.00006250"},
      {132650, "132650"},     {1015, "1015"},           {500, "500"},             {-3.14159, "-3.142"},
      {9.99996, "10.00"},     {999.96, "1000"},         {0.5, "0.5000"},          {0, "0"},
      {1.6434e-08, "1.643×10⁻⁸"}, {6.0206e-28, "6.021×10⁻²⁸"}, {9.99996e-7, "1.000×10⁻⁶"}, {2.5e9, "2.500×10⁹"},
      {2.5e12, "2.500×10¹²"}, {NAN, "–"},
  };
  for (const auto& row : table) EXPECT_EQ(formatReadout(row.v), QString::fromUtf8(row.text)) << row.v;
  EXPECT_EQ(formatReadout(3.8247, 3), "3.82");
  // No group separator and a point, whatever the desktop's locale.
  const QLocale before;
  QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
  EXPECT_EQ(formatReadout(12345.678), "12346");
  EXPECT_EQ(formatReadout(1.5), "1.500");
  QLocale::setDefault(before);
}

// Issue 17: the red mark on a bad field hid the spin box's arrows (a style sheet
// border makes Qt draw the buttons by style sheet). Marked, the field's buttons
// still show their arrows -- as many dark arrow pixels as before -- and the text
// area is marked.
TEST(Fields, TheErrorMarkKeepsTheSpinArrows) {
  QWidget top;
  auto* spin = new NumberSpin(&top);
  spin->setRange(-100, 100);
  spin->setValue(-5);
  spin->resize(120, spin->sizeHint().height());
  top.resize(140, 60);
  top.show();
  QTest::qWait(20);
  QStyleOptionSpinBox opt;
  opt.initFrom(spin);
  opt.subControls = QStyle::SC_All;
  opt.buttonSymbols = spin->buttonSymbols();
  opt.stepEnabled = QAbstractSpinBox::StepUpEnabled | QAbstractSpinBox::StepDownEnabled;
  // The buttons without the field's frame (which the mark turns red).
  const QRect up =
      spin->style()->subControlRect(QStyle::CC_SpinBox, &opt, QStyle::SC_SpinBoxUp, spin).adjusted(3, 2, -3, -1);
  const QRect down =
      spin->style()->subControlRect(QStyle::CC_SpinBox, &opt, QStyle::SC_SpinBoxDown, spin).adjusted(3, 1, -3, -2);
  const QRect edit = spin->style()->subControlRect(QStyle::CC_SpinBox, &opt, QStyle::SC_SpinBoxEditField, spin);
  ASSERT_FALSE(up.isEmpty());
  ASSERT_FALSE(down.isEmpty());
  auto darkPixels = [](const QImage& img, const QRect& r) {
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y)
      for (int x = r.left(); x <= r.right(); ++x) n += qGray(img.pixel(x, y)) < 110;
    return n;
  };
  const QImage before = spin->grab().toImage();
  setFieldError(spin, "-5 is out of range");
  QTest::qWait(20);
  EXPECT_TRUE(spin->styleSheet().isEmpty());
  const QImage marked = spin->grab().toImage();
  ASSERT_EQ(before.size(), marked.size());
  EXPECT_GT(darkPixels(before, up), 2);
  EXPECT_EQ(darkPixels(marked, up), darkPixels(before, up)) << "the up arrow changed";
  EXPECT_EQ(darkPixels(marked, down), darkPixels(before, down)) << "the down arrow changed";
  EXPECT_NE(before.copy(edit), marked.copy(edit)) << "the field is not marked";
  setFieldError(spin, QString());
  QTest::qWait(20);
  EXPECT_EQ(spin->grab().toImage().copy(edit), before.copy(edit));
}
