// The cutting force as a disturbance of the servo simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "cutting/cutting_disturbance.h"
#include "cutting/lee1998.h"
#include "alloc_counter.h"
#include "helpers.h"

using namespace cl;
using namespace cl::cutting;
using namespace cl::cutting::testing;

namespace {

constexpr double kPi = std::numbers::pi;

CuttingDisturbance make(const std::string& text, const std::string& base = "") {
  auto doc = JsonDoc::parse(text, "s.json");
  return CuttingDisturbance(doc->root(), base);
}
std::string err(const std::string& text, const std::string& base = "") {
  return errorOf([&] { make(text, base); });
}

const std::string kFixed =
    R"({"diameter_mm": 16, "flutes": 2, "helix_deg": 30, "radial_depth_mm": 2, "axial_depth_mm": 20,
        "spindle_rpm": 600, "kt_n_per_mm2": 4047, "kr": 0.5076})";

}  // namespace

TEST(CuttingDisturbance, DescriptionIsFamilyCutting) {
  const ModelDesc& d = cuttingDisturbanceDesc();
  EXPECT_EQ(d.family, "cutting");
  EXPECT_EQ(d.type, "end_mill");
  for (const char* k : {"diameter_mm", "flutes", "helix_deg", "radial_depth_mm", "axial_depth_mm", "spindle_rpm",
                        "milling", "kt_n_per_mm2", "kr", "model", "discs"})
    EXPECT_NE(d.find(k), nullptr) << k;
}

TEST(CuttingDisturbance, ForceIsTheModelRotatedIntoTheFeedDirection) {
  CuttingDisturbance dist = make(kFixed);
  CuttingConditions c = dist.conditions();
  EndMillGeometry g(c, dist.discs());
  const double v = 85.0 / 60.0;  // 85 mm/min, as test 1
  const double f = 85.0 / (600 * 2);
  Coefficients k{4047, 0.5076};
  for (double t : {0.0, 0.0123, 0.05}) {
    Forces ref = g.forces(2 * kPi * 10 * t, k, f);  // 600 rpm = 10 rev/s
    // Feed along +X: Fx on X, Fy on +Y (the left normal).
    Eigen::Vector2d a = dist.force(t, {1, 0}, v);
    EXPECT_NEAR(a.x(), ref.fx, 1e-9);
    EXPECT_NEAR(a.y(), ref.fy, 1e-9);
    // Feed along +Y: Fx on Y, Fy on -X.
    Eigen::Vector2d b = dist.force(t, {0, 2}, v);  // not unit: normalised inside
    EXPECT_NEAR(b.x(), -ref.fy, 1e-9);
    EXPECT_NEAR(b.y(), ref.fx, 1e-9);
    // Any direction: same magnitude, rotated.
    double th = 2.4;
    Eigen::Vector2d d = dist.force(t, {std::cos(th), std::sin(th)}, v);
    EXPECT_NEAR(d.norm(), ref.resultant(), 1e-9);
    EXPECT_NEAR(d.x(), ref.fx * std::cos(th) - ref.fy * std::sin(th), 1e-9);
  }
}

TEST(CuttingDisturbance, MeanOverARevolutionIsTheAverageForceOfTest1) {
  CuttingDisturbance dist = make(kFixed);
  double mx = 0, my = 0;
  const int n = 3600;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d F = dist.force(0.1 * i / n, {1, 0}, 85.0 / 60.0);
    mx += F.x() / n, my += F.y() / n;
  }
  const CuttingTest& t1 = lee1998Test(1);
  EXPECT_NEAR(mx, t1.fxN, 0.005 * t1.fyN);
  EXPECT_NEAR(my, t1.fyN, 0.005 * t1.fyN);
  // The closed form of the same mean, rotated like force().
  Eigen::Vector2d m = dist.meanForce({1, 0}, 85.0 / 60.0);
  EXPECT_NEAR(m.x(), mx, 0.002 * t1.fyN);
  EXPECT_NEAR(m.y(), my, 0.002 * t1.fyN);
  Eigen::Vector2d r = dist.meanForce({0, -3}, 85.0 / 60.0);  // feed along -Y
  EXPECT_NEAR(r.x(), m.y(), 1e-9);
  EXPECT_NEAR(r.y(), -m.x(), 1e-9);
}

TEST(CuttingDisturbance, NoFeedNoForceAndForceScalesWithFeed) {
  CuttingDisturbance dist = make(kFixed);
  EXPECT_EQ(dist.force(0.01, {1, 0}, 0.0), Eigen::Vector2d::Zero());
  EXPECT_EQ(dist.force(0.01, {0, 0}, 2.0), Eigen::Vector2d::Zero());
  Eigen::Vector2d a = dist.force(0.01, {1, 0}, 1.0), b = dist.force(0.01, {1, 0}, 2.0);
  EXPECT_NEAR(b.x(), 2 * a.x(), 1e-9);
  EXPECT_NEAR(b.y(), 2 * a.y(), 1e-9);
}

