// MainWindow: the PDF report of the shown result, and the comparison dialog.
#include <QFileDialog>
#include <QFileInfo>

#include "compare/compare_dialog.h"
#include "document/scenario_document.h"
#include "export/report_pdf.h"
#include "runner/sim_runner.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/run_status.h"

namespace cl::gui {

bool MainWindow::exportReport(const QString& file, QString* error) {
  const RunOutputPtr out = shownResult();
  if (!out) {
    if (error) *error = "no result to report yet";
    return false;
  }
  const QString title = out != runner_->latest() ? "capture: " + QString::fromStdString(out->scenario.name)
                                                 : titleOf(out->scenario);
  return writeReportPdf(runReport(*out, views_->reportPlots(), title), file, error);
}

void MainWindow::actExportReport() {
  if (!shownResult()) return status_->showError("no result to report yet");
  const QString f = QFileDialog::getSaveFileName(this, "Export report", suggestedName("pdf"), "PDF (*.pdf)");
  if (f.isEmpty()) return;
  const QString file = f.endsWith(".pdf", Qt::CaseInsensitive) ? f : f + ".pdf";
  lastExportDir_ = QFileInfo(file).absolutePath();
  QString err;
  if (exportReport(file, &err)) status_->showMessage("Exported the report " + file);
  else status_->showError(err);
}

CompareDialog* MainWindow::showCompare() {
  // The scenario of the shown result (it ran, so its path is built), else the
  // document's, whose path the comparison builds.
  const RunOutputPtr out = runner_->latest();
  Scenario base = out ? out->scenario : doc_->scenario();
  base.name = titleOf(base).toStdString();  // names the path it has now
  std::shared_ptr<const geo::Curve> path = out ? out->path : nullptr;
  if (!compare_) compare_ = new CompareDialog(std::move(base), std::move(path), this);
  else if (!compare_->busy()) compare_->setBase(std::move(base), std::move(path));
  compare_->show();
  compare_->raise();
  compare_->activateWindow();
  return compare_;
}

}  // namespace cl::gui
