// Weights files: a save and a load give the same net bit for bit, and every
// problem in a file is reported at its line and column.
#include <gtest/gtest.h>

#include <fstream>

#include "control/neuro/neuro_weights.h"
#include "neuro_fixtures.h"
#include "util/error.h"

using namespace cl;
using namespace cl::neuro;

namespace {

NeuroWeights awkwardWeights(InputSet set, int hidden, int naxes) {
  NeuroWeights w;
  w.inputs = set;
  w.scales.positionMm = 12.5;
  w.scales.errorMm = 0.03;
  w.passes = 50;
  w.net.resize(inputCount(set, naxes), hidden, naxes);
  Eigen::VectorXd p(w.net.parameterCount());
  // Numbers without short decimal forms, tiny and huge ones.
  for (Eigen::Index i = 0; i < p.size(); ++i)
    p[i] = (i % 3 == 0 ? 1.0 / 3.0 : i % 3 == 1 ? -0.1 - 0.2 : 1e-300) * static_cast<double>(i + 1) + std::sin(i);
  p[0] = 123456789.123456789;
  w.net.setParameters(p);
  return w;
}

std::string errorOf(const std::string& text) {
  try {
    auto doc = JsonDoc::parse(text, "w.json");
    weightsFromJson(doc->root());
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "(no error)";
}

}  // namespace

TEST(NeuroWeights, JsonRoundTripIsExact) {
  for (InputSet set : {InputSet::Paper, InputSet::Errors, InputSet::PaperErrors})
    for (int naxes : {2, 3}) {
      const NeuroWeights w = awkwardWeights(set, 4, naxes);
      const std::string text = weightsToJson(w).dump(1);
      auto doc = JsonDoc::parse(text, "w.json");
      const NeuroWeights back = weightsFromJson(doc->root());
      EXPECT_EQ(back.inputs, w.inputs);
      EXPECT_EQ(back.scales.positionMm, 12.5);
      EXPECT_EQ(back.scales.errorMm, 0.03);
      EXPECT_EQ(back.passes, 50);
      EXPECT_EQ(back.net.inputs(), inputCount(set, naxes));
      EXPECT_EQ(back.net.hidden(), 4);
      EXPECT_EQ(back.net.outputs(), naxes);
      EXPECT_EQ(back.net.parameters(), w.net.parameters());  // bit for bit
    }
}

TEST(NeuroWeights, FileRoundTripIsExact) {
  test::TempDir dir("weights");
  const NeuroWeights w = awkwardWeights(InputSet::Paper, 5, 2);
  const std::string file = dir.file("net.json");
  saveWeights(w, file);
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));
  const NeuroWeights back = loadWeights(file);
  EXPECT_EQ(back.net.parameters(), w.net.parameters());
  // The file lays the net out as eqs 5-6 name it.
  auto doc = JsonDoc::load(file);
  EXPECT_EQ(doc->json()["hidden_weights"].size(), 5u);
  EXPECT_EQ(doc->json()["hidden_weights"][0].size(), 8u);
  EXPECT_EQ(doc->json()["output_weights"].size(), 2u);
  EXPECT_EQ(doc->json()["output_weights"][1][2].get<double>(), w.net.W()(1, 2));
  EXPECT_EQ(doc->json()["hidden_weights"][3][6].get<double>(), w.net.V()(3, 6));
}

TEST(NeuroWeights, ErrorsArePlacedInTheFile) {
  const std::string good = weightsToJson(awkwardWeights(InputSet::Paper, 2, 2)).dump();
  EXPECT_EQ(errorOf(good), "(no error)");
  EXPECT_EQ(errorOf(R"({"format": "something else"})"),
            "error: w.json:1:12: not a neuro weights file: format must be 'contourlab-neuro-weights'");
  Json j = Json::parse(good);
  j["hidden_weights"][1] = Json::array({1.0, 2.0});
  std::string text = j.dump(1);
  EXPECT_NE(errorOf(text).find("hidden_weights[1] must have 8 numbers, not 2"), std::string::npos) << errorOf(text);
  EXPECT_EQ(errorOf(text).rfind("error: w.json:", 0), 0u);

  j = Json::parse(good);
  j["input_count"] = 7;
  EXPECT_NE(errorOf(j.dump()).find("input set 'paper' with 2 axes has 8 inputs, not 7"), std::string::npos);
  j = Json::parse(good);
  j["inputs"] = "raw";
  EXPECT_NE(errorOf(j.dump()).find("unknown input set 'raw'"), std::string::npos);
  j = Json::parse(good);
  j["extra"] = 1;
  EXPECT_NE(errorOf(j.dump()).find("unknown key 'extra'"), std::string::npos);
  j = Json::parse(good);
  j["output_thresholds"][0] = "x";
  EXPECT_NE(errorOf(j.dump()).find("must be a number"), std::string::npos);
  j = Json::parse(good);
  j.erase("hidden");
  EXPECT_NE(errorOf(j.dump()).find("missing key 'hidden'"), std::string::npos);
}

TEST(NeuroWeights, MissingFileAndUnwritableFolderNameTheFile) {
  try {
    loadWeights("/nonexistent/contourlab/net.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: /nonexistent/contourlab/net.json: cannot open file");
  }
  try {
    saveWeights(awkwardWeights(InputSet::Paper, 2, 2), "/nonexistent/contourlab/net.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: /nonexistent/contourlab/net.json: cannot write the neuro weights file");
  }
}

TEST(NeuroWeights, CaptureScopesNest) {
  EXPECT_FALSE(WeightsCapture::active());
  NeuroWeights a = awkwardWeights(InputSet::Paper, 2, 2), b = awkwardWeights(InputSet::Errors, 3, 2);
  WeightsCapture outer;
  {
    WeightsCapture inner;
    WeightsCapture::offer(a);
    EXPECT_TRUE(inner.has());
    EXPECT_EQ(inner.weights().net.hidden(), 2);
  }
  EXPECT_FALSE(outer.has());
  WeightsCapture::offer(b);
  ASSERT_TRUE(outer.has());
  EXPECT_EQ(outer.weights().net.hidden(), 3);
}
