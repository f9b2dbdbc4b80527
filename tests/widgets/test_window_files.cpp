// The window's files and history (issues 17.3, 17.4, 15.10): undo from a focused
// number field, unsaved work asked about before a load, the load undoable, the
// autosave written, offered after a crash and owned by one instance, exports
// written atomically.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QLockFile>
#include <QMenu>
#include <QMenuBar>
#include <QTest>

#include "document/scenario_document.h"
#include "io/scenario_io.h"
#include "panels/control_panel.h"
#include "panels/model_picker.h"
#include "panels/param_form.h"
#include "panels/slider_spin.h"
#include "runner/sim_runner.h"
#include "util/atomic_save.h"
#include "util/autosave.h"
#include "widget_test_util.h"
#include "window/main_window.h"

using namespace cl;
using namespace cl::gui;

namespace {

QString src(const char* rel) { return QString::fromStdString(test::sourceFile(rel)); }
double kpX(const MainWindow& w) { return w.document()->scenario().axes[0].controller.values.get("kp"); }

// Records the questions asked and answers with `answer`.
struct Asker {
  QMessageBox::StandardButton answer = QMessageBox::Cancel;
  QStringList asked;
  void install(MainWindow& w) {
    w.ask = [this](const QString& title, const QString& text, QMessageBox::StandardButtons) {
      asked << title + ": " + text;
      return answer;
    };
  }
};

}  // namespace

