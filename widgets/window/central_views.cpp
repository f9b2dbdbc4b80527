#include "window/central_views.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QOpenGLContext>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>

#include "plots/learning_plot.h"
#include "plots/polar_plot.h"
#include "plots/series_plot.h"
#include "plots/xy_plot.h"

#ifdef CONTOURLAB_HAVE_VTK
#include "view3d/path_view_3d.h"
#endif

namespace cl::gui {

namespace {

// The magnification slider: 0 ... 1000 over log10 M from 0 to 4.
constexpr int kMagSteps = 1000;
int magToPos(double m) { return static_cast<int>(std::lround(std::log10(std::max(m, 1.0)) / 4.0 * kMagSteps)); }
double posToMag(int p) {
  const double m = std::pow(10.0, 4.0 * p / kMagSteps);
  const double e = std::pow(10.0, std::floor(std::log10(m)) - 1);  // two significant digits
  return std::round(m / e) * e;
}

const QStringList kViews = {"xy", "polar", "time", "tracking", "effort", "learning", "3d"};

#ifdef CONTOURLAB_HAVE_VTK
View3DData toView3D(const RunOutput& out) {
  View3DData d;
  d.reference.reserve(out.referencePolyline.size());
  for (const geo::Vec3& p : out.referencePolyline) d.reference.push_back({p.x(), p.y(), p.z()});
  const Trace& tr = out.result.trace;
  const std::size_t n = tr.size();
  d.actual.resize(n);
  d.nearest.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    d.actual[k] = {tr.pos[0][k], tr.pos[1][k], tr.naxes > 2 ? tr.pos[2][k] : 0.0};
    d.nearest[k] = {out.nearest[0][k], out.nearest[1][k], out.nearest[2][k]};
  }
  d.error = tr.epsReal;
  return d;
}
#endif

}  // namespace

CentralViews::CentralViews(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  banner_ = new QLabel(this);
  banner_->setWordWrap(true);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->setContentsMargins(8, 4, 8, 4);
  banner_->hide();
  lay->addWidget(banner_);
  tabs_ = new QTabWidget(this);
  tabs_->setDocumentMode(true);
  lay->addWidget(tabs_);
  polar_ = new PolarPlot(tabs_);
  contour_ = new ContourErrorPlot(tabs_);
  tracking_ = new TrackingPlot(tabs_);
  effort_ = new EffortPlot(tabs_);
  learning_ = new LearningPlot(tabs_);
  // Short tab names, so that all seven fit beside the docks of a 1024 px window;
  // the tooltip and the View menu give the full name.
  const struct {
    QWidget* page;
    const char* tab;
    const char* full;
  } pages[] = {{makeXyPage(), "XY", "XY path"},
               {polar_, "Polar", "Polar (ballbar)"},
               {contour_, "Contour ε", "Contour error"},
               {tracking_, "Tracking", "Tracking error"},
               {effort_, "Effort", "Control effort"},
               {learning_, "Learning", "Learning curve"},
               {make3DPage(), "3-D", "3-D view"}};
  for (const auto& p : pages) {
    const int i = tabs_->addTab(p.page, p.tab);
    tabs_->setTabToolTip(i, p.full);
  }
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) {
    if (viewName() == "3d") {
      if (ensure3D() && pending3d_) {
#ifdef CONTOURLAB_HAVE_VTK
        static_cast<PathView3D*>(view3d_)->setData(toView3D(*shown3d_));
#endif
        pending3d_ = false;
      }
    } else {
      deliver(i);
    }
    emit viewChanged(viewName());
  });
}

CentralViews::~CentralViews() = default;

