// Autosave of the edited scenario (issue 15.10): a few seconds after an edit the
// scenario is written atomically (QSaveFile) to DIR/autosave.json; a clean exit
// removes it, so finding it at the next start means the last session ended
// without closing (a crash, a kill, a power cut) and its edits can be restored.
// DIR/autosave.lock (QLockFile) makes one instance the owner of the autosave: a
// second instance running at the same time neither writes nor offers it.
#pragma once

#include <QDateTime>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>

#include <functional>
#include <memory>

namespace cl::gui {

class Autosave : public QObject {
  Q_OBJECT
 public:
  static constexpr int kDelayMs = 3000;

  struct Snapshot {
    QString scenarioJson;  // the scenario as its file would hold it
    QString file;          // the file it came from (empty: never saved)
    QString baseDir;       // folder relative names in it refer to
  };
  using Source = std::function<Snapshot()>;

  // Takes the lock in `dir` (created if missing) and looks for an autosave left
  // by an earlier session.
  explicit Autosave(const QString& dir, QObject* parent = nullptr);
  // A clean exit: removes the autosave and releases the lock.
  ~Autosave() override;

  // This instance holds the lock (else it does nothing at all).
  bool active() const { return lock_ && lock_->isLocked(); }
  QString file() const;
  QString lockFile() const;

  // What an earlier session left (empty scenarioJson: nothing), and when.
  const Snapshot& recovery() const { return recovery_; }
  QDateTime recoveryTime() const { return recoveryTime_; }
  void dropRecovery() { recovery_ = {}; }

  void setSource(Source s) { source_ = std::move(s); }
  void setDelay(int ms) { timer_.setInterval(ms); }
  // The document changed: write after the delay (a burst of edits writes once).
  void schedule();
  // Nothing is unsaved any more (saved, or undone to the saved state).
  void clear();
  // Writes now; false (and *error) if it could not. An earlier session's
  // autosave still pending an answer is moved to autosave-previous.json first.
  bool writeNow(QString* error = nullptr);

  // Reads an autosave file; false if it is missing or not one.
  static bool read(const QString& file, Snapshot* out);

 signals:
  void written(const QString& file);

 private:
  QString dir_;
  std::unique_ptr<QLockFile> lock_;
  QTimer timer_;
  Source source_;
  Snapshot recovery_;
  QDateTime recoveryTime_;
};

}  // namespace cl::gui
