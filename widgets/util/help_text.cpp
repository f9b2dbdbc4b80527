#include "util/help_text.h"

#include <QRegularExpression>

namespace cl::gui {

QString helpHtml(const QString& markdown) {
  QString out;
  const QString& s = markdown;
  qsizetype i = 0;
  while (i < s.size()) {
    if (s[i] == '`') {
      const qsizetype end = s.indexOf('`', i + 1);
      if (end > i) {
        out += "<code>" + s.mid(i + 1, end - i - 1).toHtmlEscaped() + "</code>";
        i = end + 1;
        continue;
      }
    }
    if (s.mid(i, 2) == "**") {
      const qsizetype end = s.indexOf("**", i + 2);
      if (end > i) {
        out += "<b>" + s.mid(i + 2, end - i - 2).toHtmlEscaped() + "</b>";
        i = end + 2;
        continue;
      }
    }
    out += QString(s[i]).toHtmlEscaped();
    ++i;
  }
  return out;
}

QString helpHtml(const std::string& markdown) { return helpHtml(QString::fromStdString(markdown)); }

QString helpPlain(const QString& markdown) {
  QString s = markdown;
  s.remove('`');
  s.replace("**", "");
  return s;
}

}  // namespace cl::gui
