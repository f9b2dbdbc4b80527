// Writing a file so that it is either the old file or the complete new one, never
// a half-written mixture (issue 15.10): the writer fills a temporary file in the
// same folder, which is then renamed over the target (rename(2) is atomic on one
// file system). For writers that need a file name (QImage::save, QCustomPlot's
// savePng/savePdf, QSvgGenerator, QPdfWriter); text goes through QSaveFile.
#pragma once

#include <QImage>
#include <QString>

#include <functional>

namespace cl::gui {

// `write(tmp)` writes the complete file to `tmp` and returns true on success.
// On success `tmp` replaces `file`; on failure `tmp` is removed, `file` is left as
// it was and *error says why. The temporary name keeps the target's suffix
// (writers that choose the format by suffix see the right one).
bool saveAtomically(const QString& file, const std::function<bool(const QString& tmp)>& write,
                    QString* error = nullptr);

// QImage::save through saveAtomically; `format` as QImage::save takes it (null:
// from the suffix of `file`).
bool saveImageAtomically(const QImage& image, const QString& file, const char* format = nullptr,
                         QString* error = nullptr);

// Text (UTF-8) through QSaveFile.
bool saveTextAtomically(const QString& file, const QByteArray& text, QString* error = nullptr);

}  // namespace cl::gui
