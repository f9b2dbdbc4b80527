#include "cutting/lee1998.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace cl::cutting::lee1998 {

const std::array<double, 10> kTable4A = {-0.831e10, -0.161e12, 0.810e12, 0.205e15, -0.450e12,
                                         0.137e16,  -0.121e16, 0.619e13, -0.207e14, -0.135e19};
const std::array<double, 10> kTable4B = {-0.443, 72.7, 46.98, 8590., -2987., -0.804e05, -0.153e06, -907., -577., -0.394e08};

LmsModel table4Model() {
  // Degree of each term of eq 8 (1, RD, AD, f, RD AD, f RD, f AD, RD^2, AD^2, f^2).
  constexpr std::array<int, 10> degree = {0, 1, 1, 1, 2, 2, 2, 2, 2, 2};
  std::vector<double> kt(10), kr(10);
  for (std::size_t p = 0; p < 10; ++p) {
    double s = std::pow(1e-3, degree[p]);
    kt[p] = kTable4A[p] * s * 1e-6;  // N/m^2 -> N/mm^2
    kr[p] = kTable4B[p] * s;
  }
  return LmsModel(LmsKind::A, std::move(kt), std::move(kr));
}

std::vector<CuttingConditions> table1Conditions() {
  std::vector<CuttingConditions> out;
  for (double d : {16.0, 20.0})
    for (double rd : {2.0, 4.0, 6.0, 8.0, 10.0})
      for (double ad : {12.0, 20.0})
        for (double feed : {67.0, 85.0, 120.0})
          for (double rpm : {480.0, 600.0, 900.0}) {
            CuttingConditions c;
            c.diameterMm = d;
            c.flutes = 2;
            c.radialDepthMm = rd;
            c.axialDepthMm = ad;
            c.feedMmMin = feed;
            c.spindleRpm = rpm;
            out.push_back(c);
          }
  return out;
}

std::vector<CuttingTest> syntheticTests(const CoefficientModel& truth, const std::vector<CuttingTest>& published,
                                        int count, std::uint64_t seed) {
  auto same = [](const CuttingConditions& a, const CuttingConditions& b) {
    return a.diameterMm == b.diameterMm && a.radialDepthMm == b.radialDepthMm && a.axialDepthMm == b.axialDepthMm &&
           a.feedMmMin == b.feedMmMin && a.spindleRpm == b.spindleRpm;
  };
  std::vector<CuttingConditions> pool;
  for (const auto& c : table1Conditions())
    if (std::none_of(published.begin(), published.end(), [&](const CuttingTest& t) { return same(t.cond, c); }))
      pool.push_back(c);
  // Fisher-Yates with the raw generator (std::shuffle's use of it is unspecified).
  std::mt19937_64 rng(seed);
  for (std::size_t i = pool.size(); i > 1; --i) std::swap(pool[i - 1], pool[rng() % i]);
  std::vector<CuttingTest> out;
  for (const auto& c : pool) {
    if (static_cast<int>(out.size()) >= count) break;
    Coefficients k = truth.predict(inputsOf(c));
    if (!(k.ktNmm2 > 0.0) || k.kr < 0.0) continue;
    CuttingTest t;
    t.id = "s" + std::to_string(out.size() + 1);
    t.cond = c;
    Forces f = averageForces(c, k);
    t.fxN = f.fx;
    t.fyN = f.fy;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace cl::cutting::lee1998
