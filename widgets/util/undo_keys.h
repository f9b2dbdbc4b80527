// Ctrl+Z / Ctrl+Shift+Z reach the document's undo stack from anywhere in a
// window (issue 17.4). A focused spin box or line edit would otherwise take the
// keys for its own one-field text undo, so Edit > Undo seemed to do nothing while
// a number field had focus. Installed on the application; it only lets the
// shortcut through (the window's Undo/Redo actions do the rest), and only for
// widgets inside `root` (its docks and dialogs included), not in file dialogs.
#pragma once

#include <QObject>
#include <QPointer>

class QWidget;

namespace cl::gui {

class UndoKeys : public QObject {
  Q_OBJECT
 public:
  explicit UndoKeys(QWidget* root);
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  QPointer<QWidget> root_;
};

}  // namespace cl::gui
