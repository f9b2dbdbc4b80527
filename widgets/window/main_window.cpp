#include "window/main_window.h"

#include <QCloseEvent>
#include <QResizeEvent>
#include <QDockWidget>
#include <QMenuBar>
#include <QMimeData>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "capture/capture_load.h"
#include "capture/capture_session.h"
#include "document/scenario_document.h"
#include "help/dock_help.h"
#include "help/help_browser.h"
#include "help/help_sections.h"
#include "draw/draw_model.h"
#include "draw/draw_tool.h"
#include "io/scenario_io.h"
#include "panels/control_panel.h"
#include "panels/cutting_panel.h"
#include "panels/machine_panel.h"
#include "panels/path_panel.h"
#include "panels/results_panel.h"
#include "plots/xy_plot.h"
#include "runner/sim_runner.h"
#include "tuning/tuning_dock.h"
#include "window/central_views.h"
#include "window/presets.h"
#include "window/run_status.h"
#include "window/scenario_title.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

// Long runs show a progress bar; short ones (live tuning) never flash one.
constexpr int kProgressDelayMs = 300;

// A dock's scroll area asks for the width of its form (plus the vertical
// scroll bar), so a dock is never narrower than what it holds: nothing is cut
// off at the right edge (spin and combo arrows, sliders), and only the height
// scrolls. Forms change with the model picked, so the hint follows them.
class DockScroll : public QScrollArea {
 public:
  explicit DockScroll(QWidget* parent) : QScrollArea(parent) {}
  QSize minimumSizeHint() const override {
    const QWidget* w = widget();
    if (!w) return QScrollArea::minimumSizeHint();
    return {w->minimumSizeHint().width() + chrome(), std::min(w->minimumSizeHint().height(), 120)};
  }
  QSize sizeHint() const override {
    const QWidget* w = widget();
    if (!w) return QScrollArea::sizeHint();
    return {w->sizeHint().width() + chrome(), w->sizeHint().height()};
  }
  bool eventFilter(QObject* o, QEvent* e) override {
    if (o == widget() && e->type() == QEvent::LayoutRequest) updateGeometry();
    return QScrollArea::eventFilter(o, e);
  }

 private:
  int chrome() const { return verticalScrollBar()->sizeHint().width() + 2 * frameWidth(); }
};

QDockWidget* makeDock(QMainWindow* w, const QString& title, const QString& name, QWidget* content) {
  auto* dock = new QDockWidget(title, w);
  dock->setObjectName(name);
  auto* scroll = new DockScroll(dock);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  // The dock is as wide as its form (DockScroll); a floating dock made smaller
  // than that by hand still scrolls instead of cutting.
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  scroll->setWidget(content);
  content->installEventFilter(scroll);
  dock->setWidget(scroll);
  return dock;
}

}  // namespace

