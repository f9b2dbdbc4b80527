// The "?" of a dock: a title bar with the dock's title, a "?" button that opens
// the user guide at the dock's section, and the float and close buttons of a
// normal dock title bar. Dragging and double-clicking the title still move and
// float the dock (the bar ignores those mouse events, so QDockWidget gets them).
#pragma once

#include <QString>
#include <QWidget>

#include <functional>

class QDockWidget;
class QLabel;
class QToolButton;

namespace cl::help {

class DockTitleBar : public QWidget {
  Q_OBJECT
 public:
  DockTitleBar(QDockWidget* dock, const QString& section, std::function<void(const QString&)> openHelp);
  QToolButton* helpButton() const { return help_; }
  QString section() const { return section_; }

 private:
  void updateButtons();

  QDockWidget* dock_;
  QString section_;
  QLabel* title_ = nullptr;
  QToolButton* help_ = nullptr;
  QToolButton* float_ = nullptr;
  QToolButton* close_ = nullptr;
};

// Gives `dock` the title bar above; `openHelp(section)` runs on "?".
DockTitleBar* addDockHelpButton(QDockWidget* dock, const QString& section,
                                std::function<void(const QString&)> openHelp);

}  // namespace cl::help
