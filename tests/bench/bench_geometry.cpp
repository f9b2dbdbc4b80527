// Geometry: exact nearest point, tracked along a run (NearestTracker) and cold
// (global nearest), on the path types the simulation meets; building and
// tracking 1,000,000-piece G-code-like composites and polylines.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "geometry/curves.h"

namespace {

using cl::geo::ArcSpec;
using cl::geo::Curve;
using cl::geo::NearestTracker;
using cl::geo::Vec3;

constexpr double kPi = 3.14159265358979323846;

// Tool positions of a servo run: every `step` mm of arc length, lagging 0.05 mm
// and 5 um of noise across the path (the size of real contour errors).
std::vector<Vec3> runAlong(const Curve& c, double step, std::size_t maxSamples, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 0.005);
  std::vector<Vec3> out;
  double L = c.length();
  for (double s = 0; s <= L && out.size() < maxSamples; s += step) {
    Vec3 p = c.point(c.paramAt(std::max(0.0, s - 0.05)));
    out.push_back(p + Vec3(n(rng), n(rng), c.dim() == 3 ? n(rng) : 0.0));
  }
  return out;
}

std::vector<Vec3> randomAround(const Curve& c, std::size_t count, double grow) {
  std::mt19937 rng(2);
  Vec3 lo, hi;
  c.bounds(lo, hi);
  Vec3 size = hi - lo + Vec3::Constant(1.0);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(lo - grow * size + (1 + 2 * grow) * Vec3(u(rng) * size.x(), u(rng) * size.y(), u(rng) * size.z()));
  return out;
}

