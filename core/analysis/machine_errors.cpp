#include "analysis/machine_errors.h"

#include <limits>

#include "util/format.h"

namespace cl::analysis {

namespace {
const char* const kAxes[3] = {"x", "y", "z"};
}

const ModelDesc& machineErrorsDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "machine";
    m.type = "machine";
    m.label = "Machine geometry";
    m.doc = "Geometric errors between the table position the axes reach and the actual tool position "
            "(ground truth for circular tests, docs/ballbar.md). The loop does not see them.";
    m.params.push_back(ParamDesc::real("squareness_um_per_m", "XY squareness", "um/m", 0, -1e5, 1e5,
                                       "x_act = x + alpha y: x grows by this per metre of y (the Y axis leans "
                                       "towards +X)."));
    for (const char* a : kAxes)
      m.params.push_back(ParamDesc::real(std::string("scale_ppm.") + a, std::string("Scale error ") + a, "ppm", 0,
                                         -1e5, 1e5, std::string("Actual ") + a + " = (1 + s) commanded " + a + "."));
    for (const char* a : kAxes)
      m.params.push_back(ParamDesc::real(std::string("cyclic_um.") + a, std::string("Cyclic error ") + a, "um", 0,
                                         -1e4, 1e4,
                                         std::string("Amplitude A of A sin(2 pi ") + a + " / L) added to " + a + "."));
    for (const char* a : kAxes)
      m.params.push_back(ParamDesc::real(std::string("cyclic_period_mm.") + a, std::string("Cyclic period ") + a,
                                         "mm", 5, 0, 1e6, "Period L of the cyclic error (e.g. the screw pitch).")
                             .exclusiveMin());
    return m;
  }();
  return d;
}

MachineErrors readMachineErrors(const JsonNode& node) {
  node.requireObject();
  node.allowOnly({"squareness_um_per_m", "scale_ppm", "cyclic_um", "cyclic_period_mm"});
  const ModelDesc& desc = machineErrorsDesc();
  auto value = [&](const JsonNode& v, const std::string& key) {
    const ParamDesc* d = desc.find(key);
    const double x = v.number();
    if (!d->inRange(x)) v.fail("machine." + key + " = " + formatSignificant(x, 6) + " is out of range: needs " + d->rangeText());
    return x;
  };
  MachineErrors m;
  if (node.has("squareness_um_per_m")) m.squarenessUmPerM = value(node.at("squareness_um_per_m"), "squareness_um_per_m");
  auto perAxis = [&](const std::string& key, double* out) {
    if (!node.has(key)) return;
    JsonNode o = node.at(key);
    o.requireObject();
    o.allowOnly({"x", "y", "z"});
    for (int i = 0; i < 3; ++i)
      if (o.has(kAxes[i])) out[i] = value(o.at(kAxes[i]), key + "." + kAxes[i]);
  };
  perAxis("scale_ppm", m.scalePpm);
  perAxis("cyclic_um", m.cyclicUm);
  perAxis("cyclic_period_mm", m.cyclicPeriodMm);
  return m;
}

Json machineErrorsJson(const MachineErrors& m) {
  Json j = Json::object();
  if (m.squarenessUmPerM != 0) j["squareness_um_per_m"] = m.squarenessUmPerM;
  auto perAxis = [&](const char* key, const double* v, double def) {
    Json o = Json::object();
    for (int i = 0; i < 3; ++i)
      if (v[i] != def) o[kAxes[i]] = v[i];
    if (!o.empty()) j[key] = o;
  };
  perAxis("scale_ppm", m.scalePpm, 0);
  perAxis("cyclic_um", m.cyclicUm, 0);
  perAxis("cyclic_period_mm", m.cyclicPeriodMm, 5);
  return j;
}

}  // namespace cl::analysis