MainWindow::MainWindow(const WindowOptions& opt, QWidget* parent)
    : QMainWindow(parent), opt_(opt), store_(opt.persist) {
  setObjectName("ContourLabMainWindow");
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  doc_ = new ScenarioDocument(this);
  runner_ = new SimRunner(this);
  views_ = new CentralViews(this);
  setCentralWidget(views_);
  draw_ = new DrawModel(doc_, this);
  drawTool_ = new DrawTool(draw_, views_->xy(), doc_, this);
  status_ = new RunStatus(this);
  statusBar()->addWidget(status_, 1);
  statusBar()->setSizeGripEnabled(true);

  buildDocks();
  installEventFilter(this);  // separator drags (followDockShares)
  buildMenus();
  addLayoutActions();
  setupAutosave();

  connect(doc_, &ScenarioDocument::changed, this, &MainWindow::onDocumentChanged);
  connect(doc_, &ScenarioDocument::fileNameChanged, this, &MainWindow::updateTitle);
  // The name the scenario was written for holds while its path is the loaded one.
  connect(doc_, &ScenarioDocument::documentReset, this, [this]() {
    namedPath_ = doc_->scenario().path;
    updateTitle();
  });
  // Errors also show above the plots, wrapped, where the status line would cut
  // them off; the next message clears them.
  connect(status_, &RunStatus::messageChanged, this,
          [this](const QString& text, bool error) { views_->setBanner(error ? text : QString(), true); });
  connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  connect(runner_, &SimRunner::resultReady, this, &MainWindow::onResult);
  connect(runner_, &SimRunner::runFailed, this, &MainWindow::onFailure);
  connect(runner_, &SimRunner::progress, this, [this](double f) {
    if (!progressDelay_.isActive()) status_->showProgress(f);
  });
  connect(runner_, &SimRunner::busyChanged, this, [this](bool busy) {
    if (busy) {
      progressDelay_.start();
    } else {
      progressDelay_.stop();
      status_->hideProgress();
    }
  });
  progressDelay_.setSingleShot(true);
  progressDelay_.setInterval(kProgressDelayMs);
  connect(&progressDelay_, &QTimer::timeout, this, [this]() {
    if (runner_->busy()) status_->showProgress(0.0);
  });
  connect(status_, &RunStatus::cancelClicked, runner_, &SimRunner::cancel);
  connect(draw_, &DrawModel::pointsChanged, this,
          [this]() { views_->xy()->setDrawing(draw_->points(), draw_->selected()); });
  connect(pathPanel_, &PathPanel::status, status_, &RunStatus::showError);
  connect(controlPanel_, &ControlPanel::trainRequested, this, &MainWindow::train);

  resize(1480, 920);
  defaultLayout_ = saveState();
  if (opt_.persist) {
    restoreGeometry(store_.geometry());
    restoreState(store_.state());
    views_->setView(store_.value("view/current", "xy"));
    views_->setMagnification(store_.value("view/magnification", "1").toDouble());
  }
  status_->showMessage("Open a scenario (File > Open), pick a preset, or drop a file here.");
  updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
  pathPanel_ = new PathPanel(doc_, draw_, drawTool_);
  machinePanel_ = new MachinePanel(doc_);
  controlPanel_ = new ControlPanel(doc_);
  resultsPanel_ = new ResultsPanel();
  cuttingPanel_ = new CuttingPanel(doc_);
  tuningDock_ = new TuningDock(doc_);  // follows the document itself
  docks_[0] = makeDock(this, "Path", "dock-path", pathPanel_);
  docks_[1] = makeDock(this, "Machine", "dock-machine", machinePanel_);
  docks_[2] = makeDock(this, "Control", "dock-control", controlPanel_);
  docks_[3] = makeDock(this, "Results", "dock-results", resultsPanel_);
  docks_[4] = makeDock(this, "Cutting", "dock-cutting", cuttingPanel_);
  docks_[5] = makeDock(this, "Tuning", "dock-tuning", tuningDock_);
  // Each dock's "?" opens the user guide at its section (widgets/help).
  for (QDockWidget* d : docks_) {
    const QString name = d->objectName().mid(5);  // "dock-path" -> "path"
    help::addDockHelpButton(d, help::dockSection(name), [this](const QString& s) { help::openUserGuide(this, s); });
  }
  addDockWidget(Qt::LeftDockWidgetArea, docks_[0]);
  tabifyDockWidget(docks_[0], docks_[1]);
  tabifyDockWidget(docks_[1], docks_[2]);
  tabifyDockWidget(docks_[2], docks_[4]);
  addDockWidget(Qt::RightDockWidgetArea, docks_[3]);
  // Tuning shares the right-hand side with Results (a tab), so 1024 px stay uncrowded.
  tabifyDockWidget(docks_[3], docks_[5]);
  docks_[3]->raise();
  docks_[0]->raise();
  sizeDocks();
}

namespace {

// The width a dock takes of a window `w` px wide (View > Reset layout): the Path
// group about a quarter, Results about a fifth, so a 1024 px window keeps room
// for the plots and a 1600 px one gives the forms theirs. A dock is never
// narrower than its form (DockScroll), whatever its share.
int dockShare(int w, bool results) {
  w = std::max(w, 800);
  return results ? std::clamp(w * 22 / 100, 230, 400) : std::clamp(w * 26 / 100, 260, 430);
}

}  // namespace

void MainWindow::sizeDocks() {
  const int left = std::max(dockShare(width(), false), groupMinimum(docks_[0]));
  const int right = std::max(dockShare(width(), true), groupMinimum(docks_[3]));
  resizeDocks({docks_[0], docks_[3]}, {left, right}, Qt::Horizontal);
  // A dock behind a tab keeps the size it had when it was last on top until it is
  // raised; Tuning, behind Results, takes the group's width at once.
  if (docks_[5]->x() < 0) docks_[5]->resize(right, docks_[5]->height());
  laidOutWidth_[0] = left;
  laidOutWidth_[1] = right;
}

