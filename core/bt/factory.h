// The factory: every leaf registered by name with its parameter schema, and the builder that
// turns a loaded TreeDefinition into a tree bound to one robot's environment `Env`.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/bt/tree.h"
#include "core/bt/tree_loader.h"
#include "core/bt/vocabulary.h"

namespace vsss::bt {

template <class Env>
class Factory {
 public:
  using Builder = std::function<std::unique_ptr<Node>(const Params&, Env&)>;

  // Registers leaf type `Leaf`, constructible as Leaf(const Params&, Env&).
  template <class Leaf>
  void register_leaf(LeafSchema schema) {
    register_builder(std::move(schema), [](const Params& p, Env& env) {
      return std::unique_ptr<Node>(std::make_unique<Leaf>(p, env));
    });
  }
  void register_builder(LeafSchema schema, Builder builder) {
    const std::string name = schema.name;
    vocabulary_.add_leaf(std::move(schema));
    builders_.emplace(name, std::move(builder));
  }

  const Vocabulary& vocabulary() const { return vocabulary_; }

  LoadResult load_file(const std::string& path, const ParamDefaults& defaults = {},
                       bool require_all_params = true) const {
    return load_tree_file(path, vocabulary_, defaults, require_all_params);
  }
  LoadResult load_text(const std::string& xml, const std::string& origin,
                       const ParamDefaults& defaults = {}, bool require_all_params = true) const {
    return load_tree_text(xml, origin, vocabulary_, defaults, require_all_params);
  }

  Tree instantiate(std::shared_ptr<const TreeDefinition> def, Env& env) const {
    if (!def || def->nodes.empty()) throw std::logic_error("instantiating an empty tree");
    auto root = build(*def, 0, env);
    return Tree(std::move(def), std::move(root));
  }

 private:
  std::unique_ptr<Node> build(const TreeDefinition& def, std::uint16_t id, Env& env) const {
    const NodeDefinition& d = def.nodes[id];
    std::unique_ptr<Node> node;
    if (d.kind == NodeKind::Action || d.kind == NodeKind::Condition) {
      const auto it = builders_.find(d.type);
      if (it == builders_.end()) throw std::logic_error("no builder for leaf " + d.type);
      node = it->second(d.params, env);
    } else {
      node = make_builtin_node(d);
    }
    node->set_id(d.id);
    for (std::uint16_t c : d.children) node->add_child(build(def, c, env));
    return node;
  }

  Vocabulary vocabulary_;
  std::map<std::string, Builder> builders_;
};

}  // namespace vsss::bt
