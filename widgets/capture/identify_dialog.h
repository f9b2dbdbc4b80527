// Tools > Identify…: fits each axis's plant to the shown capture (core/capture/
// identify.h, as `contourlab-cli identify` does) on a worker thread with progress
// and Cancel, shows the parameters with their standard errors, the NRMSE and the
// core's plain verdict on a poor fit, and applies the fitted plants to the
// scenario's Machine dock as one undo step.
#pragma once

#include <QDialog>
#include <QString>

#include <atomic>
#include <memory>

#include "capture/capture_file.h"
#include "capture/identify.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QThread;

namespace cl::gui {

class ScenarioDocument;

// Writes the fitted plants into the document's axes of the same names, as ONE
// undo step; returns how many axes were written (0: nothing changed, no step).
int applyIdentification(ScenarioDocument* doc, const capture::Identification& id, const QString& family);

class IdentifyDialog : public QDialog {
  Q_OBJECT
 public:
  IdentifyDialog(std::shared_ptr<const capture::LoadedCapture> capture, ScenarioDocument* doc,
                 QWidget* parent = nullptr);
  ~IdentifyDialog() override;  // cancels and waits for a running fit

  void setCapture(std::shared_ptr<const capture::LoadedCapture> capture);
  // Starts the fit with the chosen family (the Identify button).
  void start();
  void cancel();
  bool busy() const { return thread_ != nullptr; }
  // The last finished identification (null: none, or it failed / was cancelled).
  const capture::Identification* result() const { return result_.get(); }
  QString statusText() const;
  // The plain verdict shown in red for a poor or unconverged fit (empty: none).
  QString verdictText() const;
  // Apply to Machine (the button): false when there is nothing to apply.
  bool apply();
  // Open as scenario (the button): asks for identifiedScenarioJson() of the last
  // result (the capture's path and controllers with the fitted plants, what
  // `identify` writes as identified.json) to become the document.
  bool openAsScenario();

  QComboBox* familyBox() const { return family_; }
  QSpinBox* deadTimeBox() const { return deadTime_; }
  QTableWidget* table() const { return table_; }
  QPushButton* applyButton() const { return apply_; }
  QPushButton* openButton() const { return open_; }

 signals:
  // The fit ended: ok, cancelled or failed (statusText() says which).
  void finished(bool ok);
  void applied(int axes);
  // The identified scenario (JSON text) and the file name its relative paths
  // resolve against; the main window opens it (asking about unsaved work first).
  void scenarioRequested(const QString& json, const QString& baseFile);

 private:
  void onDone(const std::shared_ptr<const capture::LoadedCapture>& of,
              const std::shared_ptr<capture::Identification>& id, const QString& error, bool cancelled, double ms);
  void showResult();
  void setBusy(bool on);

  std::shared_ptr<const capture::LoadedCapture> capture_;
  ScenarioDocument* doc_;
  std::shared_ptr<capture::Identification> result_;
  QString resultFamily_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  QThread* thread_ = nullptr;
  QComboBox* family_ = nullptr;
  QSpinBox* deadTime_ = nullptr;
  QLabel* source_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* verdict_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* open_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace cl::gui
