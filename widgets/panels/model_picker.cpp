#include "panels/model_picker.h"

#include <QComboBox>
#include <QLabel>
#include <QPalette>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "panels/compact.h"
#include "panels/param_form.h"
#include "util/help_text.h"

namespace cl::gui {

ModelPicker::ModelPicker(std::vector<const ModelDesc*> table, const QString& noneLabel, QWidget* parent)
    : QWidget(parent), table_(std::move(table)), hasNone_(!noneLabel.isEmpty()) {
  lay_ = new QVBoxLayout(this);
  lay_->setContentsMargins(0, 0, 0, 0);
  combo_ = new QComboBox(this);
  shrinkableCombo(combo_);
  if (hasNone_) combo_->addItem(noneLabel, QString("none"));
  for (const ModelDesc* d : table_) {
    combo_->addItem(QString::fromStdString(d->label), QString::fromStdString(d->type));
    // Hovering an entry of the open list says what that model is.
    combo_->setItemData(combo_->count() - 1, helpPlain(QString::fromStdString(d->doc)), Qt::ToolTipRole);
  }
  lay_->addWidget(combo_);
  doc_ = new QLabel(this);
  doc_->setWordWrap(true);
  // The tables' docs are inline Markdown (`code`, file names): shown rendered.
  doc_->setTextFormat(Qt::RichText);
  QFont f = doc_->font();
  f.setPointSizeF(f.pointSizeF() * 0.9);
  doc_->setFont(f);
  // Secondary text: between the text and the window colour, still well readable
  // (palette(mid) is too faint on light themes).
  QPalette pal = doc_->palette();
  const QColor fg = pal.color(QPalette::WindowText), bg = pal.color(QPalette::Window);
  pal.setColor(QPalette::WindowText, QColor((2 * fg.red() + bg.red()) / 3, (2 * fg.green() + bg.green()) / 3,
                                            (2 * fg.blue() + bg.blue()) / 3));
  doc_->setPalette(pal);
  lay_->addWidget(doc_);
  connect(combo_, &QComboBox::currentIndexChanged, this, [this](int i) {
    const QString t = combo_->itemData(i).toString();
    if (t.toStdString() == type_) return;
    emit typeChosen(t);
  });
}

void ModelPicker::setChoiceToolTip(const QString& what) {
  combo_->setToolTip(what + " (the text below describes the one chosen; hover an entry of the list for its own)");
}

const ModelDesc* ModelPicker::desc() const { return findModel(table_, type_); }

void ModelPicker::setConfig(const std::string& type, const ParamValues& values) {
  {
    // Also when the type is unchanged: the combo may show a choice that did not
    // happen (a file type whose file dialog was cancelled).
    const QSignalBlocker b(combo_);
    combo_->setCurrentIndex(combo_->findData(QString::fromStdString(type)));
  }
  if (type != type_ || !form_) {
    type_ = type;
    rebuildForm();
  }
  if (form_) form_->setValues(values);
}

void ModelPicker::rebuildForm() {
  if (form_) {
    form_->hide();
    form_->deleteLater();
    form_ = nullptr;
  }
  const ModelDesc* d = desc();
  doc_->setText(d ? helpHtml(d->doc) : QString());
  doc_->setVisible(d && !d->doc.empty());
  if (!d) return;
  form_ = new ParamForm(*d, this);
  lay_->addWidget(form_);
  connect(form_, &ParamForm::numberEdited, this, &ModelPicker::numberEdited);
  connect(form_, &ParamForm::textEdited, this, &ModelPicker::textEdited);
  connect(form_, &ParamForm::cleared, this, &ModelPicker::cleared);
}

}  // namespace cl::gui
