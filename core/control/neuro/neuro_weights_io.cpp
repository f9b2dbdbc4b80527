// Weights files of the neuro-contouring controller (format in neuro_weights.h).
#include <filesystem>
#include <fstream>

#include "control/neuro/neuro_weights.h"

namespace cl::neuro {

namespace {

constexpr const char* kFormat = "contourlab-neuro-weights";
constexpr int kMaxNeurons = 4096;  // sanity bound on a layer read from a file

template <class M>
Json rows(const M& m) {
  Json out = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(std::move(row));
  }
  return out;
}

template <class V>
Json list(const V& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

int readCount(const JsonNode& parent, const char* key) {
  JsonNode n = parent.at(key);
  const long long v = n.integer();
  if (v < 1 || v > kMaxNeurons) n.fail(n.name() + " must be between 1 and " + std::to_string(kMaxNeurons));
  return static_cast<int>(v);
}

double readPositive(const JsonNode& parent, const char* key) {
  JsonNode n = parent.at(key);
  const double v = n.number();
  if (!(v > 0)) n.fail(n.name() + " must be > 0");
  return v;
}

template <class V>
void readList(const JsonNode& parent, const char* key, V&& out) {
  JsonNode n = parent.at(key);
  const std::vector<double> v = n.numbers();
  if (static_cast<Eigen::Index>(v.size()) != out.size())
    n.fail(n.name() + " must have " + std::to_string(out.size()) + " numbers, not " + std::to_string(v.size()));
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = v[static_cast<std::size_t>(i)];
}

template <class M>
void readRows(const JsonNode& parent, const char* key, M&& out) {
  JsonNode n = parent.at(key);
  if (!n.isArray() || static_cast<Eigen::Index>(n.size()) != out.rows())
    n.fail(n.name() + " must be an array of " + std::to_string(out.rows()) + " rows");
  for (Eigen::Index r = 0; r < out.rows(); ++r) {
    JsonNode row = n.at(static_cast<std::size_t>(r));
    const std::vector<double> v = row.numbers();
    if (static_cast<Eigen::Index>(v.size()) != out.cols())
      row.fail(row.name() + " must have " + std::to_string(out.cols()) + " numbers, not " + std::to_string(v.size()));
    for (Eigen::Index c = 0; c < out.cols(); ++c) out(r, c) = v[static_cast<std::size_t>(c)];
  }
}

}  // namespace

Json weightsToJson(const NeuroWeights& w) {
  const Mlp& m = w.net;
  // nlohmann::json writes doubles in their shortest form that reads back exactly.
  return Json{{"format", kFormat},
              {"version", 1},
              {"inputs", std::string(inputSetName(w.inputs))},
              {"input_count", m.inputs()},
              {"hidden", m.hidden()},
              {"outputs", m.outputs()},
              {"position_scale_mm", w.scales.positionMm},
              {"error_scale_mm", w.scales.errorMm},
              {"passes", w.passes},
              {"hidden_weights", rows(m.V())},
              {"hidden_thresholds", list(m.xiHidden())},
              {"output_weights", rows(m.W())},
              {"output_thresholds", list(m.xiOut())}};
}

NeuroWeights weightsFromJson(const JsonNode& root) {
  root.allowOnly({"format", "version", "inputs", "input_count", "hidden", "outputs", "position_scale_mm",
                  "error_scale_mm", "passes", "hidden_weights", "hidden_thresholds", "output_weights",
                  "output_thresholds"});
  JsonNode fmt = root.at("format");
  if (fmt.string() != kFormat) fmt.fail(std::string("not a neuro weights file: format must be '") + kFormat + "'");
  JsonNode ver = root.at("version");
  if (ver.integer() != 1) ver.fail("unsupported neuro weights version " + std::to_string(ver.integer()) + " (known: 1)");

  NeuroWeights w;
  JsonNode in = root.at("inputs");
  try {
    w.inputs = inputSetFromName(in.string());
  } catch (const std::invalid_argument&) {
    in.fail("unknown input set '" + in.string() + "' (known: paper, errors, paper_errors)");
  }
  const int l1 = readCount(root, "input_count");
  const int l2 = readCount(root, "hidden");
  const int k = readCount(root, "outputs");
  if (k != 2 && k != 3) root.at("outputs").fail("outputs must be 2 or 3 (one per axis)");
  if (l1 != inputCount(w.inputs, k))
    root.at("input_count").fail("input set '" + in.string() + "' with " + std::to_string(k) + " axes has " +
                                std::to_string(inputCount(w.inputs, k)) + " inputs, not " + std::to_string(l1));
  w.scales.positionMm = readPositive(root, "position_scale_mm");
  w.scales.errorMm = readPositive(root, "error_scale_mm");
  JsonNode passes = root.at("passes");
  if (passes.integer() < 0) passes.fail("passes must be >= 0");
  w.passes = static_cast<int>(passes.integer());

  w.net.resize(l1, l2, k);
  readRows(root, "hidden_weights", w.net.V());
  readList(root, "hidden_thresholds", w.net.xiHidden());
  readRows(root, "output_weights", w.net.W());
  readList(root, "output_thresholds", w.net.xiOut());
  return w;
}

void saveWeights(const NeuroWeights& w, const std::string& fileName) {
  // Written next to the target and renamed, so a failed write never leaves half a file.
  const std::filesystem::path target(fileName);
  std::filesystem::path tmp = target;
  tmp += ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(SourceLoc{fileName, 0, 0}, "cannot write the neuro weights file");
    out << weightsToJson(w).dump(1) << "\n";
    if (!out) throw InputError(SourceLoc{fileName, 0, 0}, "cannot write the neuro weights file");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(SourceLoc{fileName, 0, 0}, "cannot write the neuro weights file");
  }
}

NeuroWeights loadWeights(const std::string& fileName) {
  auto doc = JsonDoc::load(fileName);
  return weightsFromJson(doc->root());
}

// ---- WeightsCapture ----

namespace {
thread_local WeightsCapture* tCapture = nullptr;
}

WeightsCapture::WeightsCapture() : outer_(tCapture) { tCapture = this; }
WeightsCapture::~WeightsCapture() { tCapture = outer_; }

bool WeightsCapture::active() { return tCapture != nullptr; }

void WeightsCapture::offer(const NeuroWeights& w) {
  if (!tCapture) return;
  tCapture->weights_ = w;
  tCapture->has_ = true;
}

}  // namespace cl::neuro
