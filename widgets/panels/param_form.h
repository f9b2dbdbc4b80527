// A form built from one model's parameter descriptions (util/param.h): one row
// per parameter with its label and unit, an editor that fits its kind (number
// with slider for tunable ones, integer, check box, choice, text), its range
// enforced and its doc as tooltip. No field is written by hand anywhere.
#pragma once

#include <QString>
#include <QWidget>

#include <map>
#include <string>

#include "util/param.h"

class QFormLayout;
class QLabel;

namespace cl::gui {

class ParamForm : public QWidget {
  Q_OBJECT
 public:
  // `desc` must outlive the form (the family tables are static).
  explicit ParamForm(const ModelDesc& desc, QWidget* parent = nullptr);

  const ModelDesc& desc() const { return desc_; }
  // Shows the values without emitting signals (keys not set show their defaults;
  // optional keys not set show as switched off).
  void setValues(const ParamValues& values);
  // The editor of a key (tests drive the form through it); nullptr if none.
  QWidget* editor(const std::string& key) const;
  // "Proportional gain [u/mm]".
  static QString labelFor(const ParamDesc& p);
  static QString tooltipFor(const ParamDesc& p);
  // Why the text in a key's field is not used (empty: it is); see setFieldError.
  QString errorOf(const std::string& key) const;
  // Checks the text of an array parameter; empty when it is fine.
  static QString arrayProblem(const ParamDesc& p, const QString& text);

 signals:
  void numberEdited(const QString& key, double value);
  void textEdited(const QString& key, const QString& value);
  // An optional parameter switched off (its key removed).
  void cleared(const QString& key);

 private:
  QWidget* makeEditor(const ParamDesc& p);
  void showError(const std::string& key, const QString& why);

  const ModelDesc& desc_;
  QFormLayout* form_ = nullptr;
  std::map<std::string, QWidget*> editors_;
  std::map<std::string, QWidget*> enablers_;  // check boxes of optional parameters
  std::map<std::string, QLabel*> errors_;    // inline reason under a bad field
  std::map<std::string, double> shownInt_;      // value shown by an integer spin box
};

}  // namespace cl::gui
