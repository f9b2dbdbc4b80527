#include "window/session_store.h"

#include <QFileInfo>
#include <QSettings>

namespace cl::gui {

QStringList SessionStore::recentFiles() const {
  if (!enabled_) return {};
  QStringList out;
  for (const QString& f : QSettings().value("recentFiles").toStringList())
    if (QFileInfo::exists(f)) out << f;
  return out;
}

void SessionStore::addRecent(const QString& file) {
  if (!enabled_ || file.isEmpty()) return;
  QSettings s;
  QStringList l = s.value("recentFiles").toStringList();
  const QString abs = QFileInfo(file).absoluteFilePath();
  l.removeAll(abs);
  l.prepend(abs);
  while (l.size() > kMaxRecent) l.removeLast();
  s.setValue("recentFiles", l);
}

void SessionStore::removeRecent(const QString& file) {
  if (!enabled_) return;
  QSettings s;
  QStringList l = s.value("recentFiles").toStringList();
  l.removeAll(file);
  s.setValue("recentFiles", l);
}

void SessionStore::saveLayout(const QByteArray& geometry, const QByteArray& state) {
  if (!enabled_) return;
  QSettings s;
  s.setValue("window/geometry", geometry);
  s.setValue("window/state", state);
}

QByteArray SessionStore::geometry() const { return enabled_ ? QSettings().value("window/geometry").toByteArray() : QByteArray(); }
QByteArray SessionStore::state() const { return enabled_ ? QSettings().value("window/state").toByteArray() : QByteArray(); }

void SessionStore::saveLast(const LastScenario& l) {
  if (!enabled_) return;
  QSettings s;
  s.setValue("last/file", l.file);
  s.setValue("last/text", l.text);
  s.setValue("last/baseDir", l.baseDir);
}

SessionStore::LastScenario SessionStore::last() const {
  if (!enabled_) return {};
  QSettings s;
  return {s.value("last/file").toString(), s.value("last/text").toString(), s.value("last/baseDir").toString()};
}

void SessionStore::setValue(const QString& key, const QString& v) {
  if (enabled_) QSettings().setValue(key, v);
}

QString SessionStore::value(const QString& key, const QString& fallback) const {
  return enabled_ ? QSettings().value(key, fallback).toString() : fallback;
}

}  // namespace cl::gui
