#include "util/atomic_save.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QTemporaryFile>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace cl::gui {

bool saveAtomically(const QString& file, const std::function<bool(const QString& tmp)>& write, QString* error) {
  const QFileInfo target(file);
  const QString suffix = target.suffix().isEmpty() ? QString() : "." + target.suffix();
  QString tmpName;
  {
    // Reserve a unique name beside the target; the writer opens it again by name.
    QTemporaryFile reserve(target.absoluteDir().filePath("." + target.completeBaseName() + ".XXXXXX" + suffix));
    reserve.setAutoRemove(false);
    if (!reserve.open()) {
      if (error) *error = "cannot write " + file + ": " + reserve.errorString();
      return false;
    }
    tmpName = reserve.fileName();
  }
  if (!write(tmpName) || QFileInfo(tmpName).size() == 0) {
    QFile::remove(tmpName);
    if (error) *error = "cannot write " + file;
    return false;
  }
  // QTemporaryFile made it private (0600); the result gets the target's
  // permissions, or the usual ones for a new file.
  QFile::setPermissions(tmpName, target.exists() ? target.permissions()
                                                 : QFile::ReadOwner | QFile::WriteOwner | QFile::ReadUser |
                                                       QFile::WriteUser | QFile::ReadGroup | QFile::ReadOther);
  // std::rename replaces the target in one step (QFile::rename refuses to).
  if (std::rename(QFile::encodeName(tmpName).constData(), QFile::encodeName(target.absoluteFilePath()).constData()) !=
      0) {
    const QString why = QString::fromLocal8Bit(std::strerror(errno));
    QFile::remove(tmpName);
    if (error) *error = "cannot write " + file + ": " + why;
    return false;
  }
  return true;
}

bool saveImageAtomically(const QImage& image, const QString& file, const char* format, QString* error) {
  if (image.isNull()) {
    if (error) *error = "cannot write " + file + ": the image is empty";
    return false;
  }
  const QByteArray fmt = format ? QByteArray(format) : QFileInfo(file).suffix().toLatin1();
  return saveAtomically(file, [&](const QString& tmp) { return image.save(tmp, fmt.isEmpty() ? nullptr : fmt.constData()); },
                        error);
}

bool saveTextAtomically(const QString& file, const QByteArray& text, QString* error) {
  QSaveFile f(file);
  if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit()) {
    if (error) *error = "cannot write " + file + ": " + f.errorString();
    return false;
  }
  return true;
}

}  // namespace cl::gui