QWidget* CentralViews::makeXyPage() {
  auto* page = new QWidget(tabs_);
  auto* v = new QVBoxLayout(page);
  v->setContentsMargins(4, 4, 4, 0);
  auto* bar = new QHBoxLayout();
  auto* label = new QLabel("Error ×", page);
  label->setToolTip("Contour-error magnification M of the XY and 3-D views");
  magSlider_ = new QSlider(Qt::Horizontal, page);
  magSlider_->setRange(0, kMagSteps);
  // Always a real editor: a log scale over four decades needs room to be set by hand.
  magSlider_->setMinimumWidth(140);
  magSlider_->setToolTip("The actual path is drawn at nearest + M (actual - nearest): only the contour "
                         "error is magnified, the reference keeps its true scale (log scale, 1 ... 10000)");
  magSpin_ = new QDoubleSpinBox(page);
  magSpin_->setRange(1, 10000);
  magSpin_->setDecimals(0);
  magSpin_->setKeyboardTracking(false);
  magSpin_->setToolTip(magSlider_->toolTip());
  knots_ = new QCheckBox("Knot points", page);
  knots_->setToolTip("The reference position of every sampling period (seed 001 section IV)");
  auto* fit = new QPushButton("Fit view", page);
  fit->setToolTip("Fit the plot to the data (also: double-click the plot)");
  bar->addWidget(label);
  bar->addWidget(magSlider_, 1);
  bar->addWidget(magSpin_);
  bar->addSpacing(12);
  bar->addWidget(knots_);
  bar->addWidget(fit);
  v->addLayout(bar);
  xy_ = new XyPlot(page);
  v->addWidget(xy_, 1);
  connect(magSlider_, &QSlider::valueChanged, this, [this](int p) { setMagnification(posToMag(p)); });
  connect(magSpin_, &QDoubleSpinBox::valueChanged, this, [this](double m) { setMagnification(m); });
  connect(knots_, &QCheckBox::toggled, xy_, &XyPlot::setShowKnots);
  connect(fit, &QPushButton::clicked, xy_, &PlotWidget::fitView);
  setMagnification(1.0);
  return page;
}

QWidget* CentralViews::make3DPage() {
  // The 3-D view is made when its tab is first shown: VTK and OpenGL cost start-up
  // time, and platforms without OpenGL (offscreen tests) never touch them.
  page3d_ = new QWidget(tabs_);
  auto* lay = new QVBoxLayout(page3d_);
  lay->setContentsMargins(0, 0, 0, 0);
#ifdef CONTOURLAB_HAVE_VTK
  note3d_ = new QLabel("The 3-D view starts when this tab is shown.", page3d_);
#else
  note3d_ = new QLabel("The 3-D view is not built in this copy of ContourLab\n"
                       "(configure with -DCONTOURLAB_BUILD_VTK=ON).",
                       page3d_);
#endif
  note3d_->setAlignment(Qt::AlignCenter);
  lay->addWidget(note3d_);
  return page3d_;
}

bool CentralViews::ensure3D() {
#ifdef CONTOURLAB_HAVE_VTK
  if (view3d_) return true;
  QOpenGLContext probe;
  if (!probe.create()) {
    note3d_->setText("The 3-D view needs OpenGL, which this display does not offer.");
    return false;
  }
  auto* v = new PathView3D(page3d_);
  view3d_ = v;
  note3d_->hide();
  page3d_->layout()->addWidget(v);
  v->setMagnification(magnification());
  if (shown3d_) v->setData(toView3D(*shown3d_));
  pending3d_ = false;
  return true;
#else
  return false;
#endif
}

bool CentralViews::has3D() {
#ifdef CONTOURLAB_HAVE_VTK
  return true;
#else
  return false;
#endif
}

QImage CentralViews::render3D(const QSize& size) {
#ifdef CONTOURLAB_HAVE_VTK
  if (!ensure3D()) return QImage();
  if (pending3d_ && shown3d_) static_cast<PathView3D*>(view3d_)->setData(toView3D(*shown3d_));
  pending3d_ = false;
  return static_cast<PathView3D*>(view3d_)->renderImage(size);
#else
  (void)size;
  return QImage();
#endif
}

void CentralViews::setStale(const QString& why) {
  stale_ = why;
  for (PlotWidget* p : std::initializer_list<PlotWidget*>{xy_, polar_, contour_, tracking_, effort_, learning_})
    p->setStaleNote(why);
}

void CentralViews::setBanner(const QString& text, bool error) {
  banner_->setText(text);
  banner_->setStyleSheet(error ? "QLabel { background: #fdecee; color: #b00020; border-bottom: 1px solid #e3a1aa; }"
                               : "QLabel { background: #fff8e1; color: #5d4300; border-bottom: 1px solid #e6d7a3; }");
  banner_->setVisible(!text.isEmpty());
}

