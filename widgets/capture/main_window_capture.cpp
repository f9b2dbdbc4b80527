// MainWindow: captures (issue 12 item 5). File > Open capture… and drops open a
// recording off the GUI thread; while one is shown every plot, the Results dock,
// the report and the exports show its analysis, and the loaded scenario's
// simulated run is laid over it (View > Simulated overlay). Tools > Identify…
// fits the axes and applies them to the Machine dock as one undo step.
#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>

#include "capture/capture_session.h"
#include "capture/identify_dialog.h"
#include "document/scenario_document.h"
#include "io/scenario_io.h"
#include "panels/results_panel.h"
#include "runner/sim_runner.h"
#include "util/number_format.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/run_status.h"

namespace cl::gui {

namespace {

QString captureSummary(const ShownCapture& c) {
  return QString("capture %1 (%2 samples, %3 s)")
      .arg(c.name())
      .arg(c.samples())
      .arg(formatReadout(c.durationS(), 4));
}

}  // namespace

void MainWindow::buildCaptureActions(QMenu* file, QMenu* view, QMenu* tools) {
  capture_ = new CaptureSession(this);
  QAction* openCap = new QAction("Open &capture…", this);
  openCap->setShortcut(QKeySequence("Ctrl+Shift+O"));
  openCap->setToolTip("Open a machine recording (capture JSON, trace.csv, a CSV with t, xr, yr, x, y columns, a "
                      "halscope log) and show it like a run");
  connect(openCap, &QAction::triggered, this, &MainWindow::actOpenCapture);
  QAction* closeCap = new QAction("C&lose capture", this);
  closeCap->setEnabled(false);
  connect(closeCap, &QAction::triggered, this, &MainWindow::closeCapture);
  // Right after File > Open….
  QAction* before = nullptr;
  const auto acts = file->actions();
  for (int i = 0; i + 1 < acts.size(); ++i)
    if (acts[i]->text() == "&Open…") before = acts[i + 1];
  file->insertAction(before, openCap);
  file->insertAction(before, closeCap);

  QAction* overlay = view->addAction("Simulated &overlay on the capture");
  overlay->setCheckable(true);
  overlay->setChecked(true);
  overlay->setToolTip("Lay the loaded scenario's simulated run (dashed) and the residual over the shown capture");
  connect(overlay, &QAction::toggled, capture_, &CaptureSession::setOverlayVisible);

  tools->addSeparator();
  QAction* ident = tools->addAction("&Identify axes from the capture…", QKeySequence("Ctrl+Shift+I"), this,
                                    [this]() { showIdentify(); });
  ident->setEnabled(false);

  connect(capture_, &CaptureSession::stage, this, [this](const QString& f, const QString& what) {
    status_->showMessage(QString("Capture %1: %2 …").arg(QFileInfo(f).fileName(), what));
    status_->showProgress(what == "reading" ? 0.1 : what == "analysing" ? 0.5 : 0.9);
  });
  connect(capture_, &CaptureSession::opened, this, [this, closeCap, ident]() {
    status_->hideProgress();
    closeCap->setEnabled(true);
    ident->setEnabled(true);
    showCaptureResult();
    if (identify_) identify_->setCapture(capture_->shown()->capture);
  });
  connect(capture_, &CaptureSession::failed, this, [this](const QString& msg) {
    status_->hideProgress();
    status_->showError(msg);
    emit captureFailed(msg);
  });
  connect(capture_, &CaptureSession::closed, this, [this, closeCap, ident]() {
    closeCap->setEnabled(false);
    ident->setEnabled(false);
    if (identify_) identify_->setCapture(nullptr);
  });
  connect(capture_, &CaptureSession::overlayChanged, this, [this](const OverlayPtr& ov) {
    if (!capture_->shown()) return;
    views_->setOverlay(ov);
    if (ov)
      status_->setFigures(QString("%1 · residual rms %2 µm, peak %3 µm vs the simulated run")
                              .arg(captureSummary(*capture_->shown()), formatReadout(ov->residualRms * 1000),
                                   formatReadout(ov->residualPeak * 1000)));
  });
}

bool MainWindow::openCapture(const QString& file, QString* error) {
  const CaptureKind k = captureKind(file);
  if (k == CaptureKind::NeedsDescription) {
    const QString msg = needsDescriptionText(file);
    status_->showError(msg);
    if (error) *error = msg;
    emit captureFailed(msg);
    return false;
  }
  capture_->open(file);
  return true;
}

void MainWindow::closeCapture() {
  if (!capture_->shown()) return;
  capture_->close();
  views_->setOverlay(nullptr);
  const RunOutputPtr out = runner_->latest();
  views_->setResult(out);
  if (out) resultsPanel_->setResult(out, titleOf(out->scenario));
  status_->setFigures(QString());
  status_->showMessage("Capture closed: the plots show the simulated run");
  updateTitle();
}

RunOutputPtr MainWindow::shownResult() const {
  if (capture_ && capture_->shown()) return capture_->shown()->output;
  return runner_->latest();
}

void MainWindow::showCaptureResult() {
  const ShownCapturePtr c = capture_->shown();
  views_->setResult(c->output);
  views_->setOverlay(capture_->overlay());
  resultsPanel_->setResult(c->output, "capture: " + c->name());
  const double peak = c->output->result.metrics.contour.peak;
  status_->setFigures(QString("%1 · peak ε %2 µm").arg(captureSummary(*c), formatReadout(peak * 1000)));
  const auto& w = c->output->warnings;
  if (!w.empty())
    status_->showMessage(QString::fromStdString(w.front()) +
                         (w.size() > 1 ? QString(" (+%1 more)").arg(w.size() - 1) : QString()));
  else
    status_->showMessage(QString("Opened %1: read in %2 ms, analysed in %3 ms%4")
                             .arg(captureSummary(*c))
                             .arg(c->readMs, 0, 'f', 0)
                             .arg(c->analyseMs, 0, 'f', 0)
                             .arg(c->synthesized ? " (columns by their conventional names)" : ""));
  updateTitle();
  emit captureShown(c->name());
}

void MainWindow::actOpenCapture() {
  const QString f = QFileDialog::getOpenFileName(
      this, "Open capture", QFileInfo(doc_->fileName()).absolutePath(),
      "Captures (*.json *.csv *.tsv *.txt *.dat);;Capture descriptions (*.json);;Recordings (*.csv *.tsv *.txt "
      "*.dat);;All files (*)");
  if (f.isEmpty()) return;
  if (f.endsWith(".json", Qt::CaseInsensitive) && captureKind(f) != CaptureKind::Description) {
    status_->showError("error: " + f + ": not a capture file (a capture JSON has a \"capture\" object; "
                       "docs/captures.md); scenarios open with File > Open");
    return;
  }
  openCapture(f);
}

IdentifyDialog* MainWindow::showIdentify() {
  const ShownCapturePtr c = capture_->shown();
  if (!identify_) {
    identify_ = new IdentifyDialog(c ? c->capture : nullptr, doc_, this);
    connect(identify_, &IdentifyDialog::applied, this, [this](int n) {
      status_->showMessage(QString("Identified plants applied to %1 axes (Edit > Undo takes them back)").arg(n));
    });
    connect(identify_, &IdentifyDialog::scenarioRequested, this, [this](const QString& json, const QString& base) {
      if (!maybeSave("opening the identified scenario")) return;
      try {
        doc_->load(io::readScenarioText(json.toStdString(), base.toStdString()), QString());
        status_->showMessage("Opened the identified scenario: its run is the capture's overlay");
      } catch (const std::exception& e) {
        status_->showError("could not open the identified scenario: " + QString::fromUtf8(e.what()));
      }
    });
  } else if (!identify_->busy()) {
    identify_->setCapture(c ? c->capture : nullptr);
  }
  identify_->show();
  identify_->raise();
  return identify_;
}

}  // namespace cl::gui
