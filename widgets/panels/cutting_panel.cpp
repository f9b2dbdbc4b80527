#include "panels/cutting_panel.h"

#include <QCheckBox>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>
#include <vector>

#include "cutting/cutting_disturbance.h"
#include "cutting/end_mill.h"
#include "document/scenario_document.h"
#include "panels/compact.h"
#include "panels/param_form.h"
#include "plots/palette.h"
#include "plots/series_plot.h"
#include "sim/scenario.h"
#include "util/help_text.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

// Spindle revolutions drawn and samples per revolution: two revolutions show the
// tooth-passing period; 360 steps resolve each tooth's entry into the cut.
constexpr int kRevs = 2;
constexpr int kStepsPerRev = 360;

// The form's values from the cut's JSON (keys not set keep their defaults).
ParamValues valuesOf(const Json& cut) {
  const ModelDesc& d = cuttingDisturbanceDesc();
  ParamValues v = defaultValues(d);
  if (!cut.is_object()) return v;
  for (const ParamDesc& p : d.params) {
    if (!cut.contains(p.key)) continue;
    const Json& j = cut[p.key];
    if (j.is_number()) v.set(p.key, j.get<double>());
    else if (j.is_boolean()) v.set(p.key, j.get<bool>() ? 1.0 : 0.0);
    else if (j.is_string()) v.setText(p.key, j.get<std::string>());
  }
  return v;
}

Json numberJson(const ParamDesc& p, double v) {
  if (p.kind == ParamKind::Integer) return static_cast<long long>(std::llround(v));
  if (p.kind == ParamKind::Bool) return v != 0;
  return v;
}

}  // namespace

CuttingPanel::CuttingPanel(ScenarioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  useNumericLocale(this);
  // Seed 003 Table 5, test 1 (D 16 mm, RD 2 mm, AD 20 mm, 600 rpm): the
  // coefficients identified there, 4047 N/mm^2 and 0.5076.
  draft_ = Json{{"kt_n_per_mm2", 4047.0}, {"kr", 0.5076}};
  auto* lay = new QVBoxLayout(this);
  compactMargins(lay);
  apply_ = new QCheckBox("Apply the cutting force in the simulation", this);
  apply_->setToolTip("<p>On: the scenario's <code>disturbance.cutting</code> is this cut, and its force (at the "
                     "current feed) loads the X/Y drives in every run (see <code>docs/cutting.md</code>).</p>");
  lay->addWidget(apply_);
  auto* box = new QGroupBox("End mill and cut (seed 003)", this);
  auto* bl = new QVBoxLayout(box);
  compactMargins(bl);
  auto* docLabel = new QLabel(helpHtml(cuttingDisturbanceDesc().doc), box);
  docLabel->setTextFormat(Qt::RichText);
  docLabel->setWordWrap(true);
  bl->addWidget(docLabel);
  form_ = new ParamForm(cuttingDisturbanceDesc(), box);
  bl->addWidget(form_);
  lay->addWidget(box);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  lay->addWidget(summary_);
  plot_ = new SeriesPlot("Cutting force", this);
  plot_->setMinimumHeight(260);
  lay->addWidget(plot_, 1);

  connect(apply_, &QCheckBox::toggled, this, [this](bool on) {
    const Json cut = on ? draft_ : Json();
    doc_->edit(on ? "Apply the cutting force" : "Remove the cutting force",
               [cut](Scenario& s) { s.cutting = cut; });
  });
  connect(form_, &ParamForm::numberEdited, this, [this](const QString& k, double v) {
    const std::string key = k.toStdString();
    for (const ParamDesc& p : cuttingDisturbanceDesc().params)
      if (p.key == key) edited(key, numberJson(p, v));
  });
  connect(form_, &ParamForm::textEdited, this, [this](const QString& k, const QString& v) {
    edited(k.toStdString(), v.isEmpty() ? Json() : Json(v.toStdString()));
  });
  connect(form_, &ParamForm::cleared, this, [this](const QString& k) { edited(k.toStdString(), Json()); });
}

void CuttingPanel::edited(const std::string& key, const Json& value) {
  Json cut = draft_;
  if (value.is_null()) cut.erase(key);
  else cut[key] = value;
  draft_ = cut;
  if (apply_->isChecked())
    doc_->edit("Edit " + QString::fromStdString(key), [cut](Scenario& s) { s.cutting = cut; },
               "cutting." + QString::fromStdString(key));
  else
    updateForces();
}

void CuttingPanel::sync() {
  const Json& cut = doc_->scenario().cutting;
  if (!cut.is_null()) draft_ = cut;
  {
    const QSignalBlocker b(apply_);
    apply_->setChecked(!cut.is_null());
  }
  form_->setValues(valuesOf(draft_));
  updateForces();
}

void CuttingPanel::updateForces() {
  // The closed-form model is a few thousand multiplications: it runs right here,
  // not on the simulation worker.
  const Scenario& s = doc_->scenario();
  const double feedMmS = s.feedParams().rate;
  try {
    CuttingDisturbance cd(valuesOf(draft_), s.baseDir);
    cutting::CuttingConditions c = cd.conditions();
    c.feedMmMin = feedMmS * 60.0;
    cutting::validate(c);
    const cutting::Coefficients k = cd.coefficientsAt(c.feedPerToothMm());
    std::vector<cutting::ForceSample> series;
    cutting::forceSeries(c, k, cd.discs(), kStepsPerRev, kRevs, series);
    const cutting::Forces avg = cutting::averageForces(c, k);
    std::vector<double> t, fx, fy, fr;
    for (const cutting::ForceSample& f : series) {
      t.push_back(f.tS);
      fx.push_back(f.f.fx);
      fy.push_back(f.f.fy);
      fr.push_back(f.f.resultant());
    }
    // Short names: the legend sits in one row above the plot, which has to fit
    // a dock of a 1024 px window; the summary says what x and y are.
    std::vector<Series> lines;
    lines.push_back({"F_x", modelColor("x"), fx});
    lines.push_back({"F_y", modelColor("y"), fy});
    lines.push_back({"|F|", modelColor("real"), fr, Qt::DashLine, 1.3});
    plot_->setSeries(std::move(t), std::move(lines), "force [N]");
    // Feed in mm/s, as everywhere else in the window (the paper's mm/min is the
    // model's input only).
    summary_->setText(QString("At the scenario's feed %1 mm/s (%2 mm/tooth): K_T %3 N/mm², K_R %4; "
                              "mean force F_x %5 N (along the feed), F_y %6 N (normal to it).")
                          .arg(formatNumber(feedMmS, 4), formatNumber(c.feedPerToothMm(), 3),
                               formatNumber(k.ktNmm2, 5), formatNumber(k.kr, 4))
                          .arg(formatReadout(avg.fx), formatReadout(avg.fy)));
  } catch (const std::exception& e) {
    plot_->clear("no force: see the message above");
    summary_->setText(QString("<span style='color:#b00020'>%1</span>").arg(QString::fromUtf8(e.what()).toHtmlEscaped()));
  }
}

}  // namespace cl::gui