QString CentralViews::banner() const { return !banner_->isHidden() ? banner_->text() : QString(); }

ReportPlots CentralViews::reportPlots() const {
  deliverAll();
  return {xy_, polar_, contour_, tracking_, learning_};
}

void CentralViews::setResult(const RunOutputPtr& out) {
  setStale(QString());
  // Live tuning pays only for the view on screen: the other tabs take the result
  // when they are shown (or exported), not on every edit.
  latest_ = out;
  for (bool& p : pending_) p = true;
  deliver(tabs_->currentIndex());
#ifdef CONTOURLAB_HAVE_VTK
  if (!out) return;
  shown3d_ = out;
  pending3d_ = true;
  if (view3d_ && viewName() == "3d") {
    static_cast<PathView3D*>(view3d_)->setData(toView3D(*out));
    pending3d_ = false;
  }
#endif
}

void CentralViews::setOverlay(const OverlayPtr& overlay) {
  if (overlay == overlay_) return;
  overlay_ = overlay;
  // The views that draw it take it now (the one on screen) or when shown.
  for (int i : {0, 1, 2, 3}) pending_[i] = true;
  deliver(tabs_->currentIndex());
}

void CentralViews::deliver(int i) const {
  if (i < 0 || i >= 6 || !pending_[i]) return;
  pending_[i] = false;
  switch (i) {
    case 0:
      xy_->setSimulatedOverlay(overlay_ ? overlay_->simulated : nullptr);
      xy_->setResult(latest_);
      break;
    case 1: polar_->setResult(latest_, overlay_); break;
    case 2: contour_->setResult(latest_, overlay_); break;
    case 3: tracking_->setResult(latest_, overlay_); break;
    case 4: effort_->setResult(latest_); break;
    case 5: learning_->setResult(latest_); break;
    default: break;
  }
}

void CentralViews::deliverAll() const {
  for (int i = 0; i < 6; ++i) deliver(i);
}

XyPlot* CentralViews::xy() const {
  deliver(0);
  return xy_;
}
PolarPlot* CentralViews::polar() const {
  deliver(1);
  return polar_;
}
ContourErrorPlot* CentralViews::contour() const {
  deliver(2);
  return contour_;
}
TrackingPlot* CentralViews::tracking() const {
  deliver(3);
  return tracking_;
}
LearningPlot* CentralViews::learning() const {
  deliver(5);
  return learning_;
}

QStringList CentralViews::viewNames() { return kViews; }

bool CentralViews::setView(const QString& name) {
  const int i = kViews.indexOf(name.toLower());
  if (i < 0) return false;
  tabs_->setCurrentIndex(i);
  return true;
}

QString CentralViews::viewName() const {
  const int i = tabs_->currentIndex();
  return i >= 0 && i < kViews.size() ? kViews[i] : QString();
}

void CentralViews::setMagnification(double m) {
  m = std::clamp(m, 1.0, 10000.0);
  {
    const QSignalBlocker a(magSlider_), b(magSpin_);
    magSlider_->setValue(magToPos(m));
    magSpin_->setValue(m);
  }
  if (m == xy_->magnification()) return;
  xy_->setMagnification(m);
#ifdef CONTOURLAB_HAVE_VTK
  if (view3d_) static_cast<PathView3D*>(view3d_)->setMagnification(m);
#endif
  emit magnificationChanged(m);
}

double CentralViews::magnification() const { return xy_->magnification(); }

std::vector<PlotWidget*> CentralViews::plots() const {
  deliverAll();
  return {xy_, polar_, contour_, tracking_, effort_, learning_};
}

PlotWidget* CentralViews::currentPlot() const {
  const int i = tabs_->currentIndex();
  deliver(i);
  const auto p = plots();
  return i >= 0 && i < static_cast<int>(p.size()) ? p[static_cast<std::size_t>(i)] : nullptr;
}

QWidget* CentralViews::currentView() const { return tabs_->currentWidget(); }

}  // namespace cl::gui
