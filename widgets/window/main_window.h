// The main window: wires the document, the simulation runner, the docks
// (Path, Machine, Control, Results) and the plots. It does not simulate or plot
// by itself.
#pragma once

#include <QMainWindow>
#include <QMessageBox>
#include <QString>
#include <QTimer>

#include <functional>
#include <utility>

#include "runner/run_types.h"
#include "window/session_store.h"

class QDockWidget;
class QMenu;

namespace cl::gui {

class Autosave;
class CaptureSession;
class CentralViews;
class CompareDialog;
class ControlPanel;
class CuttingPanel;
class DrawModel;
class DrawTool;
class IdentifyDialog;
class MachinePanel;
class PathPanel;
class ResultsPanel;
class RunStatus;
class ScenarioDocument;
class SimRunner;
class TuningDock;

struct WindowOptions {
  // A constructor, not aggregate initialisation: WindowOptions{false} stays valid
  // as members are added.
  WindowOptions(bool persistSettings = true, QString autosave = QString())  // NOLINT(google-explicit-constructor)
      : persist(persistSettings), autosaveDir(std::move(autosave)) {}
  // false for screenshots and tests: nothing read from or written to QSettings.
  bool persist = true;
  // Folder of the autosave and its lock (util/autosave.h); empty: the
  // application's data folder when `persist`, else no autosave.
  QString autosaveDir;
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(const WindowOptions& opt = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a scenario; on failure the current document stays and *error (and the
  // status line) says why, as "error: FILE:LINE:COL: ...".
  bool openScenario(const QString& file, QString* error = nullptr);
  // A dropped or opened file: scenarios (.json) open, path files become the path.
  bool openAnyFile(const QString& file, QString* error = nullptr);
  // As a user opens a scenario (menus, drop): asks first when there is unsaved
  // work (maybeSave), then opens. False if the user cancelled or it failed.
  bool openWithPrompt(const QString& file, QString* error = nullptr);
  // File > Open capture… (widgets/capture): reads and analyses a recording off the
  // GUI thread; captureShown() or captureFailed() follows. False at once (with
  // *error) for a file that cannot be a capture by itself.
  bool openCapture(const QString& file, QString* error = nullptr);
  // Back to the simulated run of the scenario.
  void closeCapture();
  CaptureSession* captureSession() const { return capture_; }
  // Tools > Identify…: the dialog on the shown capture.
  IdentifyDialog* showIdentify();
  // The result the plots, Results, report and exports show: the capture's
  // analysis while one is shown, else the scenario's latest run.
  RunOutputPtr shownResult() const;
  // Unsaved work (edits, a drawn or G-code path, a trained net): asks Save /
  // Discard / Cancel; true when it is fine to replace the document.
  bool maybeSave(const QString& before);
  // The questions the window asks (save before a load, restore an autosave);
  // tests replace it. Returns the button chosen from `buttons`.
  std::function<QMessageBox::StandardButton(const QString& title, const QString& text,
                                            QMessageBox::StandardButtons buttons)>
      ask;
  Autosave* autosave() const { return autosave_; }
  bool saveScenario(const QString& file, QString* error = nullptr);
  // Writes the PDF report of the shown result (export/report_pdf.h).
  bool exportReport(const QString& file, QString* error = nullptr);
  // Tools > Compare…: shows the comparison dialog on the current scenario.
  CompareDialog* showCompare();
  // The last session's scenario (unsaved edits included), else the default preset.
  void restoreLastSession();
  // Runs `passes` passes of the current scenario (the Train button) and shows the
  // learning curve.
  void train(int passes);
  // Raises a dock by name: path, machine, control, results, cutting, tuning.
  bool raiseDock(const QString& name);
  // View > Reset layout: the docks where they start, sized for the window.
  void resetLayout();
  // The name of a scenario as the title, Results, Compare and the report give it
  // (window/scenario_title.h): its own name while its path is the one it was
  // loaded with, else the path it has now.
  QString titleOf(const Scenario& s) const;

  ScenarioDocument* document() const { return doc_; }
  SimRunner* runner() const { return runner_; }
  CentralViews* views() const { return views_; }
  PathPanel* pathPanel() const { return pathPanel_; }
  MachinePanel* machinePanel() const { return machinePanel_; }
  ControlPanel* controlPanel() const { return controlPanel_; }
  ResultsPanel* resultsPanel() const { return resultsPanel_; }
  CuttingPanel* cuttingPanel() const { return cuttingPanel_; }
  TuningDock* tuningDock() const { return tuningDock_; }
  RunStatus* runStatus() const { return status_; }
  DrawModel* drawModel() const { return draw_; }
  DrawTool* drawTool() const { return drawTool_; }

 signals:
  // A result reached the plots and tables (screenshots and tests wait for it).
  void resultShown(quint64 id);
  void runEnded(quint64 id, bool ok);
  // A capture reached the plots (name as in the title), or could not be opened
  // ("error: FILE:LINE:COL: ...").
  void captureShown(const QString& name);
  void captureFailed(const QString& message);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  bool eventFilter(QObject* o, QEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void buildDocks();
  void buildMenus();
  void buildFileMenu();
  void buildCaptureActions(QMenu* file, QMenu* view, QMenu* tools);  // main_window_capture.cpp
  void showCaptureResult();
  void actOpenCapture();
  void setupAutosave();
  bool offerRecovery();
  void rebuildRecentMenu();
  void onDocumentChanged();
  void onResult(const RunOutputPtr& out);
  void onFailure(const RunFailure& f);
  void updateTitle();
  void addLayoutActions();
  void sizeDocks();
  void followDockShares(int oldWidth);
  QDockWidget* shownOfGroup(QDockWidget* d) const;
  int groupMinimum(QDockWidget* d) const;
  void actOpen();
  void actSave();
  void actSaveAs();
  void actExportPlots();
  void actExportTrace();
  void actExportMetrics();
  void actExportReport();
  void actAbout();
  QString suggestedName(const QString& ext) const;

  WindowOptions opt_;
  SessionStore store_;
  ScenarioDocument* doc_ = nullptr;
  SimRunner* runner_ = nullptr;
  DrawModel* draw_ = nullptr;
  DrawTool* drawTool_ = nullptr;
  CentralViews* views_ = nullptr;
  PathPanel* pathPanel_ = nullptr;
  MachinePanel* machinePanel_ = nullptr;
  ControlPanel* controlPanel_ = nullptr;
  ResultsPanel* resultsPanel_ = nullptr;
  CuttingPanel* cuttingPanel_ = nullptr;
  TuningDock* tuningDock_ = nullptr;
  RunStatus* status_ = nullptr;
  QDockWidget* docks_[6] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
  QMenu* recentMenu_ = nullptr;
  CompareDialog* compare_ = nullptr;
  CaptureSession* capture_ = nullptr;
  IdentifyDialog* identify_ = nullptr;
  Autosave* autosave_ = nullptr;
  QTimer progressDelay_;
  QString lastExportDir_;
  Json namedPath_;            // the path the document was loaded with
  QByteArray defaultLayout_;
  int laidOutWidth_[2] = {0, 0};  // Path group, Results: as the layout or the user last set them  // saveState() right after the docks were made
};

}  // namespace cl::gui
