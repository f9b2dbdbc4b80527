#include "scene.h"

#include "colormap.h"

#include <vtkActor.h>
#include <vtkAxisActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeAxesActor.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkViewport.h>
#include <vtkWindow.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace cl::gui::view3d {

namespace {

constexpr double kInk[3] = {0.12, 0.13, 0.18};       // text and axes
constexpr double kGrid[3] = {0.78, 0.80, 0.84};      // grid lines
// Shortest on-screen axis that gets tick labels (five labels of 13 px text).
constexpr double kMinLabelPx = 110.0;
constexpr double kReference[3] = {0.20, 0.20, 0.24}; // the programmed path
constexpr double kBgBottom[3] = {1.0, 1.0, 1.0};
constexpr double kBgTop[3] = {0.86, 0.89, 0.94};

// vtkCubeAxesActor's 2-D mode (crisp screen-size text) places axis titles for a flat
// XY plot only: a Z title covers its tick labels and in the XZ / YZ views titles land
// on the axis line. This subclass leaves the parent's titles empty and draws the three
// titles itself, beside the outermost edge of each axis, past its tick labels.
class CubeAxes final : public vtkCubeAxesActor {
 public:
  static CubeAxes* New();
  vtkTypeMacro(CubeAxes, vtkCubeAxesActor)

  vtkTextProperty* titleProperty(int axis) { return titles_[axis]->GetTextProperty(); }
  void setTitle(int axis, const char* text) { titles_[axis]->SetInput(text); }

  int RenderOpaqueGeometry(vtkViewport* vp) override {
    const int n = Superclass::RenderOpaqueGeometry(vp);
    for (int k = 0; k < 3; ++k) {
      shown_[k] = placeTitle(vp, k);
      if (shown_[k]) {
        titles_[k]->RenderOpaqueGeometry(vp);
      }
    }
    return n;
  }
  int RenderOverlay(vtkViewport* vp) override {
    int n = Superclass::RenderOverlay(vp);
    for (int k = 0; k < 3; ++k) {
      n += shown_[k] ? titles_[k]->RenderOverlay(vp) : 0;
    }
    return n;
  }
  void ReleaseGraphicsResources(vtkWindow* w) override {
    for (auto& t : titles_) {
      t->ReleaseGraphicsResources(w);
    }
    Superclass::ReleaseGraphicsResources(w);
  }

 protected:
  CubeAxes() {
    for (auto& t : titles_) {
      t->GetTextProperty()->SetJustificationToCentered();
      t->GetTextProperty()->SetVerticalJustificationToCentered();
    }
  }
  ~CubeAxes() override = default;

 private:
  static void toDisplay(vtkViewport* vp, const double* w, double* d) {
    vp->SetWorldPoint(w[0], w[1], w[2], 1.0);
    vp->WorldToDisplay();
    const double* p = vp->GetDisplayPoint();
    d[0] = p[0];
    d[1] = p[1];
  }

