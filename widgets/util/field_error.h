// A field holding a value that cannot be used (issue 17.10): a red frame, the
// reason as its tooltip, and the user's text left as typed until it is fixed.
#pragma once

#include <QString>

class QWidget;

namespace cl::gui {

// Marks `field` as bad with `why`; an empty `why` clears the mark and brings
// back the field's own tooltip.
void setFieldError(QWidget* field, const QString& why);
bool hasFieldError(const QWidget* field);
QString fieldError(const QWidget* field);

}  // namespace cl::gui
