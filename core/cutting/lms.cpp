#include "cutting/lms.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace cl::cutting {

namespace {

// Variables of the polynomial, in the order of ModelInputs' use in the terms.
enum Var { RD, AD, F, D, V, NVars };

// Each term as a product of at most two variables (-1 = none).
struct TermVars {
  int a, b;
};
constexpr std::array<TermVars, LmsModel::kMaxTerms> kTermVars = {{
    {-1, -1}, {RD, -1}, {AD, -1}, {F, -1}, {RD, AD}, {F, RD}, {F, AD}, {RD, RD}, {AD, AD}, {F, F},
    {D, -1}, {V, -1}}};
constexpr std::array<const char*, LmsModel::kMaxTerms> kTermNames = {
    "1", "rd", "ad", "f", "rd*ad", "f*rd", "f*ad", "rd^2", "ad^2", "f^2", "d", "v"};

std::array<double, NVars> varsOf(const ModelInputs& in) { return {in.rd, in.ad, in.f, in.d, in.v}; }

double termValue(const TermVars& t, const std::array<double, NVars>& x) {
  double v = 1.0;
  if (t.a >= 0) v *= x[static_cast<std::size_t>(t.a)];
  if (t.b >= 0) v *= x[static_cast<std::size_t>(t.b)];
  return v;
}

// Index of the term that is the product of variables a and b (either order).
int termIndex(int a, int b, int nterms) {
  for (int p = 0; p < nterms; ++p) {
    const TermVars& t = kTermVars[static_cast<std::size_t>(p)];
    if ((t.a == a && t.b == b) || (t.a == b && t.b == a)) return p;
  }
  return -1;  // cannot happen: both term sets are closed under shifts of the variables
}

const Json& unitsJson() {
  static const Json u = {{"diameter", "mm"},          {"radial_depth", "mm"}, {"axial_depth", "mm"},
                         {"feed_per_tooth", "mm"},    {"cutting_speed", "m/min"},
                         {"kt", "N/mm^2"},            {"kr", "1"}};
  return u;
}

}  // namespace

const char* LmsModel::termName(int term) { return kTermNames[static_cast<std::size_t>(term)]; }

std::array<double, LmsModel::kMaxTerms> LmsModel::termValues(const ModelInputs& in) {
  std::array<double, kMaxTerms> out{};
  auto x = varsOf(in);
  for (std::size_t p = 0; p < out.size(); ++p) out[p] = termValue(kTermVars[p], x);
  return out;
}

LmsModel::LmsModel(LmsKind kind, std::vector<double> kt, std::vector<double> kr, int rank, int samples)
    : kind_(kind), kt_(std::move(kt)), kr_(std::move(kr)), rank_(rank), samples_(samples) {
  std::size_t n = static_cast<std::size_t>(termCount(kind));
  kt_.resize(n, 0.0);
  kr_.resize(n, 0.0);
}

Coefficients LmsModel::predict(const ModelInputs& in) const {
  auto phi = termValues(in);
  Coefficients k;
  for (std::size_t p = 0; p < kt_.size(); ++p) {
    k.ktNmm2 += kt_[p] * phi[p];
    k.kr += kr_[p] * phi[p];
  }
  return k;
}

Json LmsModel::toJson() const {
  Json terms = Json::array();
  for (int p = 0; p < termCount(kind_); ++p) terms.push_back(termName(p));
  Json j = {{"format", kModelFormat}, {"version", 1}, {"method", std::string(method())},
            {"units", unitsJson()},  {"terms", terms}, {"kt_n_per_mm2", kt_}, {"kr", kr_}};
  if (samples_ > 0) {
    j["rank"] = rank_;
    j["samples"] = samples_;
  }
  return j;
}

