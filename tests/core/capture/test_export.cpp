// Our gains in LinuxCNC pid terms, checked against values derived by hand.
#include <gtest/gtest.h>

#include "capture/export_gains.h"
#include "io/scenario_io.h"

namespace cl::capture {
namespace {

Scenario scenario(const std::string& ctrlX, const std::string& plantX) {
  std::string js = R"({"name": "export", "sampling_time_s": 0.001,
    "path": {"type": "line", "from": [0, 0], "to": [10, 0]}, "feed": {"rate_mm_s": 10},
    "axes": {"x": {"plant": )" + plantX + R"(, "controller": )" + ctrlX + R"(},
             "y": {"plant": {"type": "type1"}, "controller": {"type": "p", "kp": 2}}}})";
  return io::readScenarioText(js, "e.json").scenario;
}

TEST(ExportLinuxcnc, Type1VelocityModeMultipliesByK) {
  // K = 10 1/s, tau = 45 ms, |u| <= 10: P = kp K = 50 1/s, D = kd K = 1 s^0,
  // I = ki K = 30 1/s^2, FF1 = velocity_ff (1 + K viscous) = 1,
  // FF2 = accel_ff tau = 0.045 s, MAX_OUTPUT = 10 u * K = 100 mm/s.
  Scenario s = scenario(R"({"type": "pid", "kp": 5, "ki": 3, "kd": 0.1, "velocity_ff": 1, "accel_ff": 1})",
                        R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10, "saturation": 10})");
  HalPid p = halPid(s.axes[0], s.T(), "", "mm");
  EXPECT_EQ(p.output, "velocity");
  EXPECT_DOUBLE_EQ(p.P, 50.0);
  EXPECT_DOUBLE_EQ(p.I, 30.0);
  EXPECT_DOUBLE_EQ(p.D, 1.0);
  EXPECT_DOUBLE_EQ(p.FF0, 0.0);
  EXPECT_DOUBLE_EQ(p.FF1, 1.0);
  EXPECT_DOUBLE_EQ(p.FF2, 0.045);
  EXPECT_DOUBLE_EQ(p.maxOutput, 100.0);
  // In inches the error and the output both scale by 25.4: P, I, D, FF unchanged,
  // MAX_OUTPUT 100 / 25.4 in/s.
  HalPid in = halPid(s.axes[0], s.T(), "", "inch");
  EXPECT_DOUBLE_EQ(in.P, 50.0);
  EXPECT_DOUBLE_EQ(in.maxOutput, 100.0 / 25.4);
  // Drive units: our gains as they are (u/mm), times 25.4 per inch.
  HalPid d = halPid(s.axes[0], s.T(), "drive", "inch");
  EXPECT_DOUBLE_EQ(d.P, 5.0 * 25.4);
  EXPECT_DOUBLE_EQ(d.maxOutput, 10.0);
  std::string ini = linuxcncIni(s, 0, p, "mm");
  EXPECT_NE(ini.find("[JOINT_0]\nP = 50\nI = 30\nD = 1\nFF0 = 0\nFF1 = 1\nFF2 = 0.045\n"), std::string::npos) << ini;
  EXPECT_NE(ini.find("MAX_OUTPUT = 100\n"), std::string::npos);
  EXPECT_NE(ini.find("# units: position in mm"), std::string::npos);
}

TEST(ExportLinuxcnc, MassFrictionIsInDriveUnitsAndVelocityModeIsRefused) {
  // Mass-friction drive: u is a force in N; FF1 = velocity_ff B = 0.01 N/(mm/s),
  // FF2 = accel_ff m / 1000 = 0.00045 N/(mm/s^2).
  Scenario s = scenario(R"({"type": "pid", "kp": 5, "ki": 20, "kd": 0.01, "velocity_ff": 1, "accel_ff": 1})",
                        R"({"type": "mass_friction", "mass_kg": 0.45, "viscous": 0.01})");
  HalPid p = halPid(s.axes[0], s.T(), "", "mm");
  EXPECT_EQ(p.output, "drive");
  EXPECT_DOUBLE_EQ(p.P, 5.0);
  EXPECT_DOUBLE_EQ(p.I, 20.0);
  EXPECT_DOUBLE_EQ(p.D, 0.01);
  EXPECT_DOUBLE_EQ(p.FF1, 0.01);
  EXPECT_DOUBLE_EQ(p.FF2, 0.00045);
  EXPECT_THROW(halPid(s.axes[0], s.T(), "velocity", "mm"), InputError);
}

TEST(ExportJson, AllGainsWithTheirLinuxcncForm) {
  Scenario s = scenario(R"({"type": "pd", "kp": 5, "kd": 0.1})", R"({"type": "type1", "gain_per_s": 10})");
  Json j = gainsJson(s);
  EXPECT_EQ(j["axes"]["x"]["controller"]["kp"], 5.0);
  EXPECT_EQ(j["axes"]["x"]["linuxcnc_pid"]["P"], 50.0);
  EXPECT_EQ(j["axes"]["y"]["linuxcnc_pid"]["P"], 20.0);
  EXPECT_EQ(j["contour_controller"]["type"], "none");
}

}  // namespace
}  // namespace cl::capture
