// An instantiated behaviour tree: the nodes of a TreeDefinition, built by a Factory for one
// robot, ready to tick.
#pragma once
#include <memory>
#include <vector>

#include "core/bt/node.h"
#include "core/bt/tree_definition.h"

namespace vsss::bt {

class Tree {
 public:
  Tree(std::shared_ptr<const TreeDefinition> definition, std::unique_ptr<Node> root)
      : definition_(std::move(definition)), root_(std::move(root)) {}

  // One tick from the root; `rec` (may be null) records every node ticked.
  Status tick(TickRecorder* rec) { return root_->execute(rec); }
  // Halts whatever is RUNNING (the robot changed role, or play stopped).
  void halt(TickRecorder* rec) { root_->halt(rec); }

  const TreeDefinition& definition() const { return *definition_; }
  const std::shared_ptr<const TreeDefinition>& shared_definition() const { return definition_; }
  Node& root() { return *root_; }

 private:
  std::shared_ptr<const TreeDefinition> definition_;
  std::unique_ptr<Node> root_;
};

// Builds the composites, decorators and SubTree nodes; leaves come from `make_leaf`.
std::unique_ptr<Node> make_builtin_node(const NodeDefinition& def);

}  // namespace vsss::bt
