// Cost per sample of each contour-error model (issue 3 targets: tangent, circle,
// velocity <= 20 ns; knot_point <= 50 ns amortised; parametric <= 1 us on a
// NURBS). The counter "ns_per_sample" is what to read.
//
// Batch: runBatch() over a recorded run (compare_estimators). Loop: one virtual
// update() per sample, as the simulation calls the model that drives a contour
// controller.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "estimate/contour_estimator.h"
#include "geometry/curves.h"

namespace {

using cl::Vec3;

// A lagging, wandering tool on a path: N samples at 62 mm/s, T = 1 ms.
struct Recorded {
  std::unique_ptr<cl::geo::Curve> curve;
  std::vector<double> t, ref[3], vel[3], acc[3], u, pos[3];
  std::vector<Vec3> knots;
  std::vector<double> knotU;
  std::vector<cl::SampleState> samples;
  cl::TraceView view;
  cl::EstimatorContext ctx;

  Recorded(std::unique_ptr<cl::geo::Curve> c, int naxes) : curve(std::move(c)) {
    const double T = 1e-3, feed = 62.0;
    const int n = static_cast<int>(std::floor(curve->length() / (feed * T)));
    for (int k = 0; k < n; ++k) {
      const double s = feed * k * T;
      const double uRef = curve->paramAt(s);
      const Vec3 r = curve->point(uRef), tr = curve->tangent(uRef);
      const double sTool = std::max(0.0, s - 1.24);
      const double uTool = curve->paramAt(sTool);
      const Vec3 tt = curve->tangent(uTool);
      Vec3 p = curve->point(uTool) + 0.01 * std::sin(k / 40.0) * Vec3(-tt.y(), tt.x(), 0.0);
      if (naxes == 3) p.z() += 0.005 * std::cos(k / 30.0);
      t.push_back(k * T);
      u.push_back(uRef);
      knots.push_back(r);
      knotU.push_back(uRef);
      for (int a = 0; a < 3; ++a) {
        ref[a].push_back(r[a]);
        vel[a].push_back(feed * tr[a]);
        acc[a].push_back(0.0);
        pos[a].push_back(p[a]);
      }
    }
    view.n = t.size();
    view.naxes = naxes;
    view.T = T;
    view.t = t.data();
    view.refU = u.data();
    for (int a = 0; a < naxes; ++a) {
      view.ref[a] = ref[a].data();
      view.refVel[a] = vel[a].data();
      view.refAcc[a] = acc[a].data();
      view.pos[a] = pos[a].data();
    }
    for (std::size_t k = 0; k < view.n; ++k) samples.push_back(view.sample(k));
    ctx.curve = curve.get();
    ctx.T = T;
    ctx.naxes = naxes;
    ctx.knots = &knots;
    ctx.knotU = &knotU;
  }
};

const Recorded& circle() {
  static const Recorded r(cl::geo::makeArc({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 10.0, 0.0,
                                            2 * std::numbers::pi, 0.0}),
                          2);
  return r;
}

// A cubic NURBS: a free-form S curve through 3-D space, 7 control points.
const Recorded& nurbs() {
  static const Recorded r(cl::geo::makeNurbs(3,
                                             {Vec3(0, 0, 0), Vec3(10, 15, 2), Vec3(25, -10, 4), Vec3(40, 20, 3),
                                              Vec3(55, -5, 0), Vec3(70, 10, -2), Vec3(80, 0, 0)},
                                             {1, 0.8, 1.5, 1, 0.7, 1.2, 1},
                                             {0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1}),
                          3);
  return r;
}

std::unique_ptr<cl::ContourEstimator> make(const std::string& name) {
  const cl::ModelDesc* d = cl::findModel(cl::estimatorDescs(), name);
  return cl::makeEstimator(cl::ModelConfig{name, cl::defaultValues(*d)});
}

void perSample(benchmark::State& state, std::size_t n) {
  state.counters["ns_per_sample"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void batch(benchmark::State& state, const Recorded& rec, const std::string& name) {
  auto est = make(name);
  std::vector<double> eps;
  for (auto _ : state) {
    est->reset(rec.ctx);
    est->runBatch(rec.view, eps);
    benchmark::DoNotOptimize(eps.data());
  }
  perSample(state, rec.view.n);
}

void loop(benchmark::State& state, const Recorded& rec, const std::string& name) {
  auto est = make(name);
  for (auto _ : state) {
    est->reset(rec.ctx);
    double sum = 0;
    for (const auto& s : rec.samples) sum += est->update(s).eps;
    benchmark::DoNotOptimize(sum);
  }
  perSample(state, rec.samples.size());
}

}  // namespace

#define CL_ESTIMATOR_BENCH(model, path)                                                          \
  static void BM_Estimator_Batch_##model##_##path(benchmark::State& st) { batch(st, path(), #model); } \
  BENCHMARK(BM_Estimator_Batch_##model##_##path);                                                \
  static void BM_Estimator_Loop_##model##_##path(benchmark::State& st) { loop(st, path(), #model); }   \
  BENCHMARK(BM_Estimator_Loop_##model##_##path);

CL_ESTIMATOR_BENCH(tangent, circle)
CL_ESTIMATOR_BENCH(circle, circle)
CL_ESTIMATOR_BENCH(velocity, circle)
CL_ESTIMATOR_BENCH(vector_estimate, circle)
CL_ESTIMATOR_BENCH(knot_point, circle)
CL_ESTIMATOR_BENCH(parametric, circle)
CL_ESTIMATOR_BENCH(tangent, nurbs)
CL_ESTIMATOR_BENCH(vector_estimate, nurbs)
CL_ESTIMATOR_BENCH(knot_point, nurbs)
CL_ESTIMATOR_BENCH(parametric, nurbs)
