#include <gtest/gtest.h>

#include "util/param.h"

using namespace cl;

namespace {
ModelDesc demoDesc() {
  ModelDesc d;
  d.family = "plant";
  d.type = "demo";
  d.params = {
      ParamDesc::real("tau", "Time constant", "s", 0.045, 0, 10, "velocity-loop lag").exclusiveMin(),
      ParamDesc::integer("n", "Count", 3, 1, 10, "a count"),
      ParamDesc::boolean("on", "On", true, "a flag"),
      ParamDesc::choice("mode", "Mode", {"a", "b"}, "a", "a choice"),
  };
  return d;
}
}  // namespace

TEST(Params, DefaultsFillMissingKeys) {
  auto doc = JsonDoc::parse(R"({"type": "demo", "n": 5})", "p.json");
  ParamValues v = readParams(doc->root(), demoDesc());
  EXPECT_DOUBLE_EQ(v.get("tau"), 0.045);
  EXPECT_DOUBLE_EQ(v.get("n"), 5);
  EXPECT_DOUBLE_EQ(v.get("on"), 1);
  EXPECT_EQ(v.text("mode"), "a");
}

TEST(Params, OutOfRangeNamesKeyRangeAndPlace) {
  auto doc = JsonDoc::parse("{\"type\": \"demo\",\n  \"tau\": 0}", "p.json");
  try {
    readParams(doc->root(), demoDesc());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_EQ(e.loc().col, 10);
    EXPECT_NE(e.message().find("tau = 0 is out of range: needs 0 < value <= 10 (s)"), std::string::npos)
        << e.message();
  }
}

TEST(Params, BadChoiceAndUnknownKey) {
  EXPECT_THROW(readParams(JsonDoc::parse(R"({"mode": "c"})", "")->root(), demoDesc()), InputError);
  EXPECT_THROW(readParams(JsonDoc::parse(R"({"tauu": 1})", "")->root(), demoDesc()), InputError);
}

TEST(Params, WriteReadRoundTrip) {
  ModelConfig cfg{"demo", defaultValues(demoDesc())};
  cfg.values.set("tau", 0.5);
  cfg.values.setText("mode", "b");
  Json j = writeParams(cfg, demoDesc());
  auto doc = JsonDoc::fromJson(j, "");
  EXPECT_EQ(readParams(doc->root(), demoDesc()), cfg.values);
}
