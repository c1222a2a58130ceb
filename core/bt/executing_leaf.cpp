#include "core/bt/executing_leaf.h"

namespace vsss::bt {

std::optional<std::uint16_t> executing_leaf(const TreeDefinition& tree,
                                            const std::vector<NodeTick>& ticked) {
  std::optional<std::uint16_t> running, succeeded;
  for (const NodeTick& n : ticked) {
    if (n.node_id >= tree.size()) continue;
    const NodeKind kind = tree.nodes[n.node_id].kind;
    if (kind != NodeKind::Action && kind != NodeKind::Condition) continue;
    if (n.status == Status::Running) running = n.node_id;
    if (n.status == Status::Success) succeeded = n.node_id;
  }
  return running ? running : succeeded;
}

}  // namespace vsss::bt
