#include "core/bt/tree_loader.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <pugixml.hpp>
#include <sstream>
#include <string_view>

namespace vsss::bt {

std::string LoadResult::error_text() const {
  std::string out;
  for (const TreeError& e : errors) out += e.to_string() + "\n";
  return out;
}

namespace {

char fold(char c) {
  return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = fold(c);
  return out;
}

// Letter counts of a (lowercased) name, in 64 buckets: the bag distance of two names, the larger
// of the letters one has beyond the other's, is at most their edit distance (each edit changes
// one letter of either side) and costs a pass over the letters, so it rules most candidates out
// before the quadratic computation.
using LetterCounts = std::array<int, 64>;

LetterCounts letter_counts(std::string_view lower) {
  LetterCounts n{};
  for (char c : lower) ++n[static_cast<unsigned char>(c) & 63u];
  return n;
}

std::size_t bag_distance(const LetterCounts& a, const LetterCounts& b) {
  int more = 0, fewer = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int d = a[i] - b[i];
    (d > 0 ? more : fewer) += d > 0 ? d : -d;
  }
  return static_cast<std::size_t>(std::max(more, fewer));
}

// The edit distance of `a` and `b` when it is at most `limit`, else a number above `limit`: rows
// stop as soon as every entry of one exceeds the limit, so a long misspelled name (a fuzzer's, or
// a paste of a whole line) against a short candidate costs about limit x |b| steps, not
// |a| x |b|. `row` is the caller's buffer, reused across candidates.
std::size_t bounded_distance(std::string_view a, std::string_view b, std::size_t limit,
                             std::vector<std::size_t>& row) {
  const std::size_t gap = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  if (gap > limit) return limit + 1;
  row.resize(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    std::size_t row_min = row[0];
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
      row_min = std::min(row_min, row[j]);
    }
    if (row_min > limit) return limit + 1;
  }
  return row[b.size()];
}

}  // namespace

std::vector<std::string> nearest_names(const std::string& name,
                                       const std::vector<std::string>& candidates,
                                       std::size_t count) {
  // The best `count` distinct names, ties in the candidates' order. Once `count` are held, a
  // candidate must beat the worst of them strictly to enter, so the worst distance held bounds
  // the next computation.
  const std::string lower_name = lowercase(name);
  const LetterCounts name_counts = letter_counts(lower_name);
  std::vector<std::pair<std::size_t, std::string>> best;  // ascending distance, stable
  std::vector<std::size_t> row;
  std::string lower;
  for (const std::string& c : candidates) {
    if (count == 0) break;
    if (best.size() == count && best.back().first == 0) break;  // nothing can beat an exact match
    if (std::any_of(best.begin(), best.end(), [&](const auto& b) { return b.second == c; }))
      continue;
    // A name that differs in more than half its letters is no suggestion, only noise (a
    // "did you mean" of garbage); and beyond that, a candidate must beat the worst one held.
    const std::size_t similar = std::max(name.size(), c.size()) / 2;
    const std::size_t limit =
        best.size() < count ? similar : std::min(similar, best.back().first - 1);
    const std::size_t gap =
        name.size() > c.size() ? name.size() - c.size() : c.size() - name.size();
    if (gap > limit) continue;
    lower.assign(c);
    for (char& ch : lower) ch = fold(ch);
    if (bag_distance(name_counts, letter_counts(lower)) > limit) continue;
    const std::size_t d = bounded_distance(lower_name, lower, limit, row);
    if (d > limit) continue;
    const auto at = std::upper_bound(best.begin(), best.end(), d,
                                     [](std::size_t v, const auto& b) { return v < b.first; });
    best.emplace(at, d, c);
    if (best.size() > count) best.pop_back();
  }
  std::vector<std::string> out;
  for (auto& [d, c] : best) out.push_back(std::move(c));
  return out;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const auto near = nearest_names(name, candidates);
  if (near.empty()) return "";
  std::string out = " (did you mean";
  for (std::size_t i = 0; i < near.size(); ++i) out += (i ? ", " : " ") + near[i];
  return out + "?)";
}

