#include "compare/compare_dialog.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <atomic>
#include <mutex>

#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "export/result_export.h"
#include "util/error.h"
#include "util/help_text.h"
#include "util/number_format.h"

namespace cl::gui {

// What the worker thread and the dialog share; the thread only writes `out` and
// `error` before it ends, and the dialog reads them after QThread::finished.
struct CompareDialog::Job {
  CompareRequest request;
  std::atomic<bool> cancel{false};
  std::atomic<std::size_t> done{0}, total{0};
  std::unique_ptr<CompareResult> out;
  std::string error;
  bool cancelled = false;
};

namespace {

QListWidget* modelList(const std::vector<const ModelDesc*>& table, QWidget* parent) {
  auto* list = new QListWidget(parent);
  auto add = [list](const QString& name, const QString& label, const QString& doc) {
    auto* item = new QListWidgetItem(label, list);
    item->setData(Qt::UserRole, name);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Unchecked);
    item->setToolTip(doc);
  };
  add("none", "none", "No estimator / no contour controller (the axis loops alone).");
  for (const ModelDesc* d : table)
    if (d->type != "none")  // some tables list "none" themselves
      add(QString::fromStdString(d->type), QString::fromStdString(d->label.empty() ? d->type : d->label),
        "<p>" + helpHtml(d->doc) + "</p>");
  list->setMinimumHeight(150);
  return list;
}

QStringList checked(const QListWidget* list) {
  QStringList out;
  for (int i = 0; i < list->count(); ++i)
    if (list->item(i)->checkState() == Qt::Checked) out << list->item(i)->data(Qt::UserRole).toString();
  return out;
}

void check(QListWidget* list, const QStringList& names) {
  for (int i = 0; i < list->count(); ++i)
    list->item(i)->setCheckState(names.contains(list->item(i)->data(Qt::UserRole).toString()) ? Qt::Checked
                                                                                               : Qt::Unchecked);
}

std::vector<std::string> toStd(const QStringList& l) {
  std::vector<std::string> v;
  for (const QString& s : l) v.push_back(s.toStdString());
  return v;
}

}  // namespace

