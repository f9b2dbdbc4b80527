#include "util/autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include "util/atomic_save.h"

namespace cl::gui {

namespace {
constexpr const char* kMagic = "contourlab_autosave";
}  // namespace

Autosave::Autosave(const QString& dir, QObject* parent) : QObject(parent), dir_(dir) {
  timer_.setSingleShot(true);
  timer_.setInterval(kDelayMs);
  connect(&timer_, &QTimer::timeout, this, [this]() { writeNow(); });
  QDir().mkpath(dir_);
  lock_ = std::make_unique<QLockFile>(lockFile());
  // A lock whose process is gone (the crash we are here for) is stale at once;
  // a live owner is never taken over.
  lock_->setStaleLockTime(0);
  if (!lock_->tryLock(0)) {
    lock_.reset();
    return;
  }
  Snapshot s;
  if (read(file(), &s)) {
    recovery_ = s;
    recoveryTime_ = QFileInfo(file()).lastModified();
  }
}

Autosave::~Autosave() {
  if (!active()) return;
  QFile::remove(file());
  lock_->unlock();
}

QString Autosave::file() const { return QDir(dir_).filePath("autosave.json"); }
QString Autosave::lockFile() const { return QDir(dir_).filePath("autosave.lock"); }

void Autosave::schedule() {
  if (active()) timer_.start();
}

void Autosave::clear() {
  timer_.stop();
  // The earlier session's autosave stays until it was offered and answered.
  if (active() && recovery_.scenarioJson.isEmpty()) QFile::remove(file());
}

bool Autosave::writeNow(QString* error) {
  timer_.stop();
  if (!active() || !source_) {
    if (error) *error = "autosave is not active";
    return false;
  }
  if (!recovery_.scenarioJson.isEmpty()) {
    // The crashed session's edits were not offered (the window opened a file
    // given on the command line): keep them beside ours instead of overwriting.
    const QString keep = QDir(dir_).filePath("autosave-previous.json");
    QFile::remove(keep);
    QFile::rename(file(), keep);
    recovery_ = {};
  }
  const Snapshot s = source_();
  QJsonObject o;
  o[kMagic] = 1;
  o["file"] = s.file;
  o["base_dir"] = s.baseDir;
  o["scenario"] = s.scenarioJson;
  o["saved"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  if (!saveTextAtomically(file(), QJsonDocument(o).toJson(), error)) return false;
  emit written(file());
  return true;
}

bool Autosave::read(const QString& file, Snapshot* out) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return false;
  const QJsonDocument d = QJsonDocument::fromJson(f.readAll());
  if (!d.isObject() || !d.object().contains(kMagic)) return false;
  const QJsonObject o = d.object();
  out->scenarioJson = o.value("scenario").toString();
  out->file = o.value("file").toString();
  out->baseDir = o.value("base_dir").toString();
  return !out->scenarioJson.isEmpty();
}

}  // namespace cl::gui