namespace {

// The offset of the first byte that is not well-formed UTF-8 (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or npos. Node names reach JSON output and the viewer, which
// accept nothing else.
std::size_t invalid_utf8_at(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    int more = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      more = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      more = 2;
      if (c == 0xE0) lo = 0xA0;  // overlong
      if (c == 0xED) hi = 0x9F;  // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      more = 3;
      if (c == 0xF0) lo = 0x90;  // overlong
      if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    for (int k = 1; k <= more; ++k) {
      if (i + k >= s.size()) return i;
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return i;
    }
    i += static_cast<std::size_t>(more) + 1;
  }
  return std::string_view::npos;
}

constexpr int kMaxDepth = 200;
constexpr std::size_t kMaxNodes = 60000;
constexpr std::size_t kMaxErrors = 50;

class Loader {
 public:
  Loader(const std::string& xml, std::string origin, const Vocabulary& vocabulary,
         const ParamDefaults& defaults, bool require_all_params)
      : xml_(xml),
        origin_(std::move(origin)),
        vocabulary_(vocabulary),
        defaults_(defaults),
        require_all_params_(require_all_params) {
    for (std::size_t i = 0; i < xml_.size(); ++i)
      if (xml_[i] == '\n') newlines_.push_back(i);
  }

  LoadResult run() {
    LoadResult result;
    if (const std::size_t bad = invalid_utf8_at(xml_); bad != std::string_view::npos) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(xml_[bad]));
      error(line_of(static_cast<std::ptrdiff_t>(bad)), std::string("byte ") + hex + " at offset " +
                                                           std::to_string(bad) +
                                                           " is not UTF-8 (tree files are UTF-8)");
      result.errors = std::move(errors_);
      return result;
    }
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed =
        doc.load_buffer(xml_.data(), xml_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!parsed) {
      error(line_of(parsed.offset), std::string("malformed XML: ") + parsed.description());
      result.errors = std::move(errors_);
      return result;
    }
    const pugi::xml_node root = doc.document_element();
    if (std::string(root.name()) != "root") {
      error(line(root), "the top element must be <root BTCPP_format=\"4\">, not <" +
                            std::string(root.name()) + ">");
      result.errors = std::move(errors_);
      return result;
    }
    const pugi::xml_attribute format = root.attribute("BTCPP_format");
    if (!format)
      error(line(root), "missing BTCPP_format=\"4\" on <root>");
    else if (std::string(format.value()) != "4")
      error(line(root), "BTCPP_format=\"" + std::string(format.value()) +
                            "\" is not supported (only version 4)");

    for (pugi::xml_node child : root.children()) {
      if (child.type() != pugi::node_element) continue;
      const std::string tag = child.name();
      if (tag == "BehaviorTree") {
        const std::string id = child.attribute("ID").value();
        if (id.empty()) {
          error(line(child), "<BehaviorTree> without an ID");
        } else if (!trees_.emplace(id, child).second) {
          error(line(child), "BehaviorTree ID '" + id + "' is defined twice");
        }
      } else if (tag != "TreeNodesModel" && tag != "include") {
        error(line(child), "unexpected element <" + tag + "> under <root>");
      } else if (tag == "include") {
        error(line(child), "<include> is not supported: put every tree in one file");
      }
    }

    std::string main = root.attribute("main_tree_to_execute").value();
    if (main.empty()) {
      if (trees_.size() == 1) {
        main = trees_.begin()->first;
      } else {
        error(line(root), trees_.empty() ? "no <BehaviorTree> in the file"
                                         : "several trees and no main_tree_to_execute");
      }
    }
    auto def = std::make_shared<TreeDefinition>();
    def->file = origin_;
    def->main_tree = main;
    if (!main.empty()) {
      const auto it = trees_.find(main);
      if (it == trees_.end()) {
        error(line(root), "main_tree_to_execute names '" + main + "', which is not defined");
      } else {
        tree_ = def.get();
        stack_.push_back(main);
        expand_tree_body(it->second, -1, main, 0);
        stack_.pop_back();
      }
    }
    result.errors = std::move(errors_);
    if (result.errors.empty()) result.tree = std::move(def);
    return result;
  }

 private:
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 1;
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(),
                                                 static_cast<std::size_t>(offset)) -
                                newlines_.begin());
  }
  int line(const pugi::xml_node& n) const { return line_of(n.offset_debug()); }
  // From the kMaxErrors+1-th error on, one note says there are more and the rest are dropped (as
  // compilers stop after a number of errors): a file of thousands of misspelt nodes gets a
  // readable answer, and a quick one (each unknown name costs a search of the vocabulary).
  void error(int at_line, std::string message) {
    if (errors_.size() > kMaxErrors) return;
    if (errors_.size() == kMaxErrors)
      message = "more errors follow; only the first " + std::to_string(kMaxErrors) + " are listed";
    errors_.push_back({origin_, at_line, std::move(message)});
  }
  bool too_many_errors() const { return errors_.size() >= kMaxErrors; }

  static std::vector<pugi::xml_node> element_children(const pugi::xml_node& n) {
    std::vector<pugi::xml_node> out;
    for (pugi::xml_node c : n.children())
      if (c.type() == pugi::node_element) out.push_back(c);
    return out;
  }

  // The body of a <BehaviorTree>: exactly one root node.
  void expand_tree_body(const pugi::xml_node& tree, int parent, const std::string& path,
                        int depth) {
    const auto kids = element_children(tree);
    if (kids.size() != 1) {
      error(line(tree), "BehaviorTree '" + std::string(tree.attribute("ID").value()) +
                            "' must have exactly one root node, it has " +
                            std::to_string(kids.size()));
      return;
    }
    expand(kids[0], parent, path + "/" + display_name(kids[0]), depth);
  }

  // Adds the node for `x` (and its subtree) in depth-first order; returns its id or -1.
  int expand(const pugi::xml_node& x, int parent, const std::string& path, int depth) {
    if (too_many_errors()) {
      error(line(x), {});
      return -1;
    }
    if (depth > kMaxDepth) {
      error(line(x), "the tree is nested deeper than " + std::to_string(kMaxDepth) + " levels");
      return -1;
    }
    if (tree_->nodes.size() >= kMaxNodes) {
      error(line(x), "the tree has more than " + std::to_string(kMaxNodes) + " nodes");
      return -1;
    }
    std::string tag = x.name();
    const int at = line(x);
    NodeDefinition node;
    node.file = origin_;
    node.line = at;
    node.parent = parent;

    // BehaviorTree.CPP's explicit form: <Action ID="GoalCenter"/>, <Condition ID="BallFar"/>.
    std::optional<NodeKind> explicit_kind;
    if (tag == "Action" || tag == "Condition") {
      explicit_kind = tag == "Action" ? NodeKind::Action : NodeKind::Condition;
      tag = x.attribute("ID").value();
      if (tag.empty()) {
        error(at, "<" + std::string(x.name()) + "> without an ID");
        return -1;
      }
    }

    const LeafSchema* leaf = nullptr;
    if (const auto b = explicit_kind ? std::nullopt : Vocabulary::builtin(tag)) {
      node.kind = b->kind;
      node.type = b->canonical;
    } else if ((leaf = vocabulary_.leaf(tag))) {
      node.kind = leaf->kind;
      node.type = leaf->name;
      if (explicit_kind && *explicit_kind != leaf->kind) {
        error(at, "'" + tag + "' is " +
                      (leaf->kind == NodeKind::Action ? "an action" : "a condition") + ", not " +
                      (*explicit_kind == NodeKind::Action ? "an action" : "a condition"));
      }
    } else {
      error(at, "unknown node '" + tag + "'" + did_you_mean(tag, vocabulary_.all_names()));
      return -1;
    }

    const std::string given_name = x.attribute("name").value();
    node.name = !given_name.empty()              ? given_name
                : node.kind == NodeKind::SubTree ? std::string(x.attribute("ID").value())
                                                 : node.type;
    node.path = path;

    check_attributes(x, tag, node, leaf, explicit_kind.has_value());

    const auto kids = element_children(x);
    switch (node.kind) {
      case NodeKind::Composite:
        if (kids.empty()) error(at, node.type + " '" + node.name + "' needs at least one child");
        break;
      case NodeKind::Decorator:
        if (kids.size() != 1)
          error(at, node.type + " '" + node.name + "' needs exactly one child, it has " +
                        std::to_string(kids.size()));
        break;
      case NodeKind::SubTree:
      case NodeKind::Action:
      case NodeKind::Condition:
        if (!kids.empty())
          error(at, "'" + node.name + "' is a " + to_string(node.kind) + " and takes no children");
        break;
    }

    const int id = static_cast<int>(tree_->nodes.size());
    node.id = static_cast<std::uint16_t>(id);
    tree_->nodes.push_back(node);
    if (parent >= 0) tree_->nodes[parent].children.push_back(node.id);

    if (node.kind == NodeKind::SubTree) {
      expand_subtree(x, id, depth);
    } else if (node.kind == NodeKind::Composite || node.kind == NodeKind::Decorator) {
      // Sibling paths stay unique: a repeated name gets its child index.
      std::map<std::string, int> seen;
      for (const auto& k : kids) seen[display_name(k)]++;
      for (std::size_t i = 0; i < kids.size(); ++i) {
        const std::string kid_name = display_name(kids[i]);
        const std::string suffix = seen[kid_name] > 1 ? "[" + std::to_string(i) + "]" : "";
        expand(kids[i], id, tree_->nodes[id].path + "/" + kid_name + suffix, depth + 1);
      }
    }
    return id;
  }

  static std::string display_name(const pugi::xml_node& x) {
    const std::string name = x.attribute("name").value();
    if (!name.empty()) return name;
    const std::string tag = x.name();
    if (tag == "Action" || tag == "Condition" || tag == "SubTree") return x.attribute("ID").value();
    if (const auto b = Vocabulary::builtin(tag)) return b->canonical;
    return tag;
  }

  void expand_subtree(const pugi::xml_node& x, int id, int depth) {
    const std::string ref = x.attribute("ID").value();
    const int at = line(x);
    if (ref.empty()) {
      error(at, "<SubTree> without an ID");
      return;
    }
    const auto it = trees_.find(ref);
    if (it == trees_.end()) {
      std::vector<std::string> ids;
      for (const auto& [k, v] : trees_) ids.push_back(k);
      std::string msg = "missing SubTree '" + ref + "'";
      const auto near = nearest_names(ref, ids, 2);
      if (!near.empty())
        msg += " (defined: " + near.front() + (near.size() > 1 ? ", ..." : "") + ")";
      error(at, msg);
      return;
    }
    if (std::find(stack_.begin(), stack_.end(), ref) != stack_.end()) {
      std::string chain;
      for (const auto& s : stack_) chain += s + " -> ";
      error(at, "recursive SubTree '" + ref + "' (" + chain + ref + ")");
      return;
    }
    stack_.push_back(ref);
    expand_tree_body(it->second, id, tree_->nodes[id].path, depth + 1);
    stack_.pop_back();
  }

  void check_attributes(const pugi::xml_node& x, const std::string& tag, NodeDefinition& node,
                        const LeafSchema* leaf, bool explicit_form) {
    const int at = line(x);
    std::vector<std::string> given;  // declared parameters the file gives, valid or not
    for (pugi::xml_attribute a : x.attributes()) {
      const std::string key = a.name();
      const std::string value = a.value();
      if (key == "name" || key.rfind('_', 0) == 0) continue;  // BehaviorTree.CPP's own: _skipIf...
      if (key == "ID" && (explicit_form || node.kind == NodeKind::SubTree)) continue;
      if (leaf) {
        const auto spec = std::find_if(leaf->params.begin(), leaf->params.end(),
                                       [&](const ParamSpec& p) { return p.name == key; });
        if (spec == leaf->params.end()) {
          std::string msg = "unknown parameter '" + key + "' of " + leaf->name;
          if (leaf->params.empty()) {
            msg += " (it takes none)";
          } else {
            msg += " (it takes";
            for (std::size_t i = 0; i < leaf->params.size(); ++i)
              msg += (i ? ", " : " ") + leaf->params[i].name;
            msg += ")";
          }
          error(at, msg);
          continue;
        }
        given.push_back(key);
        if (const auto v = parse_param(spec->type, value)) {
          if (const std::string why = spec->check(*v); !why.empty())
            error(at, "bad parameter " + key + "=\"" + value + "\" of " + leaf->name + ": " + why);
          else
            node.params.set(key, *v);
        } else {
          error(at, "bad parameter " + key + "=\"" + value + "\" of " + leaf->name +
                        ": expected a " + to_string(spec->type));
        }
        continue;
      }
      if (tag == "RetryUntilSuccessful" && key == "num_attempts") {
        if (value != "-1")
          error(at,
                "RetryUntilSuccessful is supported only as UntilSucceed, num_attempts=\"-1\" "
                "(got \"" +
                    value + "\")");
        continue;
      }
      if (node.type == "Parallel" && (key == "success_count" || key == "failure_count")) {
        // This engine's Parallel: SUCCESS when all succeed, FAILURE when one fails.
        const bool fits =
            (key == "success_count" && value == "-1") || (key == "failure_count" && value == "1");
        if (!fits)
          error(at, "Parallel supports only success_count=\"-1\" and failure_count=\"1\" (got " +
                        key + "=\"" + value + "\")");
        continue;
      }
      error(at, "unknown attribute '" + key + "' of " + tag);
    }
    if (tag == "RetryUntilSuccessful" && !x.attribute("num_attempts"))
      error(at, "RetryUntilSuccessful needs num_attempts=\"-1\" (the UntilSucceed decorator)");
    if (!leaf) return;
    const auto leaf_defaults = defaults_.find(leaf->name);
    for (const ParamSpec& spec : leaf->params) {
      if (std::find(given.begin(), given.end(), spec.name) != given.end()) continue;
      if (leaf_defaults != defaults_.end()) {
        const auto d = leaf_defaults->second.find(spec.name);
        if (d != leaf_defaults->second.end()) {
          if (const auto v = parse_param(spec.type, d->second)) {
            if (const std::string why = spec.check(*v); !why.empty())
              error(at,
                    "bad default for parameter " + spec.name + " of " + leaf->name + ": " + why);
            else
              node.params.set(spec.name, *v);
          } else {
            error(at, "bad default for parameter " + spec.name + " of " + leaf->name + ": \"" +
                          d->second + "\" is not a " + to_string(spec.type));
          }
          continue;
        }
      }
      if (!spec.fallback.empty()) {
        if (const auto v = parse_param(spec.type, spec.fallback)) node.params.set(spec.name, *v);
        continue;
      }
      if (require_all_params_)
        error(at, "missing parameter '" + spec.name + "' (" + to_string(spec.type) + ") of " +
                      leaf->name);
    }
  }

  const std::string& xml_;
  std::string origin_;
  const Vocabulary& vocabulary_;
  const ParamDefaults& defaults_;
  bool require_all_params_;
  std::vector<std::size_t> newlines_;
  std::map<std::string, pugi::xml_node> trees_;
  std::vector<std::string> stack_;
  std::vector<TreeError> errors_;
  TreeDefinition* tree_ = nullptr;
};

}  // namespace

LoadResult load_tree_text(const std::string& xml, const std::string& origin,
                          const Vocabulary& vocabulary, const ParamDefaults& defaults,
                          bool require_all_params) {
  return Loader(xml, origin, vocabulary, defaults, require_all_params).run();
}

LoadResult load_tree_file(const std::string& path, const Vocabulary& vocabulary,
                          const ParamDefaults& defaults, bool require_all_params) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    LoadResult r;
    r.errors.push_back({path, 0, "cannot open the tree file"});
    return r;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return load_tree_text(ss.str(), path, vocabulary, defaults, require_all_params);
}

}  // namespace vsss::bt
