// Parameter descriptions, declared once per model and used by the scenario reader
// (validation, defaults), the scenario writer, docs/scenario.md and the GUI panels
// (labels with units, ranges, slider scale, tooltips).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "util/json_doc.h"

namespace cl {

enum class ParamKind { Real, Integer, Bool, Choice, Text };

struct ParamDesc {
  std::string key;    // JSON key, snake_case
  std::string label;  // short GUI label without unit
  std::string unit;   // "s", "mm/s", "1/s", "N", "N*s/mm", "" for dimensionless
  ParamKind kind = ParamKind::Real;
  double def = 0.0;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minExclusive = false;  // value must be > min (e.g. time constants)
  double step = 0.0;          // GUI step; 0 picks one from the range
  bool logScale = false;      // gains: slider on a log scale
  bool tunable = false;       // offered as a live-tuning slider
  bool optional = false;      // no default: absent means "off" (e.g. saturation)
  bool required = false;      // must be given in the file (no default is used)
  bool array = false;         // Text kind holding a JSON array (points, knots, weights, segments)
  std::vector<std::string> choices;  // for Choice
  std::string defText;               // default for Choice / Text
  std::string doc;                   // one sentence, with the seed equation it comes from

  // Builders so descriptions read as one line each.
  static ParamDesc real(std::string key, std::string label, std::string unit, double def,
                        double min, double max, std::string doc);
  ParamDesc& exclusiveMin() { minExclusive = true; return *this; }
  ParamDesc& log() { logScale = true; return *this; }
  ParamDesc& tune() { tunable = true; return *this; }
  ParamDesc& opt() { optional = true; return *this; }
  ParamDesc& req() { required = true; return *this; }
  ParamDesc& arr() { array = true; return *this; }
  ParamDesc& withStep(double s) { step = s; return *this; }
  static ParamDesc integer(std::string key, std::string label, double def, double min, double max,
                           std::string doc);
  static ParamDesc boolean(std::string key, std::string label, bool def, std::string doc);
  static ParamDesc choice(std::string key, std::string label, std::vector<std::string> choices,
                          std::string def, std::string doc);
  static ParamDesc text(std::string key, std::string label, std::string def, std::string doc);

  // "0 < value", "0 <= value <= 1", ...; empty when unbounded.
  std::string rangeText() const;
  bool inRange(double v) const;
};

// One selectable model (a plant type, a controller type, ...).
struct ModelDesc {
  std::string family;  // "plant", "axis_controller", "contour_controller", "estimator", ...
  std::string type;    // value of the "type" key
  std::string label;   // GUI name
  std::string doc;     // what it is and where it comes from
  std::vector<ParamDesc> params;

  const ParamDesc* find(std::string_view key) const;
};

// Values of one model's parameters, in declaration order. Real, Integer and Bool
// are stored as numbers; Choice and Text as strings. Optional parameters that are
// absent are simply not set.
class ParamValues {
 public:
  bool has(std::string_view key) const;
  double get(std::string_view key) const;  // throws std::out_of_range if unset
  double get(std::string_view key, double fallback) const;
  const std::string& text(std::string_view key) const;
  void set(std::string_view key, double v);
  void setText(std::string_view key, std::string v);
  void erase(std::string_view key);
  const std::vector<std::pair<std::string, double>>& numbers() const { return num_; }
  const std::vector<std::pair<std::string, std::string>>& texts() const { return txt_; }
  bool operator==(const ParamValues&) const = default;

 private:
  std::vector<std::pair<std::string, double>> num_;
  std::vector<std::pair<std::string, std::string>> txt_;
};

// A model choice plus its values: {"type": "pid", "kp": 5, ...}.
struct ModelConfig {
  std::string type;
  ParamValues values;
  bool operator==(const ModelConfig&) const = default;
};

// Defaults of every non-optional parameter.
ParamValues defaultValues(const ModelDesc& desc);

// Reads `node` (an object) against `desc`: every key must be declared (or listed in
// `extraKeys`, e.g. "type"), of the right type and in range. Missing keys get their
// defaults. Errors name the key and its place in the file.
ParamValues readParams(const JsonNode& node, const ModelDesc& desc,
                       const std::vector<std::string_view>& extraKeys = {"type"});

// Checks values set in code (e.g. by the GUI) against the description; throws
// InputError (without a place) naming the first bad key.
void checkParams(const ParamValues& values, const ModelDesc& desc, const std::string& where);

// Writes all values (type first) as a JSON object.
Json writeParams(const ModelConfig& cfg, const ModelDesc& desc);

// Finds a model of a family by type in a table; returns nullptr if absent.
const ModelDesc* findModel(const std::vector<const ModelDesc*>& table, std::string_view type);
// "a, b or c" for messages.
std::string listTypes(const std::vector<const ModelDesc*>& table);

}  // namespace cl