  bool placeTitle(vtkViewport* vp, int k) {
    const bool visible = k == 0 ? GetXAxisVisibility() : k == 1 ? GetYAxisVisibility()
                                                                : GetZAxisVisibility();
    if (!GetVisibility() || !visible) {
      return false;
    }
    vtkAxisActor** axes = k == 0 ? XAxes : k == 1 ? YAxes : ZAxes;
    const double centre[3] = {(Bounds[0] + Bounds[1]) / 2, (Bounds[2] + Bounds[3]) / 2,
                              (Bounds[4] + Bounds[5]) / 2};
    double c[2];
    toDisplay(vp, centre, c);
    // The outermost of the four parallel edges (ties: the lower, then the left one),
    // which is where the parent puts the tick labels in the preset views.
    double best = -std::numeric_limits<double>::infinity();
    double mx = 0, my = 0, ux = 1, uy = 0, nx = 0, ny = -1;
    for (int i = 0; i < NUMBER_OF_ALIGNED_AXIS; ++i) {
      double a[2], b[2];
      toDisplay(vp, axes[i]->GetPoint1(), a);
      toDisplay(vp, axes[i]->GetPoint2(), b);
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      if (len < 20.0) {
        return false;  // seen end-on: no room for a title
      }
      const double ex = (b[0] - a[0]) / len, ey = (b[1] - a[1]) / len;
      const double cx = (a[0] + b[0]) / 2, cy = (a[1] + b[1]) / 2;
      double px = -ey, py = ex;
      if ((cx - c[0]) * px + (cy - c[1]) * py < 0) {
        px = -px;
        py = -py;
      }
      const double score = (cx - c[0]) * px + (cy - c[1]) * py - 0.01 * (cy + cx);
      if (score > best) {
        best = score;
        mx = cx;
        my = cy;
        ux = ex;
        uy = ey;
        nx = px;
        ny = py;
      }
    }
    // Tick labels are about one text line deep beside a horizontal edge and a few
    // digits wide beside a vertical one.
    const double clear = 36.0 + 30.0 * std::abs(nx);
    titles_[k]->SetDisplayPosition(static_cast<int>(mx + clear * nx),
                                   static_cast<int>(my + clear * ny));
    double angle = std::atan2(uy, ux) * 180.0 / 3.14159265358979323846;
    if (angle > 90.5) {
      angle -= 180.0;
    } else if (angle < -89.5) {
      angle += 180.0;
    }
    titles_[k]->GetTextProperty()->SetOrientation(angle);
    return true;
  }

  vtkNew<vtkTextActor> titles_[3];
  bool shown_[3] = {false, false, false};
};
vtkStandardNewMacro(CubeAxes);

// One polyline held in VTK arrays that keep their storage between updates.
struct PolylineData {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;

  PolylineData() {
    points->SetDataTypeToDouble();
    poly->SetPoints(points);
    poly->SetLines(lines);
  }

  void set(const PolylineOut& src) {
    const auto n = static_cast<vtkIdType>(src.size());
    points->SetNumberOfPoints(n);
    auto* data = vtkDoubleArray::SafeDownCast(points->GetData());
    if (n > 0) {
      std::memcpy(data->GetPointer(0), src.xyz.data(), sizeof(double) * src.xyz.size());
    }
    points->Modified();
    // One polyline cell 0, 1, ..., n-1 (none when there is nothing to connect).
    const vtkIdType cells = n >= 2 ? 1 : 0;
    offsets->SetNumberOfValues(cells + 1);
    offsets->SetValue(0, 0);
    if (cells == 1) {
      offsets->SetValue(1, n);
    }
    connectivity->SetNumberOfValues(cells == 1 ? n : 0);
    vtkIdType* c = connectivity->GetPointer(0);
    for (vtkIdType i = 0; cells == 1 && i < n; ++i) {
      c[i] = i;
    }
    lines->SetData(offsets, connectivity);
    poly->Modified();
  }
};

void styleText(vtkTextProperty* p, int size, bool bold) {
  p->SetColor(kInk[0], kInk[1], kInk[2]);
  p->SetFontFamilyToArial();
  p->SetFontSize(size);
  p->SetBold(bold);
  p->SetItalic(false);
  p->SetShadow(false);
}

void fillLookupTable(vtkLookupTable* lut) {
  lut->SetNumberOfTableValues(kColourSteps);
  for (int i = 0; i < kColourSteps; ++i) {
    const Rgb c = errorColour(static_cast<double>(i) / (kColourSteps - 1));
    lut->SetTableValue(i, c.r, c.g, c.b, 1.0);
  }
  lut->Build();
}

}  // namespace

