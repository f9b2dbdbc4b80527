// MainWindow: menus, files (open, save, recent, presets, last session), exports.
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QUndoStack>

#include "capture/capture_load.h"
#include "document/rebase.h"
#include "document/scenario_document.h"
#include "draw/draw_tool.h"
#include "export/image_export_dialog.h"
#include "export/result_export.h"
#include "help/about.h"
#include "help/help_browser.h"
#include "panels/path_panel.h"
#include "plots/plot_widget.h"
#include "draw/draw_model.h"
#include "runner/sim_runner.h"
#include "util/atomic_save.h"
#include "util/autosave.h"
#include "util/error.h"
#include "util/undo_keys.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/presets.h"
#include "window/run_status.h"

namespace cl::gui {

void MainWindow::buildMenus() {
  buildFileMenu();

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = doc_->undoStack()->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_->undoStack()->createRedoAction(this, "&Redo");
  // Ctrl+Shift+Z on every platform theme (offscreen's generic one offers Ctrl+Y only).
  redo->setShortcuts({QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")});
  // From anywhere: floating docks and the Compare dialog included, and past a
  // focused number field (util/undo_keys.h).
  undo->setShortcutContext(Qt::ApplicationShortcut);
  redo->setShortcutContext(Qt::ApplicationShortcut);
  new UndoKeys(this);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QAction* del = edit->addAction("&Delete selected point", this, [this]() { drawTool_->deleteSelected(); });
  del->setShortcut(QKeySequence::Delete);
  del->setToolTip("In drawing mode: removes the selected control point");
  QAction* drawAct = edit->addAction("D&raw path in the XY plot");
  drawAct->setCheckable(true);
  drawAct->setShortcut(QKeySequence("Ctrl+D"));
  connect(drawAct, &QAction::toggled, pathPanel_->drawButton(), &QAbstractButton::setChecked);
  connect(pathPanel_->drawButton(), &QAbstractButton::toggled, drawAct, &QAction::setChecked);

  QMenu* view = menuBar()->addMenu("&View");
  const QStringList tabNames = {"XY path", "Polar (ballbar)", "Contour error", "Tracking error",
                                "Control effort", "Learning curve", "3-D"};
  for (int i = 0; i < tabNames.size(); ++i) {
    QAction* a = view->addAction(tabNames[i], this, [this, i]() { views_->setView(CentralViews::viewNames()[i]); });
    a->setShortcut(QKeySequence(QString("Ctrl+%1").arg(i + 1)));
  }
  view->addAction("&Fit view", QKeySequence("Ctrl+0"), this, [this]() {
    if (PlotWidget* p = views_->currentPlot()) p->fitView();
  });
  view->addSeparator();
  for (QDockWidget* d : docks_) view->addAction(d->toggleViewAction());

  QMenu* tools = menuBar()->addMenu("&Tools");
  tools->addAction("&Compare estimators and controllers…", QKeySequence("Ctrl+Shift+C"), this,
                   [this]() { showCompare(); });
  buildCaptureActions(menuBar()->actions().front()->menu(), view, tools);

  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&User guide", QKeySequence::HelpContents, this, [this]() { ::cl::help::openUserGuide(this); });
  help->addSeparator();
  help->addAction("&About ContourLab", this, &MainWindow::actAbout);
  help->addAction("About &Qt", qApp, &QApplication::aboutQt);
}

void MainWindow::buildFileMenu() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open…", QKeySequence::Open, this, &MainWindow::actOpen);
  recentMenu_ = file->addMenu("Open &recent");
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  QMenu* presets = file->addMenu("&Presets");
  const QString dir = presetDir();
  const QStringList files = presetFiles();
  if (files.isEmpty()) presets->addAction("(no presets found)")->setEnabled(false);
  for (const QString& rel : files) {
    // Presets in a folder (papers/, 3d/) go in a submenu of that name.
    QMenu* target = presets;
    const int slash = rel.lastIndexOf('/');
    if (slash > 0) {
      const QString folder = rel.left(slash);
      target = nullptr;
      for (QAction* a : presets->actions())
        if (a->menu() && a->text() == folder) target = a->menu();
      if (!target) target = presets->addMenu(folder);
    }
    const QString path = dir + "/" + rel;
    target->addAction(QFileInfo(rel).completeBaseName(), this, [this, path]() { openWithPrompt(path); });
  }
  file->addSeparator();
  file->addAction("&Save", QKeySequence::Save, this, &MainWindow::actSave);
  file->addAction("Save &as…", QKeySequence::SaveAs, this, &MainWindow::actSaveAs);
  file->addSeparator();
  file->addAction("&Export plots…", QKeySequence("Ctrl+E"), this, &MainWindow::actExportPlots);
  file->addAction("Export &trace (CSV)…", this, &MainWindow::actExportTrace);
  file->addAction("Export &metrics (JSON / CSV / Markdown)…", this, &MainWindow::actExportMetrics);
  file->addAction("Export &report (PDF)…", QKeySequence("Ctrl+Shift+R"), this, &MainWindow::actExportReport);
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = store_.recentFiles();
  if (recent.isEmpty()) recentMenu_->addAction("(none)")->setEnabled(false);
  for (const QString& f : recent) recentMenu_->addAction(f, this, [this, f]() { openWithPrompt(f); });
}

bool MainWindow::openScenario(const QString& file, QString* error) {
  try {
    io::LoadedScenario ls = io::readScenarioFile(file.toStdString());
    doc_->load(std::move(ls), QFileInfo(file).absoluteFilePath());
    store_.addRecent(file);
    status_->showMessage("Opened " + file);
    return true;
  } catch (const InputError& e) {
    const QString msg = QString::fromStdString(e.formatted());
    status_->showError(msg);
    if (error) *error = msg;
  } catch (const std::exception& e) {
    const QString msg = "error: " + file + ": " + QString::fromUtf8(e.what());
    status_->showError(msg);
    if (error) *error = msg;
  }
  return false;
}

bool MainWindow::openWithPrompt(const QString& file, QString* error) {
  if (!maybeSave("opening " + QFileInfo(file).fileName())) {
    if (error) *error = "cancelled";
    return false;
  }
  return openScenario(file, error);
}

bool MainWindow::maybeSave(const QString& before) {
  if (!doc_->isModified()) return true;
  // Name what would be lost, as the user made it.
  const Scenario& s = doc_->scenario();
  const std::string type = s.path.is_object() ? s.path.value("type", std::string()) : std::string();
  QStringList what{"edits"};
  if (type == "gcode") what << "a G-code path";
  else if (type == "dxf" || type == "csv") what << "a path from a file";
  else if (draw_->complete() && !draw_->points().empty()) what << "a drawn path";
  const RunOutputPtr out = runner_->latest();
  if (out && out->scenario.contourController.type == "neuro" && out->scenario.iterations() > 1)
    what << QString("a network trained over %1 passes (saving the scenario keeps its seed and passes, which "
                    "train the same network again)")
                .arg(out->scenario.iterations());
  const QString name = doc_->fileName().isEmpty() ? QString("The scenario") : QFileInfo(doc_->fileName()).fileName();
  const QMessageBox::StandardButton b =
      ask("Unsaved changes",
          QString("%1 has unsaved work: %2.\n\nSave it before %3? (Opening can also be undone with Edit > Undo.)")
              .arg(name, what.join(", "), before),
          QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (b == QMessageBox::Cancel) return false;
  if (b != QMessageBox::Save) return true;
  actSave();
  return !doc_->isModified();
}

void MainWindow::setupAutosave() {
  if (!ask)
    ask = [this](const QString& title, const QString& text, QMessageBox::StandardButtons buttons) {
      return QMessageBox::question(this, title, text, buttons);
    };
  QString dir = opt_.autosaveDir;
  if (dir.isEmpty() && opt_.persist) dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  if (dir.isEmpty()) return;
  autosave_ = new Autosave(dir, this);
  if (!autosave_->active()) {
    // Another instance owns the autosave; this one must not overwrite it.
    status_->showMessage("Autosave is off: another ContourLab window owns " + autosave_->lockFile());
    return;
  }
  autosave_->setSource([this]() {
    Autosave::Snapshot s;
    s.scenarioJson = QString::fromStdString(io::writeScenario(doc_->scenario()));
    s.file = doc_->fileName();
    s.baseDir = QString::fromStdString(doc_->scenario().baseDir);
    return s;
  });
  // The stack's index, not ScenarioDocument::changed: that fires inside the
  // command's redo(), before the stack knows it is no longer clean.
  connect(doc_->undoStack(), &QUndoStack::indexChanged, autosave_, [this]() {
    if (doc_->isModified()) autosave_->schedule();
    else autosave_->clear();
  });
  connect(doc_->undoStack(), &QUndoStack::cleanChanged, autosave_, [this](bool clean) {
    if (clean) autosave_->clear();
    else autosave_->schedule();
  });
}

bool MainWindow::offerRecovery() {
  if (!autosave_ || autosave_->recovery().scenarioJson.isEmpty()) return false;
  const Autosave::Snapshot r = autosave_->recovery();
  autosave_->dropRecovery();
  const QString from = r.file.isEmpty() ? QString("an unsaved scenario") : QFileInfo(r.file).fileName();
  const QMessageBox::StandardButton b =
      ask("Restore unsaved work",
          QString("ContourLab did not close cleanly last time. Restore the edits of %1 autosaved at %2?")
              .arg(from, autosave_->recoveryTime().toString("yyyy-MM-dd HH:mm:ss")),
          QMessageBox::Yes | QMessageBox::No);
  if (b != QMessageBox::Yes) {
    autosave_->clear();
    return false;
  }
  const QString name =
      QDir(r.baseDir.isEmpty() ? QDir::currentPath() : r.baseDir).filePath("(autosave).json");
  try {
    io::LoadedScenario ls = io::readScenarioText(r.scenarioJson.toStdString(), name.toStdString());
    doc_->load(std::move(ls), r.file);
    doc_->undoStack()->resetClean();
    autosave_->writeNow();
    status_->showMessage("Restored the autosaved edits of " + from);
    return true;
  } catch (const InputError& e) {
    status_->showError("could not restore the autosave: " + QString::fromStdString(e.formatted()));
  } catch (const std::exception& e) {
    status_->showError("could not restore the autosave: " + QString::fromUtf8(e.what()));
  }
  return false;
}

bool MainWindow::openAnyFile(const QString& file, QString* error) {
  // A recording (capture JSON, trace.csv, named capture columns, halscope log)
  // opens as a capture; other tables stay path files.
  if (opensAsCapture(captureKind(file))) return openCapture(file, error);
  if (file.endsWith(".json", Qt::CaseInsensitive)) return openWithPrompt(file, error);
  QString err;
  if (pathPanel_->usePathFile(file, &err)) {
    status_->showMessage("Path from " + QFileInfo(file).fileName());
    return true;
  }
  status_->showError(err);
  if (error) *error = err;
  return false;
}

bool MainWindow::saveScenario(const QString& file, QString* error) {
  const QString abs = QFileInfo(file).absoluteFilePath();
  const Scenario s = rebased(doc_->scenario(), QFileInfo(abs).absolutePath().toStdString());
  QString err;
  if (!writeTextFile(abs, io::writeScenario(s), &err)) {
    status_->showError(err);
    if (error) *error = err;
    return false;
  }
  if (s.baseDir != doc_->scenario().baseDir) doc_->replace(s);
  doc_->markSaved(abs);
  store_.addRecent(abs);
  status_->showMessage("Saved " + abs);
  return true;
}

void MainWindow::restoreLastSession() {
  // An autosave left by a session that did not close comes first: it is newer
  // than anything the last clean close stored.
  if (offerRecovery()) return;
  const SessionStore::LastScenario last = store_.last();
  if (!last.text.isEmpty()) {
    // Unsaved edits of the last session; the fake file name only sets the folder
    // relative path names resolve against.
    const QString name = QDir(last.baseDir.isEmpty() ? QDir::currentPath() : last.baseDir).filePath("(last session).json");
    try {
      io::LoadedScenario ls = io::readScenarioText(last.text.toStdString(), name.toStdString());
      doc_->load(std::move(ls), last.file);
      // Still modified against the file it came from (or never saved).
      doc_->undoStack()->resetClean();
      status_->showMessage("Restored the last session");
      return;
    } catch (const std::exception&) {
      // Fall through to the file or the default preset.
    }
  }
  if (!last.file.isEmpty() && QFileInfo::exists(last.file) && openScenario(last.file)) return;
  const QString def = defaultScenario();
  if (!def.isEmpty()) openScenario(def);
}

QString MainWindow::suggestedName(const QString& ext) const {
  QString base = QFileInfo(doc_->fileName()).completeBaseName();
  if (base.isEmpty()) base = "contourlab";
  const QString dir = lastExportDir_.isEmpty() ? QDir::homePath() : lastExportDir_;
  return QDir(dir).filePath(base + "." + ext);
}

void MainWindow::actOpen() {
  // The path formats from the importer table: "Path files (...);;G-code (...);;...".
  const QString paths = pathFileFilter();
  const QString allPaths = paths.section(";;", 0, 0).section('(', 1).chopped(1);
  const QString f = QFileDialog::getOpenFileName(
      this, "Open", QFileInfo(doc_->fileName()).absolutePath(),
      "Scenarios and paths (*.json " + allPaths + ");;Scenarios (*.json);;" + paths);
  if (!f.isEmpty()) openAnyFile(f);  // a scenario asks about unsaved work first
}

void MainWindow::actSave() {
  if (doc_->fileName().isEmpty() || !doc_->fileName().endsWith(".json")) return actSaveAs();
  saveScenario(doc_->fileName());
}

void MainWindow::actSaveAs() {
  const QString f = QFileDialog::getSaveFileName(this, "Save scenario", doc_->fileName(), "Scenarios (*.json)");
  if (f.isEmpty()) return;
  saveScenario(f.endsWith(".json", Qt::CaseInsensitive) ? f : f + ".json");
}

void MainWindow::actExportPlots() {
  PlotWidget* current = views_->currentPlot();
  const QString currentName = current ? current->title() : QString("3-D view");
  ImageExportDialog dlg(currentName, suggestedName("png"), this);
  if (dlg.exec() != QDialog::Accepted) return;
  const ImageExportRequest r = dlg.request();
  lastExportDir_ = QFileInfo(r.file).absolutePath();
  QString err;
  if (!current && !r.all) {
    // The 3-D view exports as a picture only.
    const QString f = plotFileName(r.file, currentName, false, ImageFormat::Png);
    const QImage img = views_->render3D(QSize(r.image.width, r.image.height));
    if (!saveImageAtomically(img, f, "PNG")) return status_->showError("could not export the 3-D view to " + f);
    return status_->showMessage("Exported " + f);
  }
  const QStringList files = exportPlots(views_->plots(), current, r, &err);
  if (files.isEmpty()) return status_->showError(err);
  status_->showMessage(QString("Exported %1 file(s): %2").arg(files.size()).arg(files.join(", ")));
}

void MainWindow::actExportTrace() {
  const RunOutputPtr out = shownResult();
  if (!out) return status_->showError("no result to export yet");
  const QString f = QFileDialog::getSaveFileName(this, "Export trace", suggestedName("csv"), "CSV (*.csv)");
  if (f.isEmpty()) return;
  lastExportDir_ = QFileInfo(f).absolutePath();
  QString err;
  if (exportTrace(*out, f, &err)) status_->showMessage("Exported " + f);
  else status_->showError(err);
}

void MainWindow::actExportMetrics() {
  const RunOutputPtr out = shownResult();
  if (!out) return status_->showError("no result to export yet");
  const QString f = QFileDialog::getSaveFileName(this, "Export metrics", suggestedName("json"),
                                                 "JSON (*.json);;CSV (*.csv);;Markdown (*.md)");
  if (f.isEmpty()) return;
  lastExportDir_ = QFileInfo(f).absolutePath();
  QString err;
  if (exportMetrics(*out, f, &err)) status_->showMessage("Exported " + f);
  else status_->showError(err);
}

void MainWindow::actAbout() { help::showAbout(this); }

}  // namespace cl::gui
