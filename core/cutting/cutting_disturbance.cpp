#include "cutting/cutting_disturbance.h"

#include <cmath>
#include <filesystem>
#include <system_error>
#include <functional>
#include <numbers>

#include "cutting/num_text.h"

namespace cl {

using cutting::Coefficients;
using cutting::CuttingConditions;

const ModelDesc& cuttingDisturbanceDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "cutting";
    m.type = "end_mill";
    m.label = "End-milling force";
    m.doc = "Time-varying end-milling force of seed 003 eqs 1-7 on the X/Y axes, at the current feed";
    m.params = {
        ParamDesc::real("diameter_mm", "Tool diameter", "mm", 16, 0, 100, "End-mill diameter D (seed 003 Table 1: 16, 20 mm)")
            .exclusiveMin(),
        ParamDesc::integer("flutes", "Flutes", 2, 1, 12, "Number of flutes N_f (seed 003 eq 5; the paper's tests: 2)"),
        ParamDesc::real("helix_deg", "Helix angle", "deg", 30, 0, 75, "Helix angle alpha_hx (seed 003 eq 5)"),
        ParamDesc::real("radial_depth_mm", "Radial depth", "mm", 2, 0, 100, "Radial depth of cut RD, at most the diameter")
            .exclusiveMin()
            .tune(),
        ParamDesc::real("axial_depth_mm", "Axial depth", "mm", 20, 0, 100, "Axial depth of cut AD").exclusiveMin().tune(),
        ParamDesc::real("spindle_rpm", "Spindle speed", "rpm", 600, 0, 60000, "Spindle speed n").exclusiveMin().tune(),
        ParamDesc::choice("milling", "Milling", {"down", "up"}, "down",
                          "down: climb milling, the work on the right of the path; up: conventional, work on the left"),
        ParamDesc::real("kt_n_per_mm2", "K_T", "N/mm^2", 0, 0, 1e5,
                        "Specific tangential cutting force K_T (seed 003 eq 4); with kr, instead of model")
            .exclusiveMin()
            .opt(),
        ParamDesc::real("kr", "K_R", "", 0, 0, 10, "Radial to tangential force ratio K_R (seed 003 eq 3)").opt(),
        ParamDesc::text("model", "Coefficient model", "",
                        "Model file written by 'contourlab-cli cutting fit --out' (K_T, K_R over conditions)")
            .opt(),
        ParamDesc::integer("discs", "Axial discs", 20, 1, 500, "Axial slices N_z of the helical flutes (seed 003 eq 5)"),
    };
    return m;
  }();
  return d;
}

struct CuttingDisturbance::Source {
  ParamValues values;
  // Throws an InputError about `key` (at its place when there is one).
  std::function<void(const std::string& key, const std::string& message)> fail;
};

namespace {

CuttingConditions conditionsFrom(const ParamValues& v) {
  CuttingConditions c;
  c.diameterMm = v.get("diameter_mm");
  c.flutes = static_cast<int>(v.get("flutes"));
  c.helixDeg = v.get("helix_deg");
  c.radialDepthMm = v.get("radial_depth_mm");
  c.axialDepthMm = v.get("axial_depth_mm");
  c.spindleRpm = v.get("spindle_rpm");
  c.mode = v.text("milling") == "up" ? cutting::MillingMode::Up : cutting::MillingMode::Down;
  return c;
}

const CuttingConditions& checked(const CuttingConditions& c, const std::function<void(const std::string&, const std::string&)>& fail) {
  if (c.radialDepthMm > c.diameterMm)
    fail("radial_depth_mm", "radial_depth_mm = " + cutting::numText(c.radialDepthMm) +
                                " is larger than diameter_mm = " + cutting::numText(c.diameterMm));
  return c;
}

}  // namespace