// Renderer and props of one render window.
struct ViewProps {
  vtkRenderWindow* window = nullptr;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> refMapper;
  vtkNew<vtkPolyDataMapper> tubeMapper;
  vtkNew<vtkActor> refActor;
  vtkNew<vtkActor> tubeActor;
  vtkNew<CubeAxes> axes;
  vtkNew<vtkScalarBarActor> bar;
};

struct Scene::Impl {
  PolylineData ref;
  PolylineData act;
  vtkNew<vtkDoubleArray> actError;
  vtkNew<vtkTubeFilter> tube;
  vtkNew<vtkLookupTable> lutMm;   // maps the error in mm (the tube's scalars)
  vtkNew<vtkLookupTable> lutBar;  // same colours, range in the unit the bar shows
  vtkNew<vtkCamera> camera;
  std::vector<std::unique_ptr<ViewProps>> views;
  Bounds bounds{-1, 1, -1, 1, -1, 1};
  bool micrometres = true;
  double errMax = 0.0;

  Impl() {
    actError->SetName("contour_error_mm");
    act.poly->GetPointData()->SetScalars(actError);
    tube->SetInputData(act.poly);
    tube->SetNumberOfSides(12);
    tube->SetCapping(true);
    tube->SetVaryRadiusToVaryRadiusOff();
    tube->SetRadius(0.1);
    fillLookupTable(lutMm);
    fillLookupTable(lutBar);
    camera->ParallelProjectionOn();
  }

  void build(ViewProps& v) {
    v.renderer->SetActiveCamera(camera);
    v.renderer->GradientBackgroundOn();
    v.renderer->SetBackground(kBgBottom[0], kBgBottom[1], kBgBottom[2]);
    v.renderer->SetBackground2(kBgTop[0], kBgTop[1], kBgTop[2]);

    v.refMapper->SetInputData(ref.poly);
    v.refMapper->ScalarVisibilityOff();
    v.refActor->SetMapper(v.refMapper);
    auto* rp = v.refActor->GetProperty();
    rp->SetColor(kReference[0], kReference[1], kReference[2]);
    rp->SetLineWidth(1.5F);
    rp->LightingOff();

    v.tubeMapper->SetInputConnection(tube->GetOutputPort());
    v.tubeMapper->ScalarVisibilityOn();
    v.tubeMapper->SetScalarModeToUsePointData();
    v.tubeMapper->SetLookupTable(lutMm);
    v.tubeMapper->UseLookupTableScalarRangeOn();
    v.tubeMapper->InterpolateScalarsBeforeMappingOn();
    v.tubeActor->SetMapper(v.tubeMapper);
    auto* tp = v.tubeActor->GetProperty();
    tp->SetAmbient(0.35);
    tp->SetDiffuse(0.65);
    tp->SetSpecular(0.15);
    tp->SetSpecularPower(30);

    auto& ax = *v.axes;
    ax.SetCamera(camera);
    ax.SetXTitle("");
    ax.SetYTitle("");
    ax.SetZTitle("");
    ax.SetXUnits("");
    ax.SetYUnits("");
    ax.SetZUnits("");
    ax.setTitle(0, "X (mm)");
    ax.setTitle(1, "Y (mm)");
    ax.setTitle(2, "Z (mm)");
    ax.SetFlyModeToOuterEdges();
    ax.SetGridLineLocation(vtkCubeAxesActor::VTK_GRID_LINES_FURTHEST);
    ax.DrawXGridlinesOn();
    ax.DrawYGridlinesOn();
    ax.DrawZGridlinesOn();
    ax.XAxisMinorTickVisibilityOff();
    ax.YAxisMinorTickVisibilityOff();
    ax.ZAxisMinorTickVisibilityOff();
    ax.SetTickLocationToOutside();
    ax.SetUse2DMode(1);
    for (int i = 0; i < 3; ++i) {
      styleText(ax.GetTitleTextProperty(i), 15, true);
      styleText(ax.GetLabelTextProperty(i), 13, false);
      styleText(ax.titleProperty(i), 15, true);
    }
    for (vtkProperty* p : {ax.GetXAxesLinesProperty(), ax.GetYAxesLinesProperty(),
                           ax.GetZAxesLinesProperty()}) {
      p->SetColor(kInk[0], kInk[1], kInk[2]);
    }
    for (vtkProperty* p : {ax.GetXAxesGridlinesProperty(), ax.GetYAxesGridlinesProperty(),
                           ax.GetZAxesGridlinesProperty()}) {
      p->SetColor(kGrid[0], kGrid[1], kGrid[2]);
    }

    auto& bar = *v.bar;
    bar.SetLookupTable(lutBar);
    bar.SetNumberOfLabels(5);
    bar.SetLabelFormat("%.3g");
    bar.SetOrientationToVertical();
    bar.GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    bar.GetPositionCoordinate()->SetValue(0.85, 0.10);
    bar.SetWidth(0.14);
    bar.SetHeight(0.78);
    bar.SetBarRatio(0.16);
    bar.SetUnconstrainedFontSize(true);
    styleText(bar.GetTitleTextProperty(), 13, true);
    styleText(bar.GetLabelTextProperty(), 13, false);

    v.renderer->AddActor(v.axes);
    v.renderer->AddActor(v.refActor);
    v.renderer->AddActor(v.tubeActor);
    v.renderer->AddViewProp(v.bar);
    apply(v);
  }

