// The plant table: types, descriptions, factory errors and parameter validation.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/mass_friction_plant.h"
#include "plant/type1_plant.h"
#include "plant_test_util.h"

using namespace cl;

TEST(PlantTable, ListsTheThreeModelsWithDescribedParameters) {
  const auto descs = plantDescs();
  ASSERT_EQ(descs.size(), 3u);
  EXPECT_EQ(listTypes(descs), "type1, mass_friction or second_order");
  for (const ModelDesc* d : descs) {
    EXPECT_EQ(d->family, "plant");
    EXPECT_FALSE(d->doc.empty());
    for (const ParamDesc& p : d->params) {
      EXPECT_FALSE(p.label.empty()) << p.key;
      EXPECT_FALSE(p.doc.empty()) << p.key;
      // Optional keys too: their default is the value a panel starts from when switched on.
      EXPECT_TRUE(p.inRange(p.def)) << d->type << "." << p.key;
    }
    // Every default builds a working plant.
    auto plant = makePlant(ModelConfig{d->type, defaultValues(*d)}, PlantContext{1e-3});
    EXPECT_EQ(plant->type(), d->type);
    plant->reset(1.0);
    plant->step(0.0, 0.0);
    EXPECT_EQ(plant->position(), 1.0);
  }
}

TEST(PlantTable, ScenarioExampleOfTheSpecReads) {
  auto x = test::plantFromJson(R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0})", 1e-3);
  auto y = test::plantFromJson(R"({"type": "mass_friction", "mass_kg": 0.65, "viscous": 0.01,
                                   "coulomb_n": 4, "static_n": 1.5, "stribeck": 2})", 1e-3);
  auto& m = dynamic_cast<MassFrictionPlant&>(*y);
  EXPECT_EQ(m.params().mass, 0.65);
  EXPECT_EQ(m.breakaway(), 5.5);
  EXPECT_EQ(x->steadyInputForVelocity(10.0), 1.0);
  EXPECT_TRUE(std::isinf(x->inputLimit()));
}

TEST(PlantTable, UnknownTypeNamesTheChoices) {
  try {
    makePlant(ModelConfig{"typ1", {}}, PlantContext{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: unknown plant type 'typ1': expected type1, mass_friction or second_order");
  }
}

TEST(PlantTable, BadParametersAreLocatedErrors) {
  struct Case { const char* json; const char* message; };
  const Case cases[] = {
      {"{\"type\": \"type1\",\n \"time_constant_s\": -0.045}",
       "error: p.json:2:21: time_constant_s = -0.045 is out of range: needs 0.0001 <= value <= 100 (s)"},
      {"{\"type\": \"type1\", \"gain_per_s\": 0}",
       "error: p.json:1:33: gain_per_s = 0 is out of range: needs 0 < value <= 1000 (1/s)"},
      {"{\"type\": \"mass_friction\", \"coulomb_n\": -3}",
       "error: p.json:1:40: coulomb_n = -3 is out of range: needs 0 <= value <= 100000 (N)"},
      {"{\"type\": \"type1\", \"coulomb\": \"a lot\"}", nullptr},
      {"{\"type\": \"type1\", \"colomb\": 0.2}", nullptr},
      {"{\"type\": \"second_order\", \"pitch_mm\": 0}",
       "error: p.json:1:38: pitch_mm = 0 is out of range: needs 0 < value <= 1000 (mm/rev)"},
  };
  for (const Case& c : cases) {
    auto doc = JsonDoc::parse(c.json, "p.json");
    const ModelDesc* d = findModel(plantDescs(), doc->root().at("type").string());
    try {
      readParams(doc->root(), *d);
      ADD_FAILURE() << c.json;
    } catch (const InputError& e) {
      if (c.message) {
        EXPECT_EQ(e.formatted(), c.message);
      } else {
        EXPECT_EQ(e.formatted().rfind("error: p.json:1:", 0), 0u) << e.formatted();
      }
    }
  }
  // JSON has no NaN, but values set in code are checked by makePlant.
  ParamValues v = defaultValues(type1Desc());
  v.set("time_constant_s", std::nan(""));
  try {
    makePlant(ModelConfig{"type1", v}, PlantContext{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("plant.time_constant_s = nan is out of range"), std::string::npos) << e.message();
  }
  EXPECT_THROW(makePlant(ModelConfig{"type1", {}}, PlantContext{0.0}), InputError);
  EXPECT_THROW(makePlant(ModelConfig{"type1", {}}, PlantContext{std::nan("")}), InputError);
}
