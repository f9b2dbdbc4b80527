// The status line: the last message (errors in red, never a dialog for a bad
// value or an unstable run), a progress bar with Cancel for long runs, and the
// figures of the last run.
#pragma once

#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace cl::gui {

class RunStatus : public QWidget {
  Q_OBJECT
 public:
  explicit RunStatus(QWidget* parent = nullptr);
  void showMessage(const QString& text);
  void showError(const QString& text);
  void showProgress(double fraction);
  void hideProgress();
  void setFigures(const QString& text);
  QString message() const;
  bool isError() const { return error_; }
  QProgressBar* progressBar() const { return progress_; }

 signals:
  void cancelClicked();
  // Every new message; error says whether it is shown as one.
  void messageChanged(const QString& text, bool error);

 private:
  QLabel* message_ = nullptr;
  QLabel* figures_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
  bool error_ = false;
};

}  // namespace cl::gui