  // Settings that change at run time.
  void apply(ViewProps& v) const {
    const bool any = ref.poly->GetNumberOfPoints() >= 2 || act.poly->GetNumberOfPoints() >= 2;
    v.axes->SetVisibility(any);
    v.axes->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
    v.refActor->SetVisibility(ref.poly->GetNumberOfPoints() >= 2);
    v.tubeActor->SetVisibility(act.poly->GetNumberOfPoints() >= 2);
    v.bar->SetTitle(micrometres ? "contour error (\xC2\xB5m)" : "contour error (mm)");
    v.bar->SetVisibility(act.poly->GetNumberOfPoints() >= 2);
  }

  void applyAll() {
    for (auto& v : views) {
      apply(*v);
    }
  }
};

Scene::Scene() : d_(std::make_unique<Impl>()) {}

Scene::~Scene() {
  for (auto& v : d_->views) {
    if (v->window != nullptr) {
      v->window->RemoveRenderer(v->renderer);
    }
  }
}

void Scene::attach(vtkRenderWindow* win) {
  auto v = std::make_unique<ViewProps>();
  v->window = win;
  d_->build(*v);
  win->AddRenderer(v->renderer);
  d_->views.push_back(std::move(v));
}

void Scene::detach(vtkRenderWindow* win) {
  auto& views = d_->views;
  for (auto it = views.begin(); it != views.end();) {
    if ((*it)->window == win) {
      win->RemoveRenderer((*it)->renderer);
      it = views.erase(it);
    } else {
      ++it;
    }
  }
}

void Scene::setGeometry(const PolylineOut& ref, const PolylineOut& act, double tubeRadius) {
  d_->ref.set(ref);
  d_->act.set(act);
  auto& err = *d_->actError;
  err.SetNumberOfValues(static_cast<vtkIdType>(act.value.size()));
  std::copy(act.value.begin(), act.value.end(), err.GetPointer(0));
  err.Modified();
  setTubeRadius(tubeRadius);
  d_->applyAll();
}

void Scene::setTubeRadius(double r) { d_->tube->SetRadius(std::max(r, 1e-9)); }

void Scene::setErrorScale(double maxMm, bool micrometres) {
  // A run without error still needs a range for the colour scale.
  const double top = maxMm > 0 ? maxMm : 1e-6;
  d_->errMax = maxMm;
  d_->micrometres = micrometres;
  d_->lutMm->SetTableRange(0.0, top);
  d_->lutBar->SetTableRange(0.0, micrometres ? 1000.0 * top : top);
  d_->applyAll();
}