QDockWidget* MainWindow::shownOfGroup(QDockWidget* d) const {
  // Tabbed docks that are not on top sit off-screen (negative coordinates).
  if (d->x() >= 0) return d;
  for (QDockWidget* o : tabifiedDockWidgets(d))
    if (o->x() >= 0 && o->isVisible()) return o;
  return d;
}

int MainWindow::groupMinimum(QDockWidget* d) const {
  int m = d->minimumSizeHint().width();
  for (QDockWidget* o : tabifiedDockWidgets(d)) m = std::max(m, o->minimumSizeHint().width());
  return m;
}

void MainWindow::followDockShares(int oldWidth) {
  // A dock still at the width the layout gave it (its share of the old window,
  // or its group's minimum) keeps its share of the new one: back at 1600 px
  // after a detour to 1024 px the docks are not left narrow, and at 1024 px the
  // plots get their room back. A dock the user sized differently (a separator
  // dragged) keeps that size.
  QList<QDockWidget*> docks;
  QList<int> widths;
  for (int k = 0; k < 2; ++k) {
    QDockWidget* d = docks_[k == 0 ? 0 : 3];
    if (d->isFloating() || d->isHidden()) continue;
    QDockWidget* shown = shownOfGroup(d);
    const int least = groupMinimum(shown);
    const int was = std::max(dockShare(oldWidth, k == 1), least);
    if (std::abs(std::max(laidOutWidth_[k], least) - was) > 8) continue;
    const int now = std::max(dockShare(width(), k == 1), least);
    docks << shown;
    widths << now;
    laidOutWidth_[k] = now;
  }
  if (!docks.isEmpty()) resizeDocks(docks, widths, Qt::Horizontal);
}

bool MainWindow::eventFilter(QObject* o, QEvent* e) {
  // The end of a separator drag (QMainWindow handles those itself): the docks
  // are where the user wants them.
  if (o == this && e->type() == QEvent::MouseButtonRelease)
    QTimer::singleShot(0, this, [this]() {
      laidOutWidth_[0] = shownOfGroup(docks_[0])->width();
      laidOutWidth_[1] = docks_[3]->width();
    });
  return QMainWindow::eventFilter(o, e);
}

void MainWindow::resizeEvent(QResizeEvent* e) {
  QMainWindow::resizeEvent(e);
  const int oldWidth = e->oldSize().width();
  if (oldWidth <= 0 || oldWidth == width()) return;
  // Sized before it is shown (start-up, --size): the docks take their share.
  if (!isVisible()) sizeDocks();
  else followDockShares(oldWidth);
}

void MainWindow::resetLayout() {
  for (QDockWidget* d : docks_) {
    d->setFloating(false);
    d->show();
  }
  restoreState(defaultLayout_);
  docks_[0]->raise();
  sizeDocks();
}

void MainWindow::addLayoutActions() {
  // Into the View menu made by buildMenus().
  for (QAction* a : menuBar()->actions()) {
    if (!a->menu() || a->text() != "&View") continue;
    a->menu()->addSeparator();
    a->menu()->addAction("Reset &layout", this, &MainWindow::resetLayout)
        ->setToolTip("Put the docks back where they start, sized for the window");
  }
}

QString MainWindow::titleOf(const Scenario& s) const { return scenarioTitle(s, namedPath_); }

void MainWindow::train(int passes) {
  views_->setView("learning");
  const bool same = doc_->scenario().iterations() == passes;
  doc_->setNumber(Target{Block::Simulation, 0}, "iterations", passes);
  // Pressing Train again trains a fresh net again (the document did not change,
  // so nothing else would run it).
  if (same) runner_->submit(doc_->scenario(), doc_->pathHint());
  // Training is long work by definition: the progress bar and Cancel show at once.
  progressDelay_.stop();
  status_->showProgress(0.0);
  status_->showMessage(QString("Training: %1 passes").arg(passes));
}

bool MainWindow::raiseDock(const QString& name) {
  const QStringList names = {"path", "machine", "control", "results", "cutting", "tuning"};
  const int i = names.indexOf(name.toLower());
  if (i < 0) return false;
  docks_[i]->show();
  docks_[i]->raise();
  return true;
}