// Issue 17.4: Ctrl+Z and Ctrl+Shift+Z while a number field has focus undo and
// redo the document, not the field's text.
TEST(WindowFiles, CtrlZFromAFocusedNumberFieldUndoesTheDocument) {
  MainWindow w(WindowOptions{false});
  ASSERT_TRUE(w.openScenario(src("resources/scenarios/default.json")));
  w.show();
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  w.raiseDock("control");
  auto* kp = qobject_cast<SliderSpin*>(w.controlPanel()->axisPicker(0)->form()->editor("kp"));
  ASSERT_NE(kp, nullptr);
  kp->spin()->setFocus();
  kp->spin()->selectAll();
  QTest::keyClicks(kp->spin(), "7");
  QTest::keyClick(kp->spin(), Qt::Key_Return);
  ASSERT_EQ(kpX(w), 7.0);
  // Edit > Undo names the edit as a person would.
  QAction* undoAct = nullptr;
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text().startsWith("&Undo")) undoAct = a;
  ASSERT_NE(undoAct, nullptr);
  EXPECT_EQ(undoAct->text(), "&Undo X-axis proportional gain 5 → 7");
  if (qEnvironmentVariableIsSet("CONTOURLAB_SHOTS")) {
    for (QMenu* m : w.menuBar()->findChildren<QMenu*>())
      if (m->title() == "&Edit") {
        m->popup(w.mapToGlobal(QPoint(60, 30)));
        QTest::qWait(100);
        m->grab().save(qEnvironmentVariable("CONTOURLAB_SHOTS") + "/edit_menu_undo_text.png");
        m->hide();
      }
  }
  EXPECT_TRUE(kp->spin()->hasFocus());
  // The keys go to the focused field, as a user's would.
  QTest::keyClick(kp->spin(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(kpX(w), 5.0);
  EXPECT_EQ(kp->spin()->value(), 5.0);
  QTest::keyClick(kp->spin(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(kpX(w), 7.0);
}

// Issue 17.3: unsaved work is asked about; Cancel keeps it, Discard loads and
// Edit > Undo brings it back.
TEST(WindowFiles, LoadingAPresetAsksAboutUnsavedWorkAndCanBeUndone) {
  MainWindow w(WindowOptions{false});
  Asker ask;
  ask.install(w);
  ASSERT_TRUE(w.openScenario(src("resources/scenarios/default.json")));
  // Unchanged: no question.
  ASSERT_TRUE(w.openWithPrompt(src("resources/scenarios/default.json")));
  EXPECT_TRUE(ask.asked.isEmpty());
  // A G-code path and a gain edit are unsaved work.
  ASSERT_TRUE(w.openAnyFile(src("resources/scenarios/3d/helices_g17_g18.ngc")));
  w.document()->setNumber(Target{Block::AxisController, 0}, "kp", 8.0);
  ASSERT_TRUE(w.document()->isModified());
  const std::string edited = io::writeScenario(w.document()->scenario());
  ask.answer = QMessageBox::Cancel;
  QString err;
  EXPECT_FALSE(w.openWithPrompt(src("resources/scenarios/default.json"), &err));
  ASSERT_EQ(ask.asked.size(), 1);
  EXPECT_TRUE(ask.asked[0].contains("G-code path")) << ask.asked[0].toStdString();
  EXPECT_EQ(io::writeScenario(w.document()->scenario()), edited);  // nothing lost
  // Discard: the preset opens; one undo step brings the edited scenario back.
  ask.answer = QMessageBox::Discard;
  ASSERT_TRUE(w.openWithPrompt(src("resources/scenarios/default.json")));
  EXPECT_EQ(ask.asked.size(), 2);
  EXPECT_EQ(kpX(w), 5.0);
  EXPECT_FALSE(w.document()->isModified());
  w.document()->undoStack()->undo();
  EXPECT_EQ(io::writeScenario(w.document()->scenario()), edited);
  EXPECT_EQ(w.document()->scenario().path["type"], "gcode");
  EXPECT_TRUE(w.document()->isModified());
}

TEST(WindowFiles, SaveAnswerSavesBeforeLoading) {
  MainWindow w(WindowOptions{false});
  Asker ask;
  ask.install(w);
  const QString file = test::tempDir() + "/mine.json";
  ASSERT_TRUE(w.openScenario(src("resources/scenarios/default.json")));
  ASSERT_TRUE(w.saveScenario(file));
  w.document()->setNumber(Target{Block::AxisController, 0}, "kp", 6.5);
  ask.answer = QMessageBox::Save;
  ASSERT_TRUE(w.openWithPrompt(src("resources/scenarios/default.json")));
  const io::LoadedScenario back = io::readScenarioFile(file.toStdString());
  EXPECT_EQ(back.scenario.axes[0].controller.values.get("kp"), 6.5);
}

// Issue 15.10: the autosave is written a moment after an edit, atomically, and
// removed by a clean exit.
TEST(WindowFiles, AutosaveIsWrittenAfterAnEditAndRemovedOnACleanExit) {
  const QString dir = test::tempDir() + "/autosave1";
  QString file;
  {
    WindowOptions o{false};
    o.autosaveDir = dir;
    MainWindow w(o);
    ASSERT_NE(w.autosave(), nullptr);
    ASSERT_TRUE(w.autosave()->active());
    w.autosave()->setDelay(50);
    file = w.autosave()->file();
    ASSERT_TRUE(w.openScenario(src("resources/scenarios/default.json")));
    EXPECT_FALSE(QFile::exists(file));  // nothing unsaved yet
    w.document()->setNumber(Target{Block::AxisController, 0}, "kp", 7.25);
    ASSERT_TRUE(test::waitUntil([&] { return QFile::exists(file); }, 5000));
    Autosave::Snapshot s;
    ASSERT_TRUE(Autosave::read(file, &s));
    const io::LoadedScenario back = io::readScenarioText(s.scenarioJson.toStdString(), (dir + "/x.json").toStdString());
    EXPECT_EQ(back.scenario.axes[0].controller.values.get("kp"), 7.25);
    EXPECT_TRUE(s.file.endsWith("default.json"));
    // No temporary file is left beside it.
    EXPECT_EQ(QDir(dir).entryList(QDir::Files | QDir::Hidden).filter(".json").size(), 1);
    // Undone to the saved state: nothing to lose, no autosave.
    w.document()->undoStack()->undo();
    EXPECT_FALSE(QFile::exists(file));
    w.document()->undoStack()->redo();
    ASSERT_TRUE(test::waitUntil([&] { return QFile::exists(file); }, 5000));
  }
  EXPECT_FALSE(QFile::exists(file));  // a clean exit
}

// An autosave found at start (the last session crashed) is offered; Yes
// restores its edits as unsaved work.
TEST(WindowFiles, RestoreIsOfferedAfterACrash) {
  const QString dir = test::tempDir() + "/autosave2";
  QDir().mkpath(dir);
  // What a crashed session leaves: an autosave and no live lock owner.
  io::LoadedScenario ls = test::defaultScenario();
  ls.scenario.axes[0].controller.values.set("kp", 3.75);
  ls.scenario.name = "crashed edits";
  {
    Autosave crashed(dir);
    ASSERT_TRUE(crashed.active());
    crashed.setSource([&]() {
      return Autosave::Snapshot{QString::fromStdString(io::writeScenario(ls.scenario)), "/nowhere/mine.json",
                                QString::fromStdString(ls.scenario.baseDir)};
    });
    ASSERT_TRUE(crashed.writeNow());
    // Simulated crash: the file stays, the lock's process is "gone" (see below).
    QFile::copy(crashed.file(), dir + "/keep.json");
  }
  QFile::rename(dir + "/keep.json", dir + "/autosave.json");
  WindowOptions o{false};
  o.autosaveDir = dir;
  {
    MainWindow w(o);
    Asker ask;
    ask.install(w);
    ASSERT_FALSE(w.autosave()->recovery().scenarioJson.isEmpty());
    EXPECT_TRUE(w.autosave()->recovery().file.endsWith("mine.json"));
    ask.answer = QMessageBox::Yes;
    w.restoreLastSession();
    ASSERT_EQ(ask.asked.size(), 1);
    EXPECT_TRUE(ask.asked[0].contains("did not close cleanly")) << ask.asked[0].toStdString();
    EXPECT_EQ(w.document()->scenario().name, "crashed edits");
    EXPECT_EQ(kpX(w), 3.75);
    EXPECT_TRUE(w.document()->isModified());
    EXPECT_EQ(w.document()->fileName(), "/nowhere/mine.json");
  }
  // The restored session closed cleanly: nothing is offered next time.
  {
    MainWindow w(o);
    EXPECT_TRUE(w.autosave()->recovery().scenarioJson.isEmpty());
  }
}

TEST(WindowFiles, TheLockKeepsASecondInstanceFromTheAutosave) {
  const QString dir = test::tempDir() + "/autosave3";
  Autosave first(dir);
  ASSERT_TRUE(first.active());
  EXPECT_TRUE(QFile::exists(first.lockFile()));
  // A second instance (here: a second owner in this process) does not get it.
  QLockFile other(first.lockFile());
  EXPECT_FALSE(other.tryLock(0));
  Autosave second(dir);
  EXPECT_FALSE(second.active());
  second.setSource([]() { return Autosave::Snapshot{"{}", {}, {}}; });
  EXPECT_FALSE(second.writeNow());
  EXPECT_FALSE(QFile::exists(first.file()));
}

TEST(WindowFiles, AtomicSaveLeavesTheOldFileOnFailureAndNoTemporaries) {
  const QString dir = test::tempDir() + "/atomic";
  QDir().mkpath(dir);
  const QString f = dir + "/plot.png";
  QImage a(8, 8, QImage::Format_RGB32);
  a.fill(Qt::red);
  QString err;
  ASSERT_TRUE(saveImageAtomically(a, f, nullptr, &err)) << err.toStdString();
  EXPECT_EQ(QImage(f).pixelColor(0, 0), QColor(Qt::red));
  EXPECT_TRUE(QFileInfo(f).permissions() & QFile::ReadOther);
  // A writer that fails leaves the old file as it was.
  EXPECT_FALSE(saveAtomically(f, [](const QString& tmp) {
    QFile t(tmp);
    t.open(QIODevice::WriteOnly);
    t.write("half");
    return false;
  }, &err));
  EXPECT_EQ(QImage(f).pixelColor(0, 0), QColor(Qt::red));
  a.fill(Qt::blue);
  ASSERT_TRUE(saveImageAtomically(a, f, "PNG"));
  EXPECT_EQ(QImage(f).pixelColor(0, 0), QColor(Qt::blue));
  EXPECT_EQ(QDir(dir).entryList(QDir::Files | QDir::Hidden), QStringList{"plot.png"});
}
