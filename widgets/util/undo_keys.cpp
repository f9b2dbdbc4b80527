#include "util/undo_keys.h"

#include <QApplication>
#include <QFileDialog>
#include <QKeyEvent>
#include <QKeySequence>
#include <QWidget>

namespace cl::gui {

UndoKeys::UndoKeys(QWidget* root) : QObject(root), root_(root) { qApp->installEventFilter(this); }

bool UndoKeys::eventFilter(QObject* watched, QEvent* e) {
  if (e->type() != QEvent::ShortcutOverride || !root_) return false;
  auto* k = static_cast<QKeyEvent*>(e);
  const QKeySequence pressed(k->keyCombination());
  if (!k->matches(QKeySequence::Undo) && !k->matches(QKeySequence::Redo) &&
      pressed != QKeySequence("Ctrl+Shift+Z") && pressed != QKeySequence("Ctrl+Y"))
    return false;
  auto* w = qobject_cast<QWidget*>(watched);
  if (!w) return false;
  bool inside = false;
  for (QWidget* p = w; p; p = p->parentWidget()) {
    if (qobject_cast<QFileDialog*>(p)) return false;
    if (p == root_) inside = true;
  }
  if (!inside) return false;
  // Not accepted: the key is not the widget's; the shortcut map gives it to the
  // Undo/Redo action.
  e->ignore();
  return true;
}

}  // namespace cl::gui
