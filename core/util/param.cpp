#include "util/param.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cl {

ParamDesc ParamDesc::real(std::string key, std::string label, std::string unit, double def,
                          double min, double max, std::string doc) {
  ParamDesc d;
  d.key = std::move(key);
  d.label = std::move(label);
  d.unit = std::move(unit);
  d.kind = ParamKind::Real;
  d.def = def;
  d.min = min;
  d.max = max;
  d.doc = std::move(doc);
  return d;
}

ParamDesc ParamDesc::integer(std::string key, std::string label, double def, double min, double max,
                             std::string doc) {
  ParamDesc d = real(std::move(key), std::move(label), "", def, min, max, std::move(doc));
  d.kind = ParamKind::Integer;
  d.step = 1;
  return d;
}

ParamDesc ParamDesc::boolean(std::string key, std::string label, bool def, std::string doc) {
  ParamDesc d = real(std::move(key), std::move(label), "", def ? 1.0 : 0.0, 0, 1, std::move(doc));
  d.kind = ParamKind::Bool;
  return d;
}

ParamDesc ParamDesc::choice(std::string key, std::string label, std::vector<std::string> choices,
                            std::string def, std::string doc) {
  ParamDesc d;
  d.key = std::move(key);
  d.label = std::move(label);
  d.kind = ParamKind::Choice;
  d.choices = std::move(choices);
  d.defText = std::move(def);
  d.doc = std::move(doc);
  return d;
}

ParamDesc ParamDesc::text(std::string key, std::string label, std::string def, std::string doc) {
  ParamDesc d;
  d.key = std::move(key);
  d.label = std::move(label);
  d.kind = ParamKind::Text;
  d.defText = std::move(def);
  d.doc = std::move(doc);
  return d;
}

static std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// "a, b or c".
static std::string choiceList(const ParamDesc& p) {
  std::string list;
  for (std::size_t i = 0; i < p.choices.size(); ++i)
    list += (i ? (i + 1 == p.choices.size() ? " or " : ", ") : "") + p.choices[i];
  return list;
}

std::string ParamDesc::rangeText() const {
  bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (!lo && !hi) return {};
  std::string s;
  if (lo) s += num(min) + (minExclusive ? " < " : " <= ");
  s += "value";
  if (hi) s += " <= " + num(max);
  return s;
}

bool ParamDesc::inRange(double v) const {
  if (!std::isfinite(v)) return false;
  if (minExclusive ? !(v > min) : !(v >= min)) return false;
  return v <= max;
}

const ParamDesc* ModelDesc::find(std::string_view key) const {
  for (const auto& p : params)
    if (p.key == key) return &p;
  return nullptr;
}

// ---------------------------------------------------------------- ParamValues

bool ParamValues::has(std::string_view key) const {
  for (const auto& [k, v] : num_)
    if (k == key) return true;
  for (const auto& [k, v] : txt_)
    if (k == key) return true;
  return false;
}

double ParamValues::get(std::string_view key) const {
  for (const auto& [k, v] : num_)
    if (k == key) return v;
  throw std::out_of_range("parameter '" + std::string(key) + "' is not set");
}

double ParamValues::get(std::string_view key, double fallback) const {
  for (const auto& [k, v] : num_)
    if (k == key) return v;
  return fallback;
}

const std::string& ParamValues::text(std::string_view key) const {
  for (const auto& [k, v] : txt_)
    if (k == key) return v;
  throw std::out_of_range("parameter '" + std::string(key) + "' is not set");
}

void ParamValues::set(std::string_view key, double v) {
  for (auto& [k, x] : num_)
    if (k == key) {
      x = v;
      return;
    }
  num_.emplace_back(std::string(key), v);
}

void ParamValues::setText(std::string_view key, std::string v) {
  for (auto& [k, x] : txt_)
    if (k == key) {
      x = std::move(v);
      return;
    }
  txt_.emplace_back(std::string(key), std::move(v));
}

void ParamValues::erase(std::string_view key) {
  std::erase_if(num_, [&](const auto& p) { return p.first == key; });
  std::erase_if(txt_, [&](const auto& p) { return p.first == key; });
}

ParamValues defaultValues(const ModelDesc& desc) {
  ParamValues v;
  for (const auto& p : desc.params) {
    if (p.optional) continue;
    if (p.kind == ParamKind::Choice || p.kind == ParamKind::Text) v.setText(p.key, p.defText);
    else v.set(p.key, p.def);
  }
  return v;
}

