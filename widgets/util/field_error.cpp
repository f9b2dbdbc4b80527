#include "util/field_error.h"

#include <QPalette>
#include <QVariant>
#include <QWidget>

namespace cl::gui {

namespace {
constexpr const char* kError = "contourlab_field_error";
constexpr const char* kTip = "contourlab_field_tooltip";
constexpr const char* kPalette = "contourlab_field_palette";
}  // namespace

void setFieldError(QWidget* field, const QString& why) {
  if (!field) return;
  const bool had = hasFieldError(field);
  if (why.isEmpty()) {
    if (!had) return;
    field->setProperty(kError, QVariant());
    field->setToolTip(field->property(kTip).toString());
    field->setPalette(field->property(kPalette).value<QPalette>());
    return;
  }
  if (!had) {
    field->setProperty(kTip, field->toolTip());
    field->setProperty(kPalette, field->palette());
  }
  field->setProperty(kError, why);
  field->setToolTip("<p><b style='color:#b00020'>" + why.toHtmlEscaped() + "</b></p>" +
                    field->property(kTip).toString());
  // The text area turns red, not the frame: a style sheet border on a spin box
  // makes Qt draw its buttons by style sheet too, and they lost their arrows.
  // The palette leaves the buttons (and combo arrows) as the style draws them.
  QPalette pal = field->property(kPalette).value<QPalette>();
  pal.setColor(QPalette::Base, QColor(0xfd, 0xe4, 0xe7));
  pal.setColor(QPalette::Highlight, QColor(0xd3, 0x2f, 0x2f));
  field->setPalette(pal);
}

bool hasFieldError(const QWidget* field) { return field && field->property(kError).isValid(); }

QString fieldError(const QWidget* field) { return field ? field->property(kError).toString() : QString(); }

}  // namespace cl::gui
