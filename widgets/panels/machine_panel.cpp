#include "panels/machine_panel.h"

#include <QCheckBox>
#include <QGroupBox>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QVBoxLayout>

#include "document/scenario_document.h"
#include "panels/compact.h"
#include "panels/binding.h"
#include "panels/model_picker.h"
#include "panels/param_form.h"
#include "util/number_format.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"

namespace cl::gui {

MachinePanel::MachinePanel(ScenarioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  useNumericLocale(this);
  auto* lay = new QVBoxLayout(this);
  compactMargins(lay);
  zAxis_ = new QCheckBox("Z axis (3-axis machine)", this);
  zAxis_->setToolTip("A third axis for 3-D paths; it starts as a copy of the Y axis");
  lay->addWidget(zAxis_);
  connect(zAxis_, &QCheckBox::toggled, doc_, [this](bool on) { doc_->setAxisCount(on ? 3 : 2); });

  tabs_ = new QTabWidget(this);
  fitAxisTabs(tabs_);
  lay->addWidget(tabs_);
  const char* names[3] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a) {
    auto* page = new QWidget(tabs_);
    auto* pl = new QVBoxLayout(page);
    compactMargins(pl);
    auto* plantBox = new QGroupBox("Drive (plant)", page);
    auto* bl = new QVBoxLayout(plantBox);
    compactMargins(bl);
    auto* picker = new ModelPicker(plantDescs(), QString(), plantBox);
    picker->setChoiceToolTip(QString("The drive model of the %1 axis: from the controller output to the position")
                                 .arg(names[a]));
    bl->addWidget(picker);
    pl->addWidget(plantBox);
    auto* impBox = new QGroupBox("Imperfections", page);
    auto* il = new QVBoxLayout(impBox);
    compactMargins(il);
    auto* imp = new ParamForm(imperfectionsDesc(), impBox);
    il->addWidget(imp);
    pl->addWidget(impBox);
    pl->addStretch(1);
    tabs_->addTab(page, QString("%1 axis").arg(names[a]));
    bindPicker(picker, doc_, Target{Block::Plant, a});
    bindForm(imp, doc_, Target{Block::Imperfections, a});
    plants_.push_back(picker);
    imperfections_.push_back(imp);
  }

  disturbance_ = addBoundForm(lay, this, "Disturbance", disturbanceDesc(), doc_, Target{Block::Disturbance, 0});
  lay->addStretch(1);
}

void MachinePanel::sync() {
  const Scenario& s = doc_->scenario();
  {
    const QSignalBlocker b(zAxis_);
    zAxis_->setChecked(s.naxes() == 3);
  }
  for (int a = 0; a < 3; ++a) {
    const bool has = a < s.naxes();
    tabs_->setTabVisible(a, has);
    if (!has) continue;
    plants_[static_cast<std::size_t>(a)]->setConfig(s.axes[a].plant.type, s.axes[a].plant.values);
    imperfections_[static_cast<std::size_t>(a)]->setValues(s.axes[a].imperfections);
  }
  disturbance_->setValues(s.disturbance);
}

}  // namespace cl::gui
