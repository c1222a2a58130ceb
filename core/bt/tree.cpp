#include "core/bt/tree.h"

#include <stdexcept>

#include "core/bt/composites.h"
#include "core/bt/decorators.h"

namespace vsss::bt {

std::unique_ptr<Node> make_builtin_node(const NodeDefinition& def) {
  const std::string& t = def.type;
  if (t == "Selector") return std::make_unique<Selector>();
  if (t == "Sequence") return std::make_unique<Sequence>();
  if (t == "Parallel") return std::make_unique<Parallel>();
  if (t == "AlwaysFail") return std::make_unique<AlwaysFail>();
  if (t == "AlwaysSucceed") return std::make_unique<AlwaysSucceed>();
  if (t == "UntilFail") return std::make_unique<UntilFail>();
  if (t == "UntilSucceed") return std::make_unique<UntilSucceed>();
  if (t == "Invert") return std::make_unique<Invert>();
  if (t == "SubTree") return std::make_unique<SubTree>();
  throw std::logic_error("not a built-in node type: " + t);
}

}  // namespace vsss::bt
