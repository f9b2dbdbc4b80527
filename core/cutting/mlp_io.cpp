// The neural network's model file: scaling, weights, thresholds and slopes.
#include <cmath>

#include "cutting/mlp.h"

namespace cl::cutting {

namespace {

Json rows(const std::vector<double>& flat, std::size_t nrows, std::size_t ncols) {
  Json out = Json::array();
  for (std::size_t r = 0; r < nrows; ++r)
    out.push_back(std::vector<double>(flat.begin() + static_cast<std::ptrdiff_t>(r * ncols),
                                      flat.begin() + static_cast<std::ptrdiff_t>((r + 1) * ncols)));
  return out;
}

std::vector<double> readVector(const JsonNode& parent, const char* key, std::size_t n, bool positive) {
  JsonNode node = parent.at(key);
  std::vector<double> v = node.numbers();
  if (v.size() != n) node.fail(node.name() + " must have " + std::to_string(n) + " numbers, not " + std::to_string(v.size()));
  if (positive)
    for (std::size_t i = 0; i < n; ++i)
      if (!(v[i] > 0.0)) node.at(i).fail(node.at(i).name() + " must be > 0");
  return v;
}

std::vector<double> readMatrix(const JsonNode& parent, const char* key, std::size_t nrows, std::size_t ncols) {
  JsonNode node = parent.at(key);
  if (!node.isArray() || node.size() != nrows)
    node.fail(node.name() + " must be an array of " + std::to_string(nrows) + " rows");
  std::vector<double> flat;
  flat.reserve(nrows * ncols);
  for (std::size_t r = 0; r < nrows; ++r) {
    JsonNode row = node.at(r);
    std::vector<double> v = row.numbers();
    if (v.size() != ncols) row.fail(row.name() + " must have " + std::to_string(ncols) + " numbers, not " + std::to_string(v.size()));
    flat.insert(flat.end(), v.begin(), v.end());
  }
  return flat;
}

const Json& inputNames() {
  static const Json j = {"d_mm", "rd_mm", "ad_mm", "f_mm_per_tooth", "v_m_min"};
  return j;
}
const Json& outputNames() {
  static const Json j = {"kt_n_per_mm2", "kr"};
  return j;
}

}  // namespace

Json MlpModel::toJson() const {
  auto h = static_cast<std::size_t>(hidden_);
  return Json{{"format", kModelFormat},
              {"version", 1},
              {"method", "nn"},
              {"activation", "2/(1+exp(-x/a))-1"},
              {"hidden", hidden_},
              {"inputs", inputNames()},
              {"outputs", outputNames()},
              {"input_centre", inCentre_},
              {"input_half", inHalf_},
              {"output_centre", outCentre_},
              {"output_half", outHalf_},
              {"hidden_layer", {{"weights", rows(w1_, h, kInputs)}, {"theta", th1_}, {"slope", a1_}}},
              {"output_layer", {{"weights", rows(w2_, kOutputs, h)}, {"theta", th2_}, {"slope", a2_}}}};
}

MlpModel MlpModel::fromJson(const JsonNode& root) {
  checkModelHeader(root, "nn");
  root.allowOnly({"format", "version", "method", "activation", "hidden", "inputs", "outputs", "input_centre",
                  "input_half", "output_centre", "output_half", "hidden_layer", "output_layer", "training", "source"});
  MlpModel m;
  JsonNode hn = root.at("hidden");
  long long h = hn.integer();
  if (h < 1 || h > kMaxHidden) hn.fail("hidden = " + std::to_string(h) + " must be in [1, " + std::to_string(kMaxHidden) + "]");
  m.hidden_ = static_cast<int>(h);
  auto hs = static_cast<std::size_t>(h);
  if (root.has("activation") && root.at("activation").string() != "2/(1+exp(-x/a))-1")
    root.at("activation").fail("activation must be \"2/(1+exp(-x/a))-1\" (seed 003 eq 11)");
  if (root.has("inputs") && root.at("inputs").json() != inputNames())
    root.at("inputs").fail("inputs must be " + inputNames().dump());
  if (root.has("outputs") && root.at("outputs").json() != outputNames())
    root.at("outputs").fail("outputs must be " + outputNames().dump());
  auto copy = [](const std::vector<double>& v, auto& arr) { std::copy(v.begin(), v.end(), arr.begin()); };
  copy(readVector(root, "input_centre", kInputs, false), m.inCentre_);
  copy(readVector(root, "input_half", kInputs, true), m.inHalf_);
  copy(readVector(root, "output_centre", kOutputs, false), m.outCentre_);
  copy(readVector(root, "output_half", kOutputs, true), m.outHalf_);
  JsonNode l1 = root.at("hidden_layer");
  l1.allowOnly({"weights", "theta", "slope"});
  m.w1_ = readMatrix(l1, "weights", hs, kInputs);
  m.th1_ = readVector(l1, "theta", hs, false);
  m.a1_ = readVector(l1, "slope", hs, true);
  JsonNode l2 = root.at("output_layer");
  l2.allowOnly({"weights", "theta", "slope"});
  m.w2_ = readMatrix(l2, "weights", kOutputs, hs);
  m.th2_ = readVector(l2, "theta", kOutputs, false);
  m.a2_ = readVector(l2, "slope", kOutputs, true);
  return m;
}

}  // namespace cl::cutting
