#include "window/run_status.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

#include <cmath>

namespace cl::gui {

RunStatus::RunStatus(QWidget* parent) : QWidget(parent) {
  auto* lay = new QHBoxLayout(this);
  lay->setContentsMargins(4, 0, 4, 0);
  message_ = new QLabel(this);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->setMinimumWidth(200);
  lay->addWidget(message_, 1);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->setFormat("simulating %p%");
  cancel_ = new QToolButton(this);
  cancel_->setText("Cancel");
  cancel_->setToolTip("Stop the running simulation (your edits are kept)");
  lay->addWidget(progress_);
  lay->addWidget(cancel_);
  figures_ = new QLabel(this);
  lay->addWidget(figures_);
  hideProgress();
  connect(cancel_, &QToolButton::clicked, this, &RunStatus::cancelClicked);
}

void RunStatus::showMessage(const QString& text) {
  error_ = false;
  message_->setStyleSheet(QString());
  message_->setText(text);
  message_->setToolTip(text);
  emit messageChanged(text, false);
}

void RunStatus::showError(const QString& text) {
  error_ = true;
  message_->setStyleSheet("color: #b00020; font-weight: bold;");
  message_->setText(text);
  message_->setToolTip(text);
  emit messageChanged(text, true);
}

void RunStatus::showProgress(double fraction) {
  progress_->setValue(static_cast<int>(std::lround(fraction * 1000)));
  progress_->show();
  cancel_->show();
}

void RunStatus::hideProgress() {
  progress_->hide();
  cancel_->hide();
}

void RunStatus::setFigures(const QString& text) { figures_->setText(text); }

QString RunStatus::message() const { return message_->text(); }

}  // namespace cl::gui