void tracked(benchmark::State& state, const Curve& c, const std::vector<Vec3>& run) {
  NearestTracker t(c);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t(run[i]));
    if (++i == run.size()) {
      i = 0;
      t.reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void cold(benchmark::State& state, const Curve& c, const std::vector<Vec3>& qs) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.nearest(qs[i]));
    if (++i == qs.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

// ------------------------------------------------------------------ curves

std::unique_ptr<Curve> polyline10k() {
  std::vector<Vec3> p;  // a spiral of 10,000 segments: the path comes back near itself every turn
  for (int i = 0; i <= 10000; ++i) {
    double a = i * 0.01;
    p.emplace_back((20 + 0.5 * a) * std::cos(a), (20 + 0.5 * a) * std::sin(a), 0.0);
  }
  return cl::geo::makePolyline(p);
}

std::unique_ptr<Curve> nurbs200() {
  std::vector<Vec3> p;
  std::vector<double> w;
  for (int i = 0; i < 200; ++i) {
    double a = 2 * kPi * i / 199.0;
    double r = 50 + 8 * std::sin(7 * a);
    p.emplace_back(r * std::cos(a), r * std::sin(a), 2 * std::sin(3 * a));
    w.push_back(1.0 + 0.3 * std::sin(5 * a) * std::sin(5 * a));
  }
  return cl::geo::makeNurbs(3, p, w, {});
}

std::unique_ptr<Curve> circle() {
  ArcSpec s;
  s.center = {5, -3, 0};
  s.radius = 25;
  s.sweep = 2 * kPi;
  return cl::geo::makeArc(s);
}

std::unique_ptr<Curve> helix() {
  ArcSpec s;
  s.radius = 10;
  s.sweep = 2 * kPi * 20;
  s.rise = 20 * 0.8;
  return cl::geo::makeArc(s);
}

// G-code-like serpentine: rows of 0.1 mm moves, lines alternating with shallow
// arcs (G1/G2/G3), joined by semicircles; `pieces` moves in all.
std::vector<std::unique_ptr<Curve>> gcodeMoves(std::size_t pieces) {
  std::vector<std::unique_ptr<Curve>> parts;
  parts.reserve(pieces);
  const std::size_t perRow = 1000;
  Vec3 a(0, 0, 0);
  double dir = 1.0, y = 0.0;
  for (std::size_t i = 0; parts.size() < pieces; ++i) {
    if (i % (perRow + 1) == perRow) {  // semicircle up to the next row
      ArcSpec s;
      s.center = a + Vec3(0, 0.5, 0);
      s.radius = 0.5;
      s.start = -kPi / 2;
      s.sweep = dir * kPi;
      parts.push_back(cl::geo::makeArc(s));
      y += 1.0;
      a = Vec3(a.x(), y, 0);
      dir = -dir;
      continue;
    }
    Vec3 b = a + Vec3(dir * 0.1, 0, 0);
    if (i % 2 == 0) {
      parts.push_back(cl::geo::makeLine(a, b));
    } else {  // arc of 20 degrees through a and b, bulging alternately
      double sweep = (i % 4 == 1 ? 1 : -1) * 20 * kPi / 180, half = std::fabs(sweep) / 2;
      double r = 0.05 / std::sin(half);
      Vec3 chord = (b - a) / 0.1, left(-chord.y(), chord.x(), 0);
      Vec3 c = 0.5 * (a + b) + (sweep > 0 ? 1 : -1) * r * std::cos(half) * left;
      ArcSpec s;
      s.center = c;
      s.radius = r;
      s.start = std::atan2(a.y() - c.y(), a.x() - c.x());
      s.sweep = sweep;
      parts.push_back(cl::geo::makeArc(s));
    }
    a = b;
  }
  return parts;
}

std::unique_ptr<Curve> gcodeLike(std::size_t pieces) { return cl::geo::makeComposite(gcodeMoves(pieces), {}, 1e-6); }

std::unique_ptr<Curve> polyline1M() {
  std::vector<Vec3> p;
  p.reserve(1000001);
  for (int i = 0; i <= 1000000; ++i) {  // serpentine rows of 1000 points
    int row = i / 1000, k = i % 1000;
    double x = (row % 2 ? 999 - k : k) * 0.1;
    p.emplace_back(x + 0.01 * std::sin(i * 0.1), row * 1.0 + 0.001 * k, 0.0);
  }
  return cl::geo::makePolyline(p);
}

// ------------------------------------------------------------------ benchmarks

void BM_GeoTrackPolyline10k(benchmark::State& st) {
  static auto c = polyline10k();
  static auto run = runAlong(*c, 0.06, 200000);
  tracked(st, *c, run);
}
BENCHMARK(BM_GeoTrackPolyline10k);

void BM_GeoTrackNurbs200(benchmark::State& st) {
  static auto c = nurbs200();
  static auto run = runAlong(*c, 0.06, 200000);
  tracked(st, *c, run);
}
BENCHMARK(BM_GeoTrackNurbs200);

void BM_GeoTrackCircle(benchmark::State& st) {
  static auto c = circle();
  static auto run = runAlong(*c, 0.06, 200000);
  tracked(st, *c, run);
}
BENCHMARK(BM_GeoTrackCircle);

void BM_GeoTrackHelix20Turns(benchmark::State& st) {
  static auto c = helix();
  static auto run = runAlong(*c, 0.06, 200000);
  tracked(st, *c, run);
}
BENCHMARK(BM_GeoTrackHelix20Turns);

void BM_GeoColdPolyline10k(benchmark::State& st) {
  static auto c = polyline10k();
  static auto qs = randomAround(*c, 10000, 0.2);
  cold(st, *c, qs);
}
BENCHMARK(BM_GeoColdPolyline10k);

void BM_GeoColdNurbs200(benchmark::State& st) {
  static auto c = nurbs200();
  static auto qs = randomAround(*c, 10000, 0.2);
  cold(st, *c, qs);
}
BENCHMARK(BM_GeoColdNurbs200);

void BM_GeoColdCircle(benchmark::State& st) {
  static auto c = circle();
  static auto qs = randomAround(*c, 10000, 0.2);
  cold(st, *c, qs);
}
BENCHMARK(BM_GeoColdCircle);

void BM_GeoColdHelix20Turns(benchmark::State& st) {
  static auto c = helix();
  static auto qs = randomAround(*c, 10000, 0.2);
  cold(st, *c, qs);
}
BENCHMARK(BM_GeoColdHelix20Turns);

// Arc length and its inverse where there is no closed form (interpolators ask
// for paramAt every sample when the feed is exact along arc length).
void BM_GeoParamAtNurbs200(benchmark::State& st) {
  static auto c = nurbs200();
  std::size_t i = 0;
  double L = c->length();
  for (auto _ : st) {
    benchmark::DoNotOptimize(c->paramAt(L * static_cast<double>(i % 10007) / 10007.0));
    ++i;
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_GeoParamAtNurbs200);

void BM_GeoLengthAtNurbs200(benchmark::State& st) {
  static auto c = nurbs200();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(c->lengthAt(static_cast<double>(i % 10007) / 10007.0));
    ++i;
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_GeoLengthAtNurbs200);

// Build time of a 1,000,000-move program; "heap_MB" is the heap held by the
// finished composite (pieces and search structure together).
void BM_GeoBuildComposite1M(benchmark::State& st) {
  double mb = 0;
  for (auto _ : st) {
    std::size_t before = mallinfo2().uordblks;
    auto c = gcodeLike(1000000);
    mb = static_cast<double>(mallinfo2().uordblks - before) / (1024.0 * 1024.0);
    benchmark::DoNotOptimize(c);
    st.PauseTiming();
    c.reset();
    st.ResumeTiming();
  }
  st.counters["heap_MB"] = mb;
}
BENCHMARK(BM_GeoBuildComposite1M)->Unit(benchmark::kMillisecond)->Iterations(3);

// makeComposite alone (gap checks, lengths, boxes, tree) on 1,000,000 ready moves
// with their G-code line numbers; "tree_MB" is what it adds to the pieces.
void BM_GeoMakeComposite1M(benchmark::State& st) {
  double mb = 0;
  for (auto _ : st) {
    st.PauseTiming();
    auto moves = gcodeMoves(1000000);
    std::vector<cl::geo::SegmentInfo> info(moves.size());
    for (std::size_t i = 0; i < info.size(); ++i) info[i].sourceLine = static_cast<int>(i + 1);
    std::size_t before = mallinfo2().uordblks;
    st.ResumeTiming();
    auto c = cl::geo::makeComposite(std::move(moves), std::move(info), 1e-6);
    st.PauseTiming();
    mb = static_cast<double>(mallinfo2().uordblks - before) / (1024.0 * 1024.0);
    c.reset();
    st.ResumeTiming();
  }
  st.counters["tree_MB"] = mb;
}
BENCHMARK(BM_GeoMakeComposite1M)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_GeoTrackComposite1M(benchmark::State& st) {
  static auto c = gcodeLike(1000000);
  static auto run = runAlong(*c, 0.06, 300000);
  tracked(st, *c, run);
}
BENCHMARK(BM_GeoTrackComposite1M);

void BM_GeoColdComposite1M(benchmark::State& st) {
  static auto c = gcodeLike(1000000);
  static auto qs = randomAround(*c, 10000, 0.05);
  cold(st, *c, qs);
}
BENCHMARK(BM_GeoColdComposite1M);

void BM_GeoBuildPolyline1M(benchmark::State& st) {
  std::vector<Vec3> p;
  for (int i = 0; i <= 1000000; ++i) p.emplace_back((i / 1000 % 2 ? 999 - i % 1000 : i % 1000) * 0.1, i / 1000, 0.0);
  double mb = 0;
  for (auto _ : st) {
    std::size_t before = mallinfo2().uordblks;
    auto c = cl::geo::makePolyline(p);
    mb = static_cast<double>(mallinfo2().uordblks - before) / (1024.0 * 1024.0);
    benchmark::DoNotOptimize(c);
    st.PauseTiming();
    c.reset();
    st.ResumeTiming();
  }
  st.counters["heap_MB"] = mb;
}
BENCHMARK(BM_GeoBuildPolyline1M)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_GeoTrackPolyline1M(benchmark::State& st) {
  static auto c = polyline1M();
  static auto run = runAlong(*c, 0.06, 300000);
  tracked(st, *c, run);
}
BENCHMARK(BM_GeoTrackPolyline1M);

}  // namespace