LmsModel LmsModel::fromJson(const JsonNode& root) {
  std::string method = root.at("method").string();
  if (method != "lms-a" && method != "lms-b") root.at("method").fail("method must be \"lms-a\" or \"lms-b\"");
  LmsKind kind = method == "lms-a" ? LmsKind::A : LmsKind::B;
  checkModelHeader(root, method);
  root.allowOnly({"format", "version", "method", "units", "terms", "kt_n_per_mm2", "kr", "rank", "samples", "source"});
  const std::size_t n = static_cast<std::size_t>(termCount(kind));
  if (root.has("units") && root.at("units").json() != unitsJson())
    root.at("units").fail("units must be " + unitsJson().dump() + " (the only units the model is written in)");
  if (root.has("terms")) {
    JsonNode t = root.at("terms");
    if (!t.isArray() || t.size() != n) t.fail("terms must list the " + std::to_string(n) + " terms of " + method);
    for (std::size_t p = 0; p < n; ++p)
      if (t.at(p).string() != kTermNames[p])
        t.at(p).fail("term " + std::to_string(p) + " of " + method + " is '" + kTermNames[p] + "'");
  }
  auto read = [&](const char* key) {
    JsonNode node = root.at(key);
    std::vector<double> v = node.numbers();
    if (v.size() != n) node.fail(node.name() + " must have " + std::to_string(n) + " coefficients, not " + std::to_string(v.size()));
    return v;
  };
  std::vector<double> kt = read("kt_n_per_mm2"), kr = read("kr");
  int rank = root.has("rank") ? static_cast<int>(root.at("rank").integer()) : 0;
  int samples = root.has("samples") ? static_cast<int>(root.at("samples").integer()) : 0;
  return LmsModel(kind, std::move(kt), std::move(kr), rank, samples);
}

LmsModel fitLms(LmsKind kind, const std::vector<FitSample>& samples) {
  if (samples.empty()) throw InputError({}, "a least-squares fit needs at least one test");
  const int nterms = LmsModel::termCount(kind);
  const Eigen::Index n = static_cast<Eigen::Index>(samples.size());

  // Map every variable to [-1, 1] over the samples: the raw design matrix spans
  // 1e-8 (f^2 in SI) to 1, the normalised one is O(1) in every column.
  std::array<double, NVars> centre{}, half{};
  for (std::size_t j = 0; j < NVars; ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& s : samples) {
      double x = varsOf(s.in)[j];
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    centre[j] = 0.5 * (lo + hi);
    half[j] = 0.5 * (hi - lo);
    // A constant variable adds no information: its normalised value is 0 and the
    // minimum-norm solution gives its terms zero weight.
    if (!(half[j] > 1e-12 * std::max(1.0, std::fabs(centre[j])))) half[j] = 1.0;
  }
  Eigen::MatrixXd A(n, nterms);
  Eigen::MatrixXd Y(n, 2);
  for (Eigen::Index r = 0; r < n; ++r) {
    const FitSample& s = samples[static_cast<std::size_t>(r)];
    auto x = varsOf(s.in);
    std::array<double, NVars> z{};
    for (std::size_t j = 0; j < NVars; ++j) z[j] = (x[j] - centre[j]) / half[j];
    for (int p = 0; p < nterms; ++p) A(r, p) = termValue(kTermVars[static_cast<std::size_t>(p)], z);
    Y(r, 0) = s.k.ktNmm2;
    Y(r, 1) = s.k.kr;
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
  cod.setThreshold(1e-10);
  Eigen::MatrixXd C = cod.solve(Y);  // minimum-norm least-squares solution

  // Expand sum_p C_p z_a z_b with z = (x - m) / h back into the raw monomials.
  std::vector<double> raw[2] = {std::vector<double>(static_cast<std::size_t>(nterms), 0.0),
                                std::vector<double>(static_cast<std::size_t>(nterms), 0.0)};
  const int kConst = 0;
  for (int out = 0; out < 2; ++out) {
    std::vector<double>& c = raw[out];
    auto add = [&](int term, double v) { c[static_cast<std::size_t>(term)] += v; };
    for (int p = 0; p < nterms; ++p) {
      double w = C(p, out);
      const TermVars& t = kTermVars[static_cast<std::size_t>(p)];
      if (t.a < 0) {
        add(kConst, w);
      } else if (t.b < 0) {
        double h = half[static_cast<std::size_t>(t.a)], m = centre[static_cast<std::size_t>(t.a)];
        add(termIndex(t.a, -1, nterms), w / h);
        add(kConst, -w * m / h);
      } else {
        double ha = half[static_cast<std::size_t>(t.a)], ma = centre[static_cast<std::size_t>(t.a)];
        double hb = half[static_cast<std::size_t>(t.b)], mb = centre[static_cast<std::size_t>(t.b)];
        double s = w / (ha * hb);
        add(termIndex(t.a, t.b, nterms), s);
        add(termIndex(t.a, -1, nterms), -s * mb);
        add(termIndex(t.b, -1, nterms), -s * ma);
        add(kConst, s * ma * mb);
      }
    }
  }
  return LmsModel(kind, std::move(raw[0]), std::move(raw[1]), static_cast<int>(cod.rank()),
                  static_cast<int>(samples.size()));
}

}  // namespace cl::cutting