void MainWindow::onDocumentChanged() {
  updateTitle();
  pathPanel_->sync();
  machinePanel_->sync();
  controlPanel_->sync();
  cuttingPanel_->sync();
  runner_->submit(doc_->scenario(), doc_->pathHint());
}

void MainWindow::onResult(const RunOutputPtr& out) {
  capture_->setSimulated(out);
  if (capture_->shown()) {
    // The capture stays on the plots; the run is its overlay (main_window_capture.cpp).
    emit resultShown(out->id);
    if (out->id == runner_->lastSubmitted()) emit runEnded(out->id, true);
    return;
  }
  views_->setResult(out);
  resultsPanel_->setResult(out, titleOf(out->scenario));
  const double peak = out->result.metrics.contour.peak;
  status_->setFigures(QString("%1 samples · %2 ms · peak ε %3 µm")
                          .arg(out->result.metrics.samples)
                          .arg(formatReadout(out->simulateMs, 3), formatReadout(peak * 1000)));
  if (!out->warnings.empty())
    status_->showMessage(QString::fromStdString(out->warnings.front()) +
                         (out->warnings.size() > 1 ? QString(" (+%1 more)").arg(out->warnings.size() - 1) : QString()));
  else if (out->id == runner_->lastSubmitted())
    status_->showMessage("Ready");
  emit resultShown(out->id);
  if (out->id == runner_->lastSubmitted()) emit runEnded(out->id, true);
}

void MainWindow::onFailure(const RunFailure& f) {
  // The plots keep the last good result; the edit that failed stays in the
  // document (and can be undone), nothing is lost.
  QString msg = QString::fromStdString(f.message);
  if (f.kind == RunFailure::Kind::Unstable) msg += " -- the plots show the last stable run";
  // The plots and Results keep the last good run: say so on them, until a run of
  // the document succeeds again.
  if (f.kind != RunFailure::Kind::Cancelled && runner_->latest() && !capture_->shown()) {
    const QString why = f.kind == RunFailure::Kind::Unstable
                            ? "Stale: the last run was unstable; this is the last stable run"
                            : "Stale: the edited scenario cannot run; this is the last run that did";
    views_->setStale(why);
    resultsPanel_->setStale(why);
  }
  if (f.kind == RunFailure::Kind::Cancelled) status_->showMessage("Cancelled: the plots show the last finished run");
  else status_->showError(msg);
  emit runEnded(f.id, false);
}

void MainWindow::updateTitle() {
  const QString name = titleOf(doc_->scenario());
  const QString file = doc_->fileName();
  QString t = "ContourLab";
  if (!name.isEmpty()) t = name + " — " + t;
  if (const ShownCapturePtr c = capture_ ? capture_->shown() : nullptr)
    t = QString("capture %1 (%2 samples, %3 s) vs %4")
            .arg(c->name())
            .arg(c->samples())
            .arg(formatReadout(c->durationS(), 4), t);
  if (!file.isEmpty()) t += " [" + file + "]";
  if (doc_->isModified()) t = "* " + t;
  setWindowTitle(t);
}

void MainWindow::closeEvent(QCloseEvent* e) {
  store_.saveLayout(saveGeometry(), saveState());
  store_.setValue("view/current", views_->viewName());
  store_.setValue("view/magnification", QString::number(views_->magnification()));
  SessionStore::LastScenario last;
  last.file = doc_->fileName();
  last.baseDir = QString::fromStdString(doc_->scenario().baseDir);
  if (doc_->isModified() || last.file.isEmpty())
    last.text = QString::fromStdString(io::writeScenario(doc_->scenario()));
  store_.saveLast(last);
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (!e->mimeData()->hasUrls()) return;
  for (const QUrl& u : e->mimeData()->urls()) {
    const QString f = u.toLocalFile();
    if (f.endsWith(".json", Qt::CaseInsensitive) || !pathTypeForFile(f).isEmpty() ||
        opensAsCapture(captureKind(f))) {
      e->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* e) {
  for (const QUrl& u : e->mimeData()->urls()) {
    const QString f = u.toLocalFile();
    if (f.isEmpty()) continue;
    openAnyFile(f);
    e->acceptProposedAction();
    return;
  }
}

}  // namespace cl::gui
