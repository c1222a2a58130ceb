#include "core/bt/params.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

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

}  // namespace vsss::bt
