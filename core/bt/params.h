// Typed parameters of a behaviour-tree leaf, read from the XML attributes of its node (or from
// the configuration's defaults for that leaf), and the schema a leaf declares for them.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vsss::bt {

enum class ParamType { Double, Int, Bool, String };
const char* to_string(ParamType t);

using ParamValue = std::variant<double, std::int64_t, bool, std::string>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::string description;
  // The value when neither the tree file nor the configuration's defaults give one (as text,
  // parsed as `type`). A parameter added to a leaf after configurations were written has one, so
  // that those configurations (and the match logs that keep them) still load; empty: required.
  std::string fallback;
};

class Params {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  // Accessors for a declared parameter; the loader guarantees presence and type, so a wrong
  // call is a programming error and throws std::logic_error naming the parameter.
  double get_double(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  bool get_bool(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;
  const std::map<std::string, ParamValue>& values() const { return values_; }
  bool operator==(const Params&) const = default;

 private:
  std::map<std::string, ParamValue> values_;
};

// Parses `text` as a value of `type`; nullopt when it is not one (e.g. "fast" for a Double,
// "nan" or "inf" for a Double, "1.5" for an Int).
std::optional<ParamValue> parse_param(ParamType type, const std::string& text);
std::string param_to_string(const ParamValue& v);

}  // namespace vsss::bt
