// Help texts of the model tables are written once for the docs (Markdown) and
// shown in the GUI too (issue 17.11): `code` and file names become code font,
// **bold** bold, instead of showing the backticks and asterisks.
#pragma once

#include <QString>

#include <string>

namespace cl::gui {

// Rich text (HTML) of one paragraph of inline Markdown; everything else escaped.
QString helpHtml(const QString& markdown);
QString helpHtml(const std::string& markdown);
// The same as plain text (tooltips of plain widgets, the status line).
QString helpPlain(const QString& markdown);

}  // namespace cl::gui