ParamValues readParams(const JsonNode& node, const ModelDesc& desc,
                       const std::vector<std::string_view>& extraKeys) {
  std::vector<std::string_view> allowed(extraKeys.begin(), extraKeys.end());
  for (const auto& p : desc.params) allowed.push_back(p.key);
  node.allowOnly(allowed);
  ParamValues out = defaultValues(desc);
  for (const auto& p : desc.params) {
    if (!node.has(p.key)) {
      if (p.required) node.fail("missing key '" + p.key + "' in " + node.name());
      continue;
    }
    JsonNode v = node.at(p.key);
    switch (p.kind) {
      case ParamKind::Real: {
        double x = v.number();
        if (!p.inRange(x))
          v.fail(v.name() + " = " + num(x) + " is out of range: needs " + p.rangeText() +
                 (p.unit.empty() ? "" : " (" + p.unit + ")"));
        out.set(p.key, x);
        break;
      }
      case ParamKind::Integer: {
        double x = static_cast<double>(v.integer());
        if (!p.inRange(x)) v.fail(v.name() + " = " + num(x) + " is out of range: needs " + p.rangeText());
        out.set(p.key, x);
        break;
      }
      case ParamKind::Bool:
        out.set(p.key, v.boolean() ? 1.0 : 0.0);
        break;
      case ParamKind::Choice: {
        std::string s = v.string();
        bool ok = false;
        for (const auto& c : p.choices) ok = ok || c == s;
        if (!ok) v.fail(v.name() + " = \"" + s + "\" is not one of " + choiceList(p));
        out.setText(p.key, s);
        break;
      }
      case ParamKind::Text:
        out.setText(p.key, v.string());
        break;
    }
  }
  return out;
}

std::optional<ParamProblem> findParamProblem(const ParamValues& values, const ModelDesc& desc,
                                             const std::string& where) {
  auto path = [&](const std::string& k) { return where.empty() ? k : where + "." + k; };
  auto unknown = [&](const std::string& k) {
    return ParamProblem{path(k), (where.empty() ? std::string("scenario") : where) + ": unknown parameter '" + k + "'"};
  };
  for (const auto& [k, x] : values.numbers()) {
    const ParamDesc* p = desc.find(k);
    if (!p) return unknown(k);
    if (!p->inRange(x)) return ParamProblem{path(k), path(k) + " = " + num(x) + " is out of range: needs " + p->rangeText()};
  }
  for (const auto& [k, s] : values.texts()) {
    const ParamDesc* p = desc.find(k);
    if (!p) return unknown(k);
    if (p->kind == ParamKind::Choice) {
      bool ok = false;
      for (const auto& c : p->choices) ok = ok || c == s;
      if (!ok) return ParamProblem{path(k), path(k) + " = \"" + s + "\" is not one of " + choiceList(*p)};
    }
  }
  return std::nullopt;
}

void checkParams(const ParamValues& values, const ModelDesc& desc, const std::string& where) {
  if (auto p = findParamProblem(values, desc, where)) throw InputError({}, p->message);
}

Json writeParams(const ModelConfig& cfg, const ModelDesc& desc) {
  Json j = Json::object();
  j["type"] = cfg.type;
  for (const auto& p : desc.params) {
    if (!cfg.values.has(p.key)) continue;
    switch (p.kind) {
      case ParamKind::Real: j[p.key] = cfg.values.get(p.key); break;
      case ParamKind::Integer: j[p.key] = static_cast<long long>(cfg.values.get(p.key)); break;
      case ParamKind::Bool: j[p.key] = cfg.values.get(p.key) != 0.0; break;
      case ParamKind::Choice:
      case ParamKind::Text: j[p.key] = cfg.values.text(p.key); break;
    }
  }
  return j;
}

namespace detail {

void paramBindingMismatch(const ModelDesc& desc, const ParamDesc& p, const char* structName) {
  throw std::logic_error(desc.family + " '" + desc.type + "': parameter '" + p.key +
                         "' is bound to another struct than " + structName);
}

void badChoice(const ParamDesc& p, const std::string& value) {
  throw InputError({}, p.key + " = \"" + value + "\" is not one of " + choiceList(p));
}

}  // namespace detail

const ModelDesc* findModel(const std::vector<const ModelDesc*>& table, std::string_view type) {
  for (const ModelDesc* d : table)
    if (d->type == type) return d;
  return nullptr;
}

std::string listTypes(const std::vector<const ModelDesc*>& table) {
  std::string s;
  for (std::size_t i = 0; i < table.size(); ++i)
    s += (i ? (i + 1 == table.size() ? " or " : ", ") : "") + table[i]->type;
  return s;
}

}  // namespace cl
