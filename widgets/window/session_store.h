// What the application remembers between sessions (QSettings): the window
// layout, the recent files, and the last scenario -- its file and, when it was
// not saved, its content, so closing the window never loses an edit.
#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace cl::gui {

class SessionStore {
 public:
  static constexpr int kMaxRecent = 10;

  // `enabled` false (screenshots, tests) reads and writes nothing.
  explicit SessionStore(bool enabled = true) : enabled_(enabled) {}
  bool enabled() const { return enabled_; }

  QStringList recentFiles() const;
  void addRecent(const QString& file);
  void removeRecent(const QString& file);

  void saveLayout(const QByteArray& geometry, const QByteArray& state);
  QByteArray geometry() const;
  QByteArray state() const;

  struct LastScenario {
    QString file;     // empty: never saved
    QString text;     // scenario JSON when it has unsaved edits, else empty
    QString baseDir;  // folder relative file names in it refer to
  };
  void saveLast(const LastScenario& s);
  LastScenario last() const;

  void setValue(const QString& key, const QString& v);
  QString value(const QString& key, const QString& fallback = QString()) const;

 private:
  bool enabled_;
};

}  // namespace cl::gui
