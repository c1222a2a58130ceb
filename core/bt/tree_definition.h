// A behaviour tree as data: what a tree file says, after SubTrees are inlined and aliases
// resolved. Node ids are the depth-first order of the expanded tree, so they are stable for a
// given file and can be stored in a match log.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/bt/params.h"

namespace vsss::bt {

enum class NodeKind : std::uint8_t { Composite, Decorator, SubTree, Action, Condition };
const char* to_string(NodeKind k);

struct NodeDefinition {
  std::uint16_t id = 0;
  std::int32_t parent = -1;  // id of the parent, -1 for the root
  NodeKind kind = NodeKind::Action;
  std::string type;  // canonical node type: "Selector", "Invert", "SubTree", or a leaf's name
  std::string name;  // the file's `name` attribute (the type when absent; the ID for SubTree)
  std::string path;  // "MainTree/Selector/Sequence[1]/GoalCenter": the chain of names
  std::string file;  // where it was declared
  int line = 0;
  std::vector<std::uint16_t> children;
  Params params;  // leaves only: every declared parameter, from the file or the defaults
};

struct TreeDefinition {
  std::string main_tree;              // the ID of the <BehaviorTree> that is executed
  std::string file;                   // the tree file
  std::vector<NodeDefinition> nodes;  // nodes[id]; nodes[0] is the root

  const NodeDefinition& root() const { return nodes.front(); }
  std::size_t size() const { return nodes.size(); }
};

}  // namespace vsss::bt
