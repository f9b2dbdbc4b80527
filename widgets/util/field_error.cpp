#include "util/field_error.h"

#include <QVariant>
#include <QWidget>

namespace cl::gui {

namespace {
constexpr const char* kError = "contourlab_field_error";
constexpr const char* kTip = "contourlab_field_tooltip";
}  // namespace

void setFieldError(QWidget* field, const QString& why) {
  if (!field) return;
  const bool had = hasFieldError(field);
  if (why.isEmpty()) {
    if (!had) return;
    field->setProperty(kError, QVariant());
    field->setToolTip(field->property(kTip).toString());
    field->setStyleSheet(QString());
    return;
  }
  if (!had) field->setProperty(kTip, field->toolTip());
  field->setProperty(kError, why);
  field->setToolTip("<p><b style='color:#b00020'>" + why.toHtmlEscaped() + "</b></p>" +
                    field->property(kTip).toString());
  // The class name keeps the frame on the field itself, not on its children.
  field->setStyleSheet(QString("%1 { border: 2px solid #d32f2f; border-radius: 3px; }")
                           .arg(QString::fromLatin1(field->metaObject()->className()).replace("::", "--")));
}

bool hasFieldError(const QWidget* field) { return field && field->property(kError).isValid(); }

QString fieldError(const QWidget* field) { return field ? field->property(kError).toString() : QString(); }

}  // namespace cl::gui
