// The axis-controller table and its parameter descriptions.
#include <gtest/gtest.h>

#include <cmath>

#include "control/axis_controller.h"
#include "control/pid.h"

using namespace cl;

namespace {

ModelConfig read(const std::string& json) {
  auto doc = JsonDoc::parse(json, "c.json");
  const std::string type = doc->root().at("type").string();
  const ModelDesc* d = findModel(axisControllerDescs(), type);
  if (!d) throw InputError({}, "no such type");
  return ModelConfig{type, readParams(doc->root(), *d)};
}

std::string errorOf(const std::string& json) {
  try {
    read(json);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

}  // namespace

TEST(AxisControllerTable, PPdPidWithTheirKeys) {
  EXPECT_EQ(listTypes(axisControllerDescs()), "p, pd or pid");
  auto keys = [](const ModelDesc& d) {
    std::string s;
    for (const auto& p : d.params) s += p.key + " ";
    return s;
  };
  EXPECT_EQ(keys(pControllerDesc()), "kp velocity_ff accel_ff ");
  EXPECT_EQ(keys(pdControllerDesc()), "kp kd derivative_filter_s velocity_ff accel_ff ");
  EXPECT_EQ(keys(pidControllerDesc()), "kp ki kd derivative_filter_s velocity_ff accel_ff integral_limit ");
  const ParamDesc* kp = pidControllerDesc().find("kp");
  EXPECT_EQ(kp->def, 5.0);
  EXPECT_TRUE(kp->logScale && kp->tunable);
  EXPECT_EQ(pidControllerDesc().find("ki")->def, 0.0);
  EXPECT_EQ(pidControllerDesc().find("kd")->def, 0.0);
  EXPECT_TRUE(pidControllerDesc().find("integral_limit")->optional);
  for (const ModelDesc* d : axisControllerDescs()) {
    EXPECT_EQ(d->family, "axis_controller");
    for (const ParamDesc& p : d->params) {
      EXPECT_TRUE(p.inRange(p.def)) << d->type << "." << p.key;
      EXPECT_FALSE(p.doc.empty()) << d->type << "." << p.key;
    }
  }
}

TEST(AxisControllerTable, SpecExampleBuildsAndRuns) {
  ModelConfig cfg = read(R"({"type": "pid", "kp": 5, "ki": 0, "kd": 0.1})");
  auto c = makeAxisController(cfg, AxisControllerContext{1e-3, 0, 0});
  EXPECT_EQ(c->type(), "pid");
  EXPECT_EQ(c->update({0.2, 0, 0}), 1.0);              // first sample: no derivative kick
  EXPECT_NEAR(c->update({0.3, 0, 0}), 1.5 + 10.0, 1e-12);  // kd (0.1 mm / 1 ms) = 10
  c->reset();
  EXPECT_EQ(c->update({0.2, 0, 0}), 1.0);
}

TEST(AxisControllerTable, BadParametersAreLocatedErrors) {
  EXPECT_EQ(errorOf("{\"type\": \"pid\",\n  \"kp\": -5}"),
            "error: c.json:2:9: kp = -5 is out of range: needs 0 <= value <= 10000 (u/mm)");
  // A PD controller has no integral: the key is refused where it stands.
  EXPECT_EQ(errorOf("{\"type\": \"pd\", \"kd\": 0.1, \"ki\": 20}"),
            "error: c.json:1:27: unknown key 'ki' at the top level "
            "(allowed: type kp kd derivative_filter_s velocity_ff accel_ff)");
  EXPECT_EQ(errorOf("{\"type\": \"pid\", \"derivative_filter_s\": -0.001}"),
            "error: c.json:1:40: derivative_filter_s = -0.001 is out of range: needs 0 <= value <= 1 (s)");
  EXPECT_EQ(errorOf("{\"type\": \"pid\", \"integral_limit\": 0}"),
            "error: c.json:1:35: integral_limit = 0 is out of range: needs 0 < value (u)");
  // NaN cannot be written in JSON; set in code it is rejected by the factory.
  ParamValues v = defaultValues(pidControllerDesc());
  v.set("ki", std::nan(""));
  try {
    makeAxisController(ModelConfig{"pid", v}, AxisControllerContext{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: controller.ki = nan is out of range: needs 0 <= value <= 1e+06");
  }
  try {
    makeAxisController(ModelConfig{"pi", {}}, AxisControllerContext{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: unknown axis controller type 'pi': expected p, pd or pid");
  }
}