CompareDialog::CompareDialog(Scenario base, std::shared_ptr<const geo::Curve> path, QWidget* parent)
    : QDialog(parent) {
  useNumericLocale(this);
  setWindowTitle("Compare estimators and contour controllers");
  auto* lay = new QVBoxLayout(this);
  title_ = new QLabel(this);
  title_->setWordWrap(true);
  lay->addWidget(title_);

  auto* lists = new QHBoxLayout;
  auto* eBox = new QGroupBox("Estimators (the model in the loop)", this);
  auto* cBox = new QGroupBox("Contour controllers", this);
  estimators_ = modelList(estimatorDescs(), eBox);
  controllers_ = modelList(contourControllerDescs(), cBox);
  (new QVBoxLayout(eBox))->addWidget(estimators_);
  (new QVBoxLayout(cBox))->addWidget(controllers_);
  lists->addWidget(eBox);
  lists->addWidget(cBox);
  lay->addLayout(lists);

  auto* runRow = new QHBoxLayout;
  run_ = new QPushButton("&Run comparison", this);
  cancel_ = new QPushButton("Cancel", this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat("Not started");
  runRow->addWidget(run_);
  runRow->addWidget(cancel_);
  runRow->addWidget(progress_, 1);
  lay->addLayout(runRow);

  // Its real column names from the start, not 1 ... 6 while it is empty.
  table_ = new QTableWidget(0, static_cast<int>(compareHeader().size()), this);
  table_->setHorizontalHeaderLabels(compareHeader());
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setAlternatingRowColors(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->setMinimumHeight(180);
  lay->addWidget(table_, 1);

  status_ = new QLabel(this);
  status_->setWordWrap(true);
  lay->addWidget(status_);

  auto* bottom = new QHBoxLayout;
  exportTable_ = new QPushButton("Export &table (CSV / Markdown)…", this);
  exportPdf_ = new QPushButton("Export &report (PDF)…", this);
  auto* close = new QPushButton("Close", this);
  bottom->addWidget(exportTable_);
  bottom->addWidget(exportPdf_);
  bottom->addStretch(1);
  bottom->addWidget(close);
  lay->addLayout(bottom);

  connect(run_, &QPushButton::clicked, this, &CompareDialog::run);
  connect(cancel_, &QPushButton::clicked, this, &CompareDialog::cancel);
  connect(exportTable_, &QPushButton::clicked, this, [this]() { exportDialog(false); });
  connect(exportPdf_, &QPushButton::clicked, this, [this]() { exportDialog(true); });
  connect(close, &QPushButton::clicked, this, &QDialog::reject);
  // A new selection is a new question: the old table no longer answers it.
  auto selectionChanged = [this]() {
    if (result_) {
      result_.reset();
      table_->setRowCount(0);
    }
    updateButtons();
    describePlan();
  };
  connect(estimators_, &QListWidget::itemChanged, this, selectionChanged);
  connect(controllers_, &QListWidget::itemChanged, this, selectionChanged);
  poll_.setInterval(50);
  connect(&poll_, &QTimer::timeout, this, &CompareDialog::poll);
  resize(760, 620);
  setBase(std::move(base), std::move(path));
}

CompareDialog::~CompareDialog() {
  if (thread_) {
    job_->cancel.store(true);
    thread_->wait();
  }
}

void CompareDialog::setBase(Scenario base, std::shared_ptr<const geo::Curve> path) {
  base_ = std::move(base);
  path_ = std::move(path);
  // The path's dimension decides which estimators can run; without a built path
  // the scenario's axis count says it (a 3-D path needs the Z axis).
  pathDim_ = path_ ? path_->dim() : (base_.naxes() == 3 ? 3 : 2);
  title_->setText("<b>Scenario:</b> " + QString::fromStdString(base_.name).toHtmlEscaped() +
                  "<br>Each checked estimator runs in the loop of each checked contour controller.");
  if (checkedEstimators().isEmpty() && checkedControllers().isEmpty())
    setSelection({QString::fromStdString(base_.estimator)}, {QString::fromStdString(base_.contourController.type)});
  result_.reset();
  table_->setRowCount(0);
  updateButtons();
  describePlan();
}

void CompareDialog::setSelection(const QStringList& estimators, const QStringList& controllers) {
  check(estimators_, estimators);
  check(controllers_, controllers);
  updateButtons();
  describePlan();
}

QStringList CompareDialog::checkedEstimators() const { return checked(estimators_); }
QStringList CompareDialog::checkedControllers() const { return checked(controllers_); }

ComparePlan CompareDialog::plan() const {
  return planCompare(toStd(checkedEstimators()), toStd(checkedControllers()), pathDim_);
}

void CompareDialog::describePlan() {
  // Before a run: what the checked boxes will run and what they leave out.
  if (busy()) return;
  const ComparePlan p = plan();
  const int n = static_cast<int>(p.runs.size());
  progress_->setRange(0, std::max(n, 1));
  progress_->setValue(0);
  progress_->setFormat(n > 0 ? QString("Not started: %1 run%2").arg(n).arg(n == 1 ? "" : "s")
                             : QString("Nothing to run"));
  QString text = n > 0 ? QString("%1 run%2 will run.").arg(n).arg(n == 1 ? "" : "s")
                       : QString("Check at least one estimator and one contour controller.");
  for (const std::string& s : p.skipped) text += "<br>Not run: " + QString::fromStdString(s).toHtmlEscaped() + ".";
  status_->setText(text);
}

void CompareDialog::updateButtons() {
  const int n = static_cast<int>(plan().runs.size());
  run_->setEnabled(!busy() && n > 0);
  run_->setText(n > 0 ? QString("&Run %1 run%2").arg(n).arg(n == 1 ? "" : "s") : QString("&Run comparison"));
  cancel_->setEnabled(busy());
  exportTable_->setEnabled(!busy() && result_ != nullptr);
  exportPdf_->setEnabled(!busy() && result_ != nullptr);
  estimators_->setEnabled(!busy());
  controllers_->setEnabled(!busy());
}

void CompareDialog::run() {
  if (busy() || checkedEstimators().isEmpty() || checkedControllers().isEmpty()) return;
  job_ = std::make_shared<Job>();
  job_->request = {base_, path_, toStd(checkedEstimators()), toStd(checkedControllers())};
  std::shared_ptr<Job> job = job_;
  thread_ = QThread::create([job]() {
    try {
      auto out = std::make_unique<CompareResult>();
      out->spec = buildCompareStudy(job->request, &out->skipped);
      job->total.store(out->spec.cases.size());
      study::RunOptions opt;
      opt.cancel = &job->cancel;
      opt.progress = [job](std::size_t done, std::size_t) { job->done.store(done); };
      out->results = study::runStudy(out->spec, opt);
      job->out = std::move(out);
    } catch (const Cancelled&) {
      job->cancelled = true;
    } catch (const InputError& e) {
      job->error = e.formatted();
    } catch (const std::exception& e) {
      job->error = e.what();
    }
  });
  connect(thread_, &QThread::finished, this, &CompareDialog::onThreadDone);
  const int n = static_cast<int>(plan().runs.size());
  progress_->setRange(0, std::max(n, 1));
  progress_->setValue(0);
  progress_->setFormat("%v of %m runs");
  status_->setText("Running…");
  thread_->start();
  poll_.start();
  updateButtons();
}

void CompareDialog::cancel() {
  if (job_) job_->cancel.store(true);
  status_->setText("Cancelling…");
}

void CompareDialog::poll() {
  if (!job_) return;
  const int total = static_cast<int>(job_->total.load());
  if (total > 0) {
    progress_->setRange(0, total);
    progress_->setValue(static_cast<int>(job_->done.load()));
  }
}

void CompareDialog::onThreadDone() {
  poll_.stop();
  poll();
  thread_->deleteLater();
  thread_ = nullptr;
  const bool ok = job_->out != nullptr;
  if (ok) {
    result_ = std::move(job_->out);
    showResult();
    progress_->setFormat(QString("%1 of %1 runs done").arg(result_->results.size()));
  } else {
    progress_->setFormat("Stopped: %v of %m runs");
    status_->setText(job_->cancelled ? QString("Cancelled; the previous table (if any) is kept.")
                                     : "<span style='color:#b00020'>" +
                                           QString::fromStdString(job_->error).toHtmlEscaped() + "</span>");
  }
  job_.reset();
  updateButtons();
  emit finished(ok);
}

void CompareDialog::showResult() {
  const ReportTable t = compareTable(*result_);
  table_->clear();
  table_->setColumnCount(static_cast<int>(t.header.size()));
  table_->setHorizontalHeaderLabels(t.header);
  table_->setRowCount(static_cast<int>(t.rows.size()));
  for (int r = 0; r < table_->rowCount(); ++r)
    for (int c = 0; c < table_->columnCount(); ++c) {
      auto* item = new QTableWidgetItem(t.rows[static_cast<std::size_t>(r)][c]);
      if (c >= t.labelColumns) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  int unstable = 0;
  for (const auto& r : result_->results) unstable += r.unstable ? 1 : 0;
  const std::size_t n = result_->results.size();
  QString text = QString("%1 run%2").arg(n).arg(n == 1 ? "" : "s");
  if (unstable) text += QString(", %1 diverged (marked unstable)").arg(unstable);
  text += ".";
  for (const std::string& s : result_->skipped) text += "<br>Not run: " + QString::fromStdString(s).toHtmlEscaped() + ".";
  status_->setText(text);
}

bool CompareDialog::exportTo(const QString& file, QString* error) {
  if (!result_) {
    if (error) *error = "no comparison to export yet";
    return false;
  }
  const QString ext = QFileInfo(file).suffix().toLower();
  if (ext == "pdf") return writeReportPdf(compareReport(*result_), file, error);
  // The table as shown: the same names and units (µm) as on screen.
  if (ext == "md" || ext == "markdown") return writeTextFile(file, compareMarkdown(*result_), error);
  return writeTextFile(file, compareCsv(*result_), error);
}

void CompareDialog::exportDialog(bool pdf) {
  const QString f = pdf ? QFileDialog::getSaveFileName(this, "Export comparison report", "comparison.pdf", "PDF (*.pdf)")
                        : QFileDialog::getSaveFileName(this, "Export comparison table", "comparison.csv",
                                                       "CSV (*.csv);;Markdown (*.md)");
  if (f.isEmpty()) return;
  QString err;
  if (exportTo(f, &err)) status_->setText("Exported " + f.toHtmlEscaped());
  else status_->setText("<span style='color:#b00020'>" + err.toHtmlEscaped() + "</span>");
}

}  // namespace cl::gui
