// MainWindow: the PDF report of the shown result.
#include <QFileDialog>
#include <QFileInfo>

#include "export/report_pdf.h"
#include "runner/sim_runner.h"
#include "window/central_views.h"
#include "window/main_window.h"
#include "window/run_status.h"

namespace cl::gui {

bool MainWindow::exportReport(const QString& file, QString* error) {
  const RunOutputPtr out = runner_->latest();
  if (!out) {
    if (error) *error = "no result to report yet";
    return false;
  }
  return writeReportPdf(runReport(*out, *views_), file, error);
}

void MainWindow::actExportReport() {
  if (!runner_->latest()) return status_->showError("no result to report yet");
  const QString f = QFileDialog::getSaveFileName(this, "Export report", suggestedName("pdf"), "PDF (*.pdf)");
  if (f.isEmpty()) return;
  const QString file = f.endsWith(".pdf", Qt::CaseInsensitive) ? f : f + ".pdf";
  lastExportDir_ = QFileInfo(file).absolutePath();
  QString err;
  if (exportReport(file, &err)) status_->showMessage("Exported the report " + file);
  else status_->showError(err);
}

}  // namespace cl::gui
