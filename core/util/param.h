// Parameter descriptions, declared once per model and used by the scenario reader
// (validation, defaults), the scenario writer, docs/scenario.md and the GUI panels
// (labels with units, ranges, slider scale, tooltips).
#pragma once

#include <concepts>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "util/json_doc.h"

namespace cl {

enum class ParamKind { Real, Integer, Bool, Choice, Text };

struct ParamDesc;
class ParamValues;

// The member of a plain params struct that a ParamDesc is bound to (see the typed
// builders below): moves one value between ParamValues and the struct. Made by the
// builders, never by hand.
struct ParamField {
  const std::type_info* owner = nullptr;  // the params struct
  // Sets the member from `values`, or from the description's default when the key
  // is absent (optional keys that are absent leave the member as the struct has it:
  // its "off" value).
  std::function<void(void* obj, const ParamValues& values, const ParamDesc& desc)> load;
  // Writes the member into `values` (an optional member at its "off" value is left out).
  std::function<void(const void* obj, ParamValues& values, const ParamDesc& desc)> store;
};

namespace detail {
template <class P, class A>
std::shared_ptr<const ParamField> numberField(A access);
}  // namespace detail

// One name of a Choice parameter and the enum value it stands for.
template <class E>
struct ChoiceName {
  const char* name;
  E value;
};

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
  bool file = false;          // Text kind naming a file (relative to the scenario's folder) that must exist
  std::vector<std::string> choices;  // for Choice
  std::string defText;               // default for Choice / Text
  std::string doc;                   // one sentence, with the seed equation it comes from
  std::shared_ptr<const ParamField> field;  // the bound struct member, if any

  // Builders so descriptions read as one line each.
  static ParamDesc real(std::string key, std::string label, std::string unit, double def,
                        double min, double max, std::string doc);
  ParamDesc& exclusiveMin() { minExclusive = true; return *this; }
  ParamDesc& log() { logScale = true; return *this; }
  ParamDesc& tune() { tunable = true; return *this; }
  ParamDesc& opt() { optional = true; return *this; }
  ParamDesc& req() { required = true; return *this; }
  ParamDesc& arr() { array = true; return *this; }
  ParamDesc& fileName() { file = true; return *this; }
  ParamDesc& withStep(double s) { step = s; return *this; }
  static ParamDesc integer(std::string key, std::string label, double def, double min, double max,
                           std::string doc);
  static ParamDesc boolean(std::string key, std::string label, bool def, std::string doc);
  static ParamDesc choice(std::string key, std::string label, std::vector<std::string> choices,
                          std::string def, std::string doc);
  static ParamDesc text(std::string key, std::string label, std::string def, std::string doc);

