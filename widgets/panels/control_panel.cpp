#include "panels/control_panel.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "document/scenario_document.h"
#include "estimate/contour_estimator.h"
#include "panels/compact.h"
#include "panels/binding.h"
#include "panels/model_picker.h"
#include "panels/param_form.h"
#include "plots/palette.h"
#include "util/help_text.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {
// The neuro-contouring controller of seed 000, by its table type.
constexpr const char* kNeuro = "neuro";
}  // namespace

ControlPanel::ControlPanel(ScenarioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  useNumericLocale(this);
  auto* lay = new QVBoxLayout(this);
  compactMargins(lay);

  tabs_ = new QTabWidget(this);
  fitAxisTabs(tabs_);
  const char* names[3] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a) {
    auto* page = new QWidget(tabs_);
    auto* pl = new QVBoxLayout(page);
    compactMargins(pl);
    auto* picker = new ModelPicker(axisControllerDescs(), QString(), page);
    picker->setChoiceToolTip(QString("The position controller of the %1 axis").arg(names[a]));
    pl->addWidget(picker);
    pl->addStretch(1);
    tabs_->addTab(page, QString("%1 axis").arg(names[a]));
    bindPicker(picker, doc_, Target{Block::AxisController, a});
    axes_.push_back(picker);
  }
  auto* axisBox = new QGroupBox("Axis controllers", this);
  auto* al = new QVBoxLayout(axisBox);
  compactMargins(al);
  al->addWidget(tabs_);
  lay->addWidget(axisBox);

  // "Estimator", as the messages that ask for one name it ("pick one under
  // Control > Estimator").
  auto* estBox = new QGroupBox("Estimator (in the loop)", this);
  estBox->setToolTip("The contour-error model the contour controller uses in the loop");
  auto* el = new QVBoxLayout(estBox);
  compactMargins(el);
  estimator_ = new ModelPicker(estimatorDescs(), "None", estBox);
  estimator_->setChoiceToolTip("The contour-error model the contour controller uses in the loop (None: no contour "
                               "control, or a controller that needs none)");
  el->addWidget(estimator_);
  lay->addWidget(estBox);
  bindPicker(estimator_, doc_, Target{Block::Estimator, 0});

  auto* ccBox = new QGroupBox("Contour controller", this);
  auto* cl = new QVBoxLayout(ccBox);
  compactMargins(cl);
  contour_ = new ModelPicker(contourControllerDescs(), QString(), ccBox);
  contour_->setChoiceToolTip("The contour controller that couples the axes (none: the axes run independently)");
  cl->addWidget(contour_);
  lay->addWidget(ccBox);
  bindPicker(contour_, doc_, Target{Block::ContourController, 0});

  if (findModel(contourControllerDescs(), kNeuro)) {
    nnBox_ = new QGroupBox("Neural network training", this);
    auto* nl = new QFormLayout(nnBox_);
    compactMargins(nl);
    nnHint_ = new QLabel(QString("Choose %1 as the contour controller above to train its network.")
                             .arg(QString::fromStdString(findModel(contourControllerDescs(), kNeuro)->label)),
                         nnBox_);
    nnHint_->setWordWrap(true);
    nl->addRow(nnHint_);
    passes_ = new QSpinBox(nnBox_);
    passes_->setRange(1, 100000);
    passes_->setValue(10);
    passes_->setToolTip("Passes over the path; the weights carry over from pass to pass (seed 000 Tables 2-3)");
    nl->addRow("Training passes", passes_);
    train_ = new QPushButton("Train", nnBox_);
    train_->setToolTip("Runs the passes with the neuro controller and shows the learning curve");
    nl->addRow(train_);
    lay->addWidget(nnBox_);
    connect(train_, &QPushButton::clicked, this, [this]() { emit trainRequested(passes_->value()); });
  }

  auto* cmpBox = new QGroupBox("Estimators compared on every run", this);
  auto* ml = new QVBoxLayout(cmpBox);
  compactMargins(ml);
  compare_ = new QListWidget(cmpBox);
  for (const ModelDesc* d : estimatorDescs()) {
    auto* item = new QListWidgetItem(QString::fromStdString(d->label), compare_);
    item->setData(Qt::UserRole, QString::fromStdString(d->type));
    item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    item->setCheckState(Qt::Unchecked);
    item->setToolTip("<p>" + helpHtml(d->doc) + "</p>");
    item->setIcon(modelSwatch(d->type));
  }
  // Tall enough for every entry, no taller (the dock scrolls as a whole).
  compare_->setFixedHeight(compare_->sizeHintForRow(0) * compare_->count() + 2 * compare_->frameWidth() + 4);
  ml->addWidget(compare_);
  lay->addWidget(cmpBox);
  connect(compare_, &QListWidget::itemChanged, this, [this]() {
    std::vector<std::string> chosen;
    for (int i = 0; i < compare_->count(); ++i)
      if (compare_->item(i)->checkState() == Qt::Checked)
        chosen.push_back(compare_->item(i)->data(Qt::UserRole).toString().toStdString());
    doc_->setCompareEstimators(chosen);
  });

  sim_ = addBoundForm(lay, this, "Run", simulationDesc(), doc_, Target{Block::Simulation, 0});
  lay->addStretch(1);
}

void ControlPanel::sync() {
  const Scenario& s = doc_->scenario();
  for (int a = 0; a < 3; ++a) {
    const bool has = a < s.naxes();
    tabs_->setTabVisible(a, has);
    if (has) axes_[static_cast<std::size_t>(a)]->setConfig(s.axes[a].controller.type, s.axes[a].controller.values);
  }
  estimator_->setConfig(s.estimator, s.estimatorParams);
  contour_->setConfig(s.contourController.type, s.contourController.values);
  {
    const QSignalBlocker b(compare_);
    for (int i = 0; i < compare_->count(); ++i) {
      const std::string t = compare_->item(i)->data(Qt::UserRole).toString().toStdString();
      const bool on = std::find(s.compareEstimators.begin(), s.compareEstimators.end(), t) != s.compareEstimators.end();
      compare_->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
  }
  sim_->setValues(s.sim);
  if (nnBox_) {
    const bool neuro = s.contourController.type == kNeuro;
    passes_->setEnabled(neuro);
    train_->setEnabled(neuro);
    nnHint_->setVisible(!neuro);
  }
}

}  // namespace cl::gui
