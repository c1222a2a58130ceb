#include "core/bt/params.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string_view>

namespace vsss::bt {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Double: return "number";
    case ParamType::Int: return "integer";
    case ParamType::Bool: return "boolean";
    case ParamType::String: return "string";
  }
  return "?";
}

namespace {
template <class T>
const T& typed(const std::map<std::string, ParamValue>& values, const std::string& name) {
  const auto it = values.find(name);
  if (it == values.end()) throw std::logic_error("parameter '" + name + "' was not declared");
  const T* v = std::get_if<T>(&it->second);
  if (!v) throw std::logic_error("parameter '" + name + "' read with the wrong type");
  return *v;
}
}  // namespace

double Params::get_double(const std::string& name) const {
  return typed<double>(values_, name);
}
std::int64_t Params::get_int(const std::string& name) const {
  return typed<std::int64_t>(values_, name);
}
bool Params::get_bool(const std::string& name) const {
  return typed<bool>(values_, name);
}
const std::string& Params::get_string(const std::string& name) const {
  return typed<std::string>(values_, name);
}

std::optional<ParamValue> parse_param(ParamType type, const std::string& text) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  switch (type) {
    case ParamType::Double: {
      double v = 0;
      const auto [p, ec] = std::from_chars(first, last, v);
      if (ec != std::errc{} || p != last || !std::isfinite(v)) return std::nullopt;
      return v;
    }
    case ParamType::Int: {
      std::int64_t v = 0;
      const auto [p, ec] = std::from_chars(first, last, v);
      if (ec != std::errc{} || p != last) return std::nullopt;
      return v;
    }
    case ParamType::Bool:
      if (text == "true" || text == "1") return true;
      if (text == "false" || text == "0") return false;
      return std::nullopt;
    case ParamType::String: return text;
  }
  return std::nullopt;
}

std::string param_to_string(const ParamValue& v) {
  struct {
    std::string operator()(double d) const {
      char buf[64];
      const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, d);
      return std::string(buf, p);
    }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return s; }
  } visitor;
  return std::visit(visitor, v);
}

ParamSpec number_param(std::string name, std::string what, std::string fallback) {
  struct Unit {
    std::string_view suffix, unit;
    double max;
  };
  // Longest suffixes first: "_mps2" before "_mps", "_radps" before "_rad".
  static constexpr Unit kUnits[] = {{"_mps2", "m/s^2", 100.0}, {"_radps", "rad/s", 200.0},
                                    {"_mps", "m/s", 5.0},      {"_rad", "rad", std::numbers::pi},
                                    {"_m", "m", 2.0},          {"_s", "s", 60.0}};
  ParamSpec p{std::move(name), ParamType::Double, std::move(what), std::move(fallback)};
  for (const Unit& u : kUnits)
    if (p.name.size() > u.suffix.size() && p.name.ends_with(u.suffix)) {
      p.unit = u.unit;
      p.min = 0.0;
      p.max = u.max;
      break;
    }
  return p;
}

std::string ParamSpec::rule() const {
  const std::string noun = to_string(type);
  std::string r = (noun.front() == 'i' ? "an " : "a ") + noun;  // "an integer"
  if (type != ParamType::Double && type != ParamType::Int) return r;
  const double lowest = -std::numeric_limits<double>::max();
  const double highest = std::numeric_limits<double>::max();
  if (min > lowest && max < highest)
    r += " from " + param_to_string(min) + " to " + param_to_string(max);
  else if (min > lowest)
    r += " >= " + param_to_string(min);
  else if (max < highest)
    r += " <= " + param_to_string(max);
  return unit.empty() ? r : r + " " + unit;
}

std::string ParamSpec::check(const ParamValue& v) const {
  double x = 0.0;
  if (const double* d = std::get_if<double>(&v))
    x = *d;
  else if (const std::int64_t* i = std::get_if<std::int64_t>(&v))
    x = static_cast<double>(*i);
  else
    return "";
  if (x >= min && x <= max) return "";
  return "must be " + rule() + " (is " + param_to_string(v) + ")";
}

}  // namespace vsss::bt