void Scene::setBounds(const Bounds& b) {
  d_->bounds = b;
  d_->applyAll();
}

CameraPose Scene::pose() const {
  CameraPose p;
  d_->camera->GetPosition(p.position.data());
  d_->camera->GetFocalPoint(p.focal.data());
  d_->camera->GetViewUp(p.up.data());
  p.parallelScale = d_->camera->GetParallelScale();
  return p;
}

void Scene::setPose(const CameraPose& p) {
  auto& cam = *d_->camera;
  cam.SetFocalPoint(p.focal.data());
  cam.SetPosition(p.position.data());
  cam.SetViewUp(p.up.data());
  cam.OrthogonalizeViewUp();
  cam.SetParallelScale(p.parallelScale);
}

void Scene::prepareRender() {
  // Clip against the axes box too, so that labels and grid are never cut.
  const Bounds& b = d_->bounds;
  double box[6] = {b[0], b[1], b[2], b[3], b[4], b[5]};
  for (int k = 0; k < 3; ++k) {
    const double pad = 0.6 * (box[2 * k + 1] - box[2 * k]) + 1e-6;
    box[2 * k] -= pad;
    box[2 * k + 1] += pad;
  }
  // An axis seen end-on would pile its labels on one spot: hide it in that view.
  double dir[3];
  d_->camera->GetDirectionOfProjection(dir);
  for (auto& v : d_->views) {
    // (Labels too: the 2-D mode draws them even for a hidden axis.)
    // A flat (2-D) path has a box only a sliver high: its Z ticks would pile up on
    // one corner, so the Z axis is hidden as if seen end-on.
    const double wide = std::max(b[1] - b[0], b[3] - b[2]);
    const bool flat = b[5] - b[4] < 0.05 * wide;
    const bool sx = std::abs(dir[0]) < 0.97, sy = std::abs(dir[1]) < 0.97,
               sz = std::abs(dir[2]) < 0.97 && !flat;
    v->axes->SetXAxisVisibility(sx);
    v->axes->SetYAxisVisibility(sy);
    v->axes->SetZAxisVisibility(sz);
    // An axis foreshortened to a short stub (the Z axis of a helix seen from
    // above) would stack its five labels into an unreadable pile: labels only on
    // axes that are at least kMinLabelPx long on the screen.
    const int* size = v->renderer->GetSize();
    const double pxPerMm = std::max(size[1], 1) / (2.0 * std::max(d_->camera->GetParallelScale(), 1e-12));
    bool labelled[3];
    for (int k = 0; k < 3; ++k) {
      const double along = std::sqrt(std::max(0.0, 1.0 - dir[k] * dir[k]));
      labelled[k] = (b[2 * k + 1] - b[2 * k]) * along * pxPerMm >= kMinLabelPx;
    }
    v->axes->SetXAxisLabelVisibility(sx && labelled[0]);
    v->axes->SetYAxisLabelVisibility(sy && labelled[1]);
    v->axes->SetZAxisLabelVisibility(sz && labelled[2]);
    v->renderer->ResetCameraClippingRange(box);
    // The scalar bar keeps a fixed width in pixels at the right edge, so that its title
    // fits in narrow views too.
    const double w = std::max(size[0], 1);
    const double s = std::max(1.0, size[1] / 1000.0);
    v->bar->GetPositionCoordinate()->SetValue(std::max(0.5, 1.0 - 160.0 * s / w), 0.10);
    v->bar->SetWidth(std::min(0.5, 150.0 * s / w));
  }
}

std::size_t Scene::tubeInputPoints() const {
  return static_cast<std::size_t>(d_->act.poly->GetNumberOfPoints());
}

std::size_t Scene::referencePoints() const {
  return static_cast<std::size_t>(d_->ref.poly->GetNumberOfPoints());
}

}  // namespace cl::gui::view3d
