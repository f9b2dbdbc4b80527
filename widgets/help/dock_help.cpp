#include "help/dock_help.h"

#include <QDockWidget>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QToolButton>

#include <utility>

namespace cl::help {

namespace {

QToolButton* titleButton(QWidget* parent, const QString& name, const QString& tip) {
  auto* b = new QToolButton(parent);
  b->setObjectName(name);
  b->setToolTip(tip);
  b->setAutoRaise(true);
  b->setFocusPolicy(Qt::NoFocus);
  const int s = parent->style()->pixelMetric(QStyle::PM_SmallIconSize);
  b->setIconSize(QSize(s, s));
  return b;
}

}  // namespace

DockTitleBar::DockTitleBar(QDockWidget* dock, const QString& section, std::function<void(const QString&)> openHelp)
    : QWidget(dock), dock_(dock), section_(section) {
  setObjectName("dockTitleBar");
  title_ = new QLabel(dock->windowTitle(), this);
  title_->setObjectName("dockTitle");
  title_->setIndent(4);
  help_ = titleButton(this, "dockHelpButton", "Open the user guide at \"" + dock->windowTitle() + "\" (F1: the guide)");
  help_->setText("?");
  float_ = titleButton(this, "dockFloatButton", "Float or dock");
  float_->setIcon(style()->standardIcon(QStyle::SP_TitleBarNormalButton, nullptr, dock));
  close_ = titleButton(this, "dockCloseButton", "Close (View menu brings it back)");
  close_->setIcon(style()->standardIcon(QStyle::SP_TitleBarCloseButton, nullptr, dock));

  auto* lay = new QHBoxLayout(this);
  lay->setContentsMargins(2, 1, 2, 1);
  lay->setSpacing(1);
  lay->addWidget(title_, 1);
  lay->addWidget(help_);
  lay->addWidget(float_);
  lay->addWidget(close_);

  connect(help_, &QToolButton::clicked, this, [this, open = std::move(openHelp)]() {
    if (open) open(section_);
  });
  connect(float_, &QToolButton::clicked, dock, [dock]() { dock->setFloating(!dock->isFloating()); });
  connect(close_, &QToolButton::clicked, dock, &QDockWidget::close);
  connect(dock, &QDockWidget::windowTitleChanged, title_, &QLabel::setText);
  connect(dock, &QDockWidget::featuresChanged, this, &DockTitleBar::updateButtons);
  updateButtons();
}

void DockTitleBar::updateButtons() {
  float_->setVisible(dock_->features().testFlag(QDockWidget::DockWidgetFloatable));
  close_->setVisible(dock_->features().testFlag(QDockWidget::DockWidgetClosable));
}

DockTitleBar* addDockHelpButton(QDockWidget* dock, const QString& section,
                                std::function<void(const QString&)> openHelp) {
  auto* bar = new DockTitleBar(dock, section, std::move(openHelp));
  dock->setTitleBarWidget(bar);
  return bar;
}

}  // namespace cl::help
