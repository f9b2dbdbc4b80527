#include "tuning/tuning_dock.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>

#include "document/scenario_document.h"
#include "panels/compact.h"
#include "tuning/autotune_page.h"
#include "tuning/loop_page.h"
#include "tuning/optimise_page.h"

namespace cl::gui {

TuningDock::TuningDock(ScenarioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* lay = new QVBoxLayout(this);
  // No side margins and a frameless tab widget: the dock shares the right-hand
  // side with Results and must not ask for more than its 230 px at 1024 px.
  lay->setContentsMargins(0, kDockMargin, 0, 0);
  auto* top = new QHBoxLayout;
  axis_ = new QComboBox;
  axis_->setToolTip("The axis whose loop is analysed, autotuned and whose gains come pre-ticked in Optimise");
  top->setContentsMargins(kDockMargin, 0, kDockMargin, 0);
  top->addWidget(new QLabel("Axis"));
  top->addWidget(axis_);
  top->addStretch(1);
  lay->addLayout(top);
  pages_ = new QTabWidget;
  pages_->setDocumentMode(true);
  fitAxisTabs(pages_);
  auto axisFn = [this]() { return axis(); };
  loop_ = new LoopPage;
  autotune_ = new AutotunePage(doc_, axisFn);
  optimise_ = new OptimisePage(doc_, axisFn);
  pages_->addTab(loop_, "Loop");
  pages_->setTabToolTip(0, "Bode, Nyquist, margins, step and ramp of the selected axis's exact discrete loop");
  pages_->addTab(autotune_, "Autotune");
  pages_->setTabToolTip(1, "Relay autotune of the selected axis (K_u, T_u and a tuning rule's gains)");
  pages_->addTab(optimise_, "Optimise");
  pages_->setTabToolTip(2, "The optimiser on the contour error of the current scenario");
  lay->addWidget(pages_, 1);

  // A tab widget is as tall as its tallest page (Optimise); the dock would then
  // scroll even on the Loop page. Only the current page counts for the height.
  auto fitHeight = [this](int current) {
    for (int k = 0; k < pages_->count(); ++k)
      pages_->widget(k)->setSizePolicy(QSizePolicy::Preferred, k == current ? QSizePolicy::Preferred : QSizePolicy::Ignored);
    pages_->updateGeometry();
  };
  connect(pages_, &QTabWidget::currentChanged, this, fitHeight);
  fitHeight(0);

  connect(axis_, &QComboBox::currentIndexChanged, this, [this]() {
    loop_->request(doc_->scenario(), axis());
    autotune_->sync();
    optimise_->axisChanged();
  });
  connect(doc_, &ScenarioDocument::changed, this, &TuningDock::sync);
  connect(doc_, &ScenarioDocument::documentReset, this, [this]() {
    autotune_->documentReset();
    optimise_->documentReset();
  });
  sync();
}

int TuningDock::axis() const { return std::max(axis_->currentIndex(), 0); }

void TuningDock::setAxis(int axis) { axis_->setCurrentIndex(axis); }

void TuningDock::sync() {
  const Scenario& s = doc_->scenario();
  QStringList names;
  for (const AxisSpec& a : s.axes) names << QString::fromStdString(a.name);
  QStringList shown;
  for (int i = 0; i < axis_->count(); ++i) shown << axis_->itemData(i).toString();
  if (names != shown) {
    const QSignalBlocker block(axis_);
    const int keep = axis_->currentIndex();
    axis_->clear();
    for (const QString& n : names) axis_->addItem(n.toUpper(), n);
    axis_->setCurrentIndex(std::clamp(keep, 0, std::max<int>(0, axis_->count() - 1)));
  }
  loop_->request(s, axis());
  autotune_->sync();
  optimise_->sync();
}

}  // namespace cl::gui
