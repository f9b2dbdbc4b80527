// Tools > Compare…: pick estimators and contour controllers (checkbox lists built
// from the model tables), run the matrix on the current scenario on a worker
// thread (progress bar, Cancel), and read the metrics table; export it as CSV or
// Markdown (the CLI study's files) or as a PDF report.
#pragma once

#include <QDialog>
#include <QStringList>
#include <QThread>
#include <QTimer>

#include <memory>

#include "compare/compare_study.h"

class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace cl::gui {

class CompareDialog : public QDialog {
  Q_OBJECT
 public:
  CompareDialog(Scenario base, std::shared_ptr<const geo::Curve> path, QWidget* parent = nullptr);
  ~CompareDialog() override;

  // The scenario compared (the window's current one); clears the table.
  void setBase(Scenario base, std::shared_ptr<const geo::Curve> path);
  // Checks exactly these names ("none" included) in the two lists.
  void setSelection(const QStringList& estimators, const QStringList& controllers);
  QStringList checkedEstimators() const;
  QStringList checkedControllers() const;
  // What the checked boxes will run (issue 17.12: the button's count is this).
  ComparePlan plan() const;
  QPushButton* runButton() const { return run_; }
  QProgressBar* progressBar() const { return progress_; }

  void run();
  void cancel();
  bool busy() const { return thread_ != nullptr; }
  // The last finished comparison (null before the first, or after a failure).
  const CompareResult* result() const { return result_.get(); }
  QTableWidget* table() const { return table_; }
  QLabel* statusLabel() const { return status_; }

  // .csv or .md (the CLI study's study.csv / study.md); .pdf writes the report.
  bool exportTo(const QString& file, QString* error = nullptr);

 signals:
  void finished(bool ok);

 private:
  struct Job;
  void poll();
  void onThreadDone();
  void showResult();
  void updateButtons();
  void describePlan();
  void exportDialog(bool pdf);

  Scenario base_;
  std::shared_ptr<const geo::Curve> path_;
  int pathDim_ = 2;
  QLabel* title_ = nullptr;
  QListWidget* estimators_ = nullptr;
  QListWidget* controllers_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* exportTable_ = nullptr;
  QPushButton* exportPdf_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* status_ = nullptr;
  QTimer poll_;
  QThread* thread_ = nullptr;
  std::shared_ptr<Job> job_;
  std::unique_ptr<CompareResult> result_;
};

}  // namespace cl::gui