CuttingDisturbance::CuttingDisturbance(const Source& src, const std::string& baseDir)
    : cond_(checked(conditionsFrom(src.values), src.fail)),
      geom_(cond_, static_cast<int>(src.values.get("discs"))),
      omega_(2.0 * std::numbers::pi * cond_.spindleRpm / 60.0) {
  const ParamValues& v = src.values;
  bool kt = v.has("kt_n_per_mm2"), kr = v.has("kr"), model = v.has("model");
  if (model && (kt || kr))
    src.fail("model", "give either kt_n_per_mm2 and kr, or model, not both");
  if (model) {
    std::filesystem::path p(v.text("model"));
    if (p.is_relative() && !baseDir.empty()) p = std::filesystem::path(baseDir) / p;
    std::error_code ec;  // a name the system refuses is a located error too, not an escape
    if (!std::filesystem::is_regular_file(p, ec)) {
      // libstdc++ reports a missing file (or folder) through ec as well: that is "not found".
      const bool missing = !ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
      src.fail("model", "model file '" + v.text("model") + "' " + (missing ? "not found" : "cannot be opened: " + ec.message()) +
                            " (looked for " + p.string() + ")");
    }
    model_ = cutting::loadModel(p.string());  // errors are located in the model file
  } else if (kt && kr) {
    fixed_ = Coefficients{v.get("kt_n_per_mm2"), v.get("kr")};
  } else if (kt || kr) {
    src.fail(kt ? "kt_n_per_mm2" : "kr", std::string("missing ") + (kt ? "kr" : "kt_n_per_mm2") +
                                             ": fixed coefficients need both kt_n_per_mm2 and kr");
  } else {
    src.fail("", "the cutting force needs kt_n_per_mm2 and kr, or a model file");
  }
}

namespace {

ParamValues readJson(const JsonNode& node) {
  ParamValues v = readParams(node, cuttingDisturbanceDesc(), {"type"});
  if (node.has("type") && node.at("type").string() != "end_mill")
    node.at("type").fail(node.at("type").name() + " = \"" + node.at("type").string() + "\" must be \"end_mill\"");
  return v;
}

ParamValues withDefaults(const ParamValues& given) {
  checkParams(given, cuttingDisturbanceDesc(), "disturbance.cutting");
  ParamValues v = defaultValues(cuttingDisturbanceDesc());
  for (const auto& [k, x] : given.numbers()) v.set(k, x);
  for (const auto& [k, s] : given.texts()) v.setText(k, s);
  return v;
}

}  // namespace

CuttingDisturbance::CuttingDisturbance(const JsonNode& node, const std::string& baseDir)
    : CuttingDisturbance(Source{readJson(node),
                                [node](const std::string& key, const std::string& msg) {
                                  if (!key.empty() && node.has(key)) node.at(key).fail(msg);
                                  node.fail(msg);
                                }},
                         baseDir) {}

CuttingDisturbance::CuttingDisturbance(const ParamValues& values, const std::string& baseDir)
    : CuttingDisturbance(Source{withDefaults(values),
                                [](const std::string& key, const std::string& msg) {
                                  throw InputError({}, "disturbance.cutting" + (key.empty() ? "" : "." + key) + ": " + msg);
                                }},
                         baseDir) {}

Coefficients CuttingDisturbance::coefficientsAt(double feedPerToothMm) const {
  if (!model_) return fixed_;
  CuttingConditions c = cond_;
  cutting::ModelInputs in = cutting::inputsOf(c);
  in.f = feedPerToothMm;
  return model_->predict(in);
}

Eigen::Vector2d CuttingDisturbance::meanForce(const Eigen::Vector2d& feedDir, double feedRateMmS) const {
  double len = feedDir.norm();
  if (!(feedRateMmS > 0.0) || !(len > 1e-12)) return Eigen::Vector2d::Zero();
  CuttingConditions c = cond_;
  c.feedMmMin = 60.0 * feedRateMmS;
  cutting::Forces fr = cutting::averageForces(c, coefficientsAt(c.feedPerToothMm()));
  Eigen::Vector2d t = feedDir / len;
  return fr.fx * t + fr.fy * Eigen::Vector2d(-t.y(), t.x());
}

Eigen::Vector2d CuttingDisturbance::force(double tS, const Eigen::Vector2d& feedDir, double feedRateMmS) {
  double len = feedDir.norm();
  if (!(feedRateMmS > 0.0) || !(len > 1e-12)) return Eigen::Vector2d::Zero();
  double f = 60.0 * feedRateMmS / (cond_.spindleRpm * cond_.flutes);  // mm/tooth
  if (f != cachedF_) {
    cachedK_ = coefficientsAt(f);
    cachedF_ = f;
  }
  cutting::Forces fr = geom_.forces(omega_ * tS, cachedK_, f);
  Eigen::Vector2d t = feedDir / len;
  Eigen::Vector2d n(-t.y(), t.x());  // left normal
  return fr.fx * t + fr.fy * n;
}

}  // namespace cl
