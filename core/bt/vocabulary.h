// The names a tree file may use: the built-in composites and decorators (the source design's
// names and BehaviorTree.CPP's aliases) and every registered leaf with its parameter schema.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/bt/params.h"
#include "core/bt/tree_definition.h"

namespace vsss::bt {

struct LeafSchema {
  std::string name;
  NodeKind kind = NodeKind::Action;  // Action or Condition
  std::vector<ParamSpec> params;
  std::string description;
};

struct BuiltinNode {
  std::string canonical;  // "Selector", "Sequence", "Parallel", "AlwaysFail", ...
  NodeKind kind;
};

class Vocabulary {
 public:
  void add_leaf(LeafSchema schema);
  const LeafSchema* leaf(const std::string& name) const;
  const std::map<std::string, LeafSchema>& leaves() const { return leaves_; }

  // A composite or decorator by its design name or BehaviorTree.CPP alias.
  static std::optional<BuiltinNode> builtin(const std::string& xml_name);
  // Every name a file may use, for "did you mean" suggestions.
  std::vector<std::string> all_names() const;

 private:
  std::map<std::string, LeafSchema> leaves_;
};

// Default values for leaf parameters that a tree file does not give: leaf name -> parameter
// name -> text, typically from the team's parameter file.
using ParamDefaults = std::map<std::string, std::map<std::string, std::string>>;

}  // namespace vsss::bt