  // The same builders bound to a member of a params struct P: `real(&CecParams::kp,
  // "kp", ...)`. The key, default and range are written once, here; paramsFrom<P>()
  // fills a P from ParamValues and valuesFrom() writes one back. Real members are
  // floating point, Integer members integral, Bool members bool, Text members
  // std::string; a Choice member is either std::string or an enum with its names.
  template <class P, class M>
  static ParamDesc real(M P::*m, std::string key, std::string label, std::string unit, double def,
                        double min, double max, std::string doc);
  template <class P, class M>
  static ParamDesc integer(M P::*m, std::string key, std::string label, double def, double min,
                           double max, std::string doc);
  template <class P>
  static ParamDesc boolean(bool P::*m, std::string key, std::string label, bool def, std::string doc);
  template <class P>
  static ParamDesc choice(std::string P::*m, std::string key, std::string label,
                          std::vector<std::string> choices, std::string def, std::string doc);
  template <class P, class E>
    requires std::is_enum_v<E>
  static ParamDesc choice(E P::*m, std::string key, std::string label, std::vector<ChoiceName<E>> names,
                          E def, std::string doc);
  template <class P>
  static ParamDesc text(std::string P::*m, std::string key, std::string label, std::string def,
                        std::string doc);
  // Binds a Real, Integer or Bool description to a number that is not a direct
  // member: `access(P&)` returns a reference to it (e.g. a member of a member).
  template <class P, class A>
  ParamDesc& bindNumber(A access) {
    field = detail::numberField<P>(access);
    return *this;
  }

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

// The first value set in code (e.g. by the GUI) that its description refuses:
// an unknown key, a number out of range, a choice not listed. `key` is the
// parameter's key path (where.key, or key when `where` is empty); the message
// names it.
struct ParamProblem {
  std::string key;
  std::string message;
};
std::optional<ParamProblem> findParamProblem(const ParamValues& values, const ModelDesc& desc,
                                             const std::string& where);
// The same as an InputError (without a place).
void checkParams(const ParamValues& values, const ModelDesc& desc, const std::string& where);

// Writes all values (type first) as a JSON object.
Json writeParams(const ModelConfig& cfg, const ModelDesc& desc);

// A params struct P filled from `values` through the members bound in `desc`;
// keys absent from `values` take the description's defaults. Every bound parameter
// of `desc` must be bound to P (a mismatch is a programming error: std::logic_error).
template <class P>
P paramsFrom(const ModelDesc& desc, const ParamValues& values);
// The values of a params struct, every bound parameter written (optional ones only
// when set).
template <class P>
ParamValues valuesFrom(const ModelDesc& desc, const P& params);

// Finds a model of a family by type in a table; returns nullptr if absent.
const ModelDesc* findModel(const std::vector<const ModelDesc*>& table, std::string_view type);
// "a, b or c" for messages.
std::string listTypes(const std::vector<const ModelDesc*>& table);

// ---------------------------------------------------------------- binding (templates)

namespace detail {

[[noreturn]] void paramBindingMismatch(const ModelDesc& desc, const ParamDesc& p, const char* structName);
[[noreturn]] void badChoice(const ParamDesc& p, const std::string& value);

// The member value that means "absent" for an optional parameter: what a
// value-initialised P holds there.
template <class P, class M>
M offValue(M P::*m) {
  static const P zero{};
  return zero.*m;
}

// `access(P&)` returns a reference to the bound number (a member, or a member of one).
template <class P, class A>
std::shared_ptr<const ParamField> numberField(A access) {
  using M = std::remove_reference_t<decltype(access(std::declval<P&>()))>;
  static_assert(std::is_arithmetic_v<M>, "a Real, Integer or Bool parameter binds to a number or a bool");
  auto f = std::make_shared<ParamField>();
  f->owner = &typeid(P);
  f->load = [access](void* obj, const ParamValues& v, const ParamDesc& d) {
    P& p = *static_cast<P*>(obj);
    double x = d.def;
    if (v.has(d.key)) x = v.get(d.key);
    else if (d.optional) return;
    if constexpr (std::is_same_v<M, bool>) access(p) = x != 0.0;
    else access(p) = static_cast<M>(x);
  };
  f->store = [access](const void* obj, ParamValues& v, const ParamDesc& d) {
    P& p = *static_cast<P*>(const_cast<void*>(obj));  // read only
    if (d.optional) {
      P zero{};
      if (access(p) == access(zero)) return;
    }
    v.set(d.key, static_cast<double>(access(p)));
  };
  return f;
}

template <class P, class M>
std::shared_ptr<const ParamField> numberField(M P::*m) {
  return numberField<P>([m](P& p) -> M& { return p.*m; });
}

template <class P>
std::shared_ptr<const ParamField> stringField(std::string P::*m) {
  auto f = std::make_shared<ParamField>();
  f->owner = &typeid(P);
  f->load = [m](void* obj, const ParamValues& v, const ParamDesc& d) {
    P& p = *static_cast<P*>(obj);
    if (v.has(d.key)) p.*m = v.text(d.key);
    else if (!d.optional) p.*m = d.defText;
  };
  f->store = [m](const void* obj, ParamValues& v, const ParamDesc& d) {
    const P& p = *static_cast<const P*>(obj);
    if (d.optional && p.*m == offValue(m)) return;
    v.setText(d.key, p.*m);
  };
  return f;
}

}  // namespace detail

template <class P, class M>
ParamDesc ParamDesc::real(M P::*m, std::string key, std::string label, std::string unit, double def,
                          double min, double max, std::string doc) {
  static_assert(std::is_floating_point_v<M>, "a Real parameter binds to a floating-point member");
  ParamDesc d = real(std::move(key), std::move(label), std::move(unit), def, min, max, std::move(doc));
  d.field = detail::numberField(m);
  return d;
}

template <class P, class M>
ParamDesc ParamDesc::integer(M P::*m, std::string key, std::string label, double def, double min, double max,
                             std::string doc) {
  static_assert(std::is_integral_v<M> && !std::is_same_v<M, bool>, "an Integer parameter binds to an integral member");
  ParamDesc d = integer(std::move(key), std::move(label), def, min, max, std::move(doc));
  d.field = detail::numberField(m);
  return d;
}

template <class P>
ParamDesc ParamDesc::boolean(bool P::*m, std::string key, std::string label, bool def, std::string doc) {
  ParamDesc d = boolean(std::move(key), std::move(label), def, std::move(doc));
  d.field = detail::numberField(m);
  return d;
}

template <class P>
ParamDesc ParamDesc::choice(std::string P::*m, std::string key, std::string label, std::vector<std::string> choices,
                            std::string def, std::string doc) {
  ParamDesc d = choice(std::move(key), std::move(label), std::move(choices), std::move(def), std::move(doc));
  d.field = detail::stringField(m);
  return d;
}

template <class P, class E>
  requires std::is_enum_v<E>
ParamDesc ParamDesc::choice(E P::*m, std::string key, std::string label, std::vector<ChoiceName<E>> names, E def,
                            std::string doc) {
  std::vector<std::string> choices;
  std::string defName;
  for (const auto& n : names) {
    choices.emplace_back(n.name);
    if (n.value == def) defName = n.name;
  }
  ParamDesc d = choice(std::move(key), std::move(label), std::move(choices), std::move(defName), std::move(doc));
  auto f = std::make_shared<ParamField>();
  f->owner = &typeid(P);
  f->load = [m, names](void* obj, const ParamValues& v, const ParamDesc& pd) {
    P& p = *static_cast<P*>(obj);
    if (!v.has(pd.key) && pd.optional) return;
    const std::string& s = v.has(pd.key) ? v.text(pd.key) : pd.defText;
    for (const auto& n : names)
      if (s == n.name) {
        p.*m = n.value;
        return;
      }
    detail::badChoice(pd, s);
  };
  f->store = [m, names](const void* obj, ParamValues& v, const ParamDesc& pd) {
    const P& p = *static_cast<const P*>(obj);
    if (pd.optional && p.*m == detail::offValue(m)) return;
    for (const auto& n : names)
      if (p.*m == n.value) {
        v.setText(pd.key, n.name);
        return;
      }
  };
  d.field = std::move(f);
  return d;
}

template <class P>
ParamDesc ParamDesc::text(std::string P::*m, std::string key, std::string label, std::string def, std::string doc) {
  ParamDesc d = text(std::move(key), std::move(label), std::move(def), std::move(doc));
  d.field = detail::stringField(m);
  return d;
}

template <class P>
P paramsFrom(const ModelDesc& desc, const ParamValues& values) {
  P p{};
  for (const ParamDesc& d : desc.params) {
    if (!d.field) continue;
    if (*d.field->owner != typeid(P)) detail::paramBindingMismatch(desc, d, typeid(P).name());
    d.field->load(&p, values, d);
  }
  return p;
}

template <class P>
ParamValues valuesFrom(const ModelDesc& desc, const P& params) {
  ParamValues v;
  for (const ParamDesc& d : desc.params) {
    if (!d.field) continue;
    if (*d.field->owner != typeid(P)) detail::paramBindingMismatch(desc, d, typeid(P).name());
    d.field->store(&params, v, d);
  }
  return v;
}

}  // namespace cl
