#include "core/bt/vocabulary.h"

#include <stdexcept>

namespace vsss::bt {

const char* to_string(NodeKind k) {
  switch (k) {
    case NodeKind::Composite: return "composite";
    case NodeKind::Decorator: return "decorator";
    case NodeKind::SubTree: return "subtree";
    case NodeKind::Action: return "action";
    case NodeKind::Condition: return "condition";
  }
  return "?";
}

namespace {
struct Alias {
  const char* xml;
  const char* canonical;
  NodeKind kind;
};
// RetryUntilSuccessful is an alias of UntilSucceed only with num_attempts="-1"; the loader
// checks that attribute.
constexpr Alias kBuiltins[] = {
    {"Selector", "Selector", NodeKind::Composite},
    {"Fallback", "Selector", NodeKind::Composite},
    {"ReactiveFallback", "Selector", NodeKind::Composite},
    {"Sequence", "Sequence", NodeKind::Composite},
    {"ReactiveSequence", "Sequence", NodeKind::Composite},
    {"Parallel", "Parallel", NodeKind::Composite},
    {"AlwaysFail", "AlwaysFail", NodeKind::Decorator},
    {"ForceFailure", "AlwaysFail", NodeKind::Decorator},
    {"AlwaysSucceed", "AlwaysSucceed", NodeKind::Decorator},
    {"ForceSuccess", "AlwaysSucceed", NodeKind::Decorator},
    {"UntilFail", "UntilFail", NodeKind::Decorator},
    {"KeepRunningUntilFailure", "UntilFail", NodeKind::Decorator},
    {"UntilSucceed", "UntilSucceed", NodeKind::Decorator},
    {"RetryUntilSuccessful", "UntilSucceed", NodeKind::Decorator},
    {"Invert", "Invert", NodeKind::Decorator},
    {"Inverter", "Invert", NodeKind::Decorator},
    {"SubTree", "SubTree", NodeKind::SubTree},
};
}  // namespace

void Vocabulary::add_leaf(LeafSchema schema) {
  if (schema.kind != NodeKind::Action && schema.kind != NodeKind::Condition)
    throw std::logic_error("leaf '" + schema.name + "' must be an action or a condition");
  if (builtin(schema.name)) throw std::logic_error("leaf name '" + schema.name + "' is built in");
  const std::string name = schema.name;
  if (!leaves_.emplace(name, std::move(schema)).second)
    throw std::logic_error("leaf '" + name + "' registered twice");
}

const LeafSchema* Vocabulary::leaf(const std::string& name) const {
  const auto it = leaves_.find(name);
  return it == leaves_.end() ? nullptr : &it->second;
}

std::optional<BuiltinNode> Vocabulary::builtin(const std::string& xml_name) {
  for (const Alias& a : kBuiltins)
    if (xml_name == a.xml) return BuiltinNode{a.canonical, a.kind};
  return std::nullopt;
}

std::vector<std::string> Vocabulary::all_names() const {
  std::vector<std::string> names;
  for (const Alias& a : kBuiltins) names.emplace_back(a.xml);
  for (const auto& [name, schema] : leaves_) names.push_back(name);
  return names;
}

}  // namespace vsss::bt
