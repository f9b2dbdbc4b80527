// Parameter descriptions bound to the members of a params struct: one declaration
// gives the key, the default and the range; paramsFrom / valuesFrom move values
// between ParamValues and the struct.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "util/error.h"
#include "util/param.h"

using namespace cl;

namespace {

enum class Mode { Slow, Fast };

struct Inner {
  double scale = 0;
};

struct Demo {
  double gain = 0;
  int count = 0;
  std::uint64_t seed = 0;
  bool on = false;
  Mode mode = Mode::Slow;
  std::string shape;
  std::string note;
  double limit = std::numeric_limits<double>::infinity();  // optional: absent = no limit
  Inner inner;
};

const ModelDesc& demoDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "demo";
    m.type = "demo";
    m.params = {
        ParamDesc::real(&Demo::gain, "gain", "Gain", "", 2.5, 0, 10, "g"),
        ParamDesc::integer(&Demo::count, "count", "Count", 3, 1, 9, "n"),
        ParamDesc::integer(&Demo::seed, "seed", "Seed", 7, 0, 4294967295.0, "s"),
        ParamDesc::boolean(&Demo::on, "on", "On", true, "b"),
        ParamDesc::choice(&Demo::mode, "mode", "Mode", {{"slow", Mode::Slow}, {"fast", Mode::Fast}}, Mode::Fast, "m"),
        ParamDesc::choice(&Demo::shape, "shape", "Shape", {"round", "square"}, "square", "c"),
        ParamDesc::text(&Demo::note, "note", "Note", "hello", "t"),
        ParamDesc::real(&Demo::limit, "limit", "Limit", "", 5, 0, 100, "l").opt(),
        ParamDesc::real("scale", "Scale", "", 0.25, 0, 1, "x").bindNumber<Demo>([](Demo& p) -> double& {
          return p.inner.scale;
        }),
    };
    return m;
  }();
  return d;
}

}  // namespace

TEST(ParamBinding, AbsentKeysTakeTheDescriptionsDefaults) {
  const Demo p = paramsFrom<Demo>(demoDesc(), ParamValues{});
  EXPECT_EQ(p.gain, 2.5);
  EXPECT_EQ(p.count, 3);
  EXPECT_EQ(p.seed, 7u);
  EXPECT_TRUE(p.on);
  EXPECT_EQ(p.mode, Mode::Fast);
  EXPECT_EQ(p.shape, "square");
  EXPECT_EQ(p.note, "hello");
  EXPECT_EQ(p.limit, std::numeric_limits<double>::infinity()) << "an absent optional key keeps the struct's off value";
  EXPECT_EQ(p.inner.scale, 0.25);
  // The description's choice default is the enum's name.
  EXPECT_EQ(demoDesc().find("mode")->defText, "fast");
  EXPECT_EQ(demoDesc().find("mode")->choices, (std::vector<std::string>{"slow", "fast"}));
}

TEST(ParamBinding, GivenValuesReachTheirMembers) {
  ParamValues v;
  v.set("gain", 4);
  v.set("count", 9);
  v.set("seed", 4294967295.0);
  v.set("on", 0);
  v.setText("mode", "slow");
  v.setText("shape", "round");
  v.setText("note", "");
  v.set("limit", 12);
  v.set("scale", 0.5);
  const Demo p = paramsFrom<Demo>(demoDesc(), v);
  EXPECT_EQ(p.gain, 4);
  EXPECT_EQ(p.count, 9);
  EXPECT_EQ(p.seed, 4294967295u);
  EXPECT_FALSE(p.on);
  EXPECT_EQ(p.mode, Mode::Slow);
  EXPECT_EQ(p.shape, "round");
  EXPECT_EQ(p.note, "");
  EXPECT_EQ(p.limit, 12);
  EXPECT_EQ(p.inner.scale, 0.5);
  // And back: every value as given.
  EXPECT_EQ(valuesFrom(demoDesc(), p), v);
}

TEST(ParamBinding, DefaultsWriteBackAsDefaultValuesWithoutTheOffOptional) {
  const Demo p = paramsFrom<Demo>(demoDesc(), ParamValues{});
  EXPECT_EQ(valuesFrom(demoDesc(), p), defaultValues(demoDesc()));
  EXPECT_FALSE(valuesFrom(demoDesc(), p).has("limit"));
}

TEST(ParamBinding, AnUnlistedChoiceIsAnInputError) {
  ParamValues v;
  v.setText("mode", "warp");
  try {
    paramsFrom<Demo>(demoDesc(), v);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "mode = \"warp\" is not one of slow or fast");
  }
  try {
    checkParams(v, demoDesc(), "demo");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "demo.mode = \"warp\" is not one of slow or fast");
  }
}

TEST(ParamBinding, ADescriptionBoundToAnotherStructIsAProgrammingError) {
  struct Other {
    double gain = 0;
  };
  EXPECT_THROW(paramsFrom<Other>(demoDesc(), ParamValues{}), std::logic_error);
}

TEST(ParamBinding, FindParamProblemNamesTheKeyPath) {
  ParamValues v;
  v.set("gain", 11);
  auto p = findParamProblem(v, demoDesc(), "block");
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->key, "block.gain");
  EXPECT_EQ(p->message, "block.gain = 11 is out of range: needs 0 <= value <= 10");
  p = findParamProblem(v, demoDesc(), "");
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->key, "gain");
  v = ParamValues{};
  v.set("speed", 1);
  EXPECT_EQ(findParamProblem(v, demoDesc(), "block")->message, "block: unknown parameter 'speed'");
  EXPECT_FALSE(findParamProblem(ParamValues{}, demoDesc(), "block").has_value());
}