TEST(CuttingDisturbance, ForceDoesNotAllocate) {
  CuttingDisturbance dist = make(kFixed);
  auto file = std::filesystem::path(::testing::TempDir()) / "cl_cut_table4.json";
  { std::ofstream(file) << lee1998::table4Model().toJson().dump(); }
  CuttingDisturbance withModel = make(R"({"model": ")" + file.string() + R"("})");
  long before = allocationCount();
  double sum = 0;
  for (int i = 0; i < 1000; ++i) {
    sum += dist.force(1e-3 * i, {0.6, 0.8}, 1.0 + 1e-3 * i).x();
    sum += withModel.force(1e-3 * i, {0.6, 0.8}, 1.0 + 1e-3 * i).x();
  }
  EXPECT_EQ(allocationCount(), before);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(CuttingDisturbance, ModelFileGivesCoefficientsAtTheCurrentFeed) {
  auto dir = std::filesystem::path(::testing::TempDir()) / "cl_cut_dist";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "t4.json") << lee1998::table4Model().toJson().dump(); }
  // Relative to the scenario's folder; test 1's conditions.
  CuttingDisturbance dist = make(R"({"radial_depth_mm": 2, "model": "t4.json"})", dir.string());
  const CuttingTest& t1 = lee1998Test(1);
  Coefficients expect = lee1998::table4Model().predict(inputsOf(t1.cond));
  Coefficients got = dist.coefficientsAt(t1.cond.feedPerToothMm());
  EXPECT_NEAR(got.ktNmm2, expect.ktNmm2, 1e-9 * expect.ktNmm2);
  EXPECT_NEAR(got.kr, expect.kr, 1e-12);
  // The 5.324e3 N/mm^2 of Table 5 (calculated) within the agreement of Table 4.
  EXPECT_NEAR(got.ktNmm2, 5324, 250);
}

TEST(CuttingDisturbance, ErrorsAreLocated) {
  EXPECT_EQ(err("{\"radial_depth_mm\": 20,\n \"kt_n_per_mm2\": 4000, \"kr\": 0.5}"),
            "error: s.json:1:21: radial_depth_mm = 20 is larger than diameter_mm = 16");
  EXPECT_EQ(err(R"({"kt_n_per_mm2": 4000})"),
            "error: s.json:1:18: missing kr: fixed coefficients need both kt_n_per_mm2 and kr");
  EXPECT_EQ(err(R"({"flutes": 2})"), "error: s.json:1:1: the cutting force needs kt_n_per_mm2 and kr, or a model file");
  EXPECT_EQ(err(R"({"kt_n_per_mm2": 4000, "kr": 0.5, "model": "m.json"})"),
            "error: s.json:1:44: give either kt_n_per_mm2 and kr, or model, not both");
  EXPECT_EQ(err(R"({"model": "none.json"})", "/nonexistent"),
            "error: s.json:1:11: model file 'none.json' not found (looked for /nonexistent/none.json)");
  EXPECT_EQ(err(R"({"flutes": 0, "kt_n_per_mm2": 4000, "kr": 0.5})"),
            "error: s.json:1:12: flutes = 0 is out of range: needs 1 <= value <= 12");
  EXPECT_EQ(err(R"({"type": "ball_mill", "kt_n_per_mm2": 4000, "kr": 0.5})"),
            "error: s.json:1:10: type = \"ball_mill\" must be \"end_mill\"");
  std::string e = err(R"({"speed": 3, "kt_n_per_mm2": 4000, "kr": 0.5})");
  EXPECT_EQ(e.rfind("error: s.json:1:2: unknown key 'speed' at the top level", 0), 0u) << e;
  // A bad model file is reported at its own place.
  auto dir = std::filesystem::path(::testing::TempDir()) / "cl_cut_bad";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "bad.json") << "{\"format\": \"contourlab.cutting_model\",\n \"version\": 1, \"method\": \"nn\"}"; }
  EXPECT_EQ(err(R"({"model": "bad.json"})", dir.string()),
            "error: " + (dir / "bad.json").string() + ":1:1: missing key 'hidden' in (top level)");
}

TEST(CuttingDisturbance, FromGuiValues) {
  ParamValues v;
  v.set("kt_n_per_mm2", 3000);
  v.set("kr", 0.4);
  v.setText("milling", "up");
  CuttingDisturbance d(v, "");
  EXPECT_EQ(d.conditions().mode, MillingMode::Up);
  EXPECT_EQ(d.conditions().diameterMm, 16);  // default
  EXPECT_EQ(d.coefficientsAt(0.1).ktNmm2, 3000);
  v.set("radial_depth_mm", 30);
  v.set("diameter_mm", 20);
  EXPECT_EQ(errorOf([&] { CuttingDisturbance(v, ""); }),
            "error: disturbance.cutting.radial_depth_mm: radial_depth_mm = 30 is larger than diameter_mm = 20");
}
