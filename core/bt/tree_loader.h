// Reads tree files in the BehaviorTree.CPP version 4 XML format (the subset this engine runs):
// several <BehaviorTree ID="...">, <SubTree ID="..."/> references inlined, the source design's
// node names and BehaviorTree.CPP's aliases. Every error names the file and the line.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/bt/tree_definition.h"
#include "core/bt/vocabulary.h"

namespace vsss::bt {

struct TreeError {
  std::string file;
  int line = 0;
  std::string message;
  std::string to_string() const { return file + ":" + std::to_string(line) + ": " + message; }
};

struct LoadResult {
  std::shared_ptr<const TreeDefinition> tree;  // null when there are errors
  std::vector<TreeError> errors;
  bool ok() const { return errors.empty() && tree != nullptr; }
  std::string error_text() const;  // every error, one a line
};

// With `require_all_params` false, a leaf parameter that neither the file nor the defaults give
// is left out instead of being an error (for checking or showing a file on its own).
LoadResult load_tree_file(const std::string& path, const Vocabulary& vocabulary,
                          const ParamDefaults& defaults = {}, bool require_all_params = true);
LoadResult load_tree_text(const std::string& xml, const std::string& origin,
                          const Vocabulary& vocabulary, const ParamDefaults& defaults = {},
                          bool require_all_params = true);

// The names of `candidates` closest to `name` (case-insensitive edit distance), best first, at
// most `count`; only names that differ from it in at most half the letters of the longer one.
std::vector<std::string> nearest_names(const std::string& name,
                                       const std::vector<std::string>& candidates,
                                       std::size_t count = 3);
// " (did you mean A, B, C?)" with nearest_names(name, candidates), or "" when there are none:
// the suggestion every "unknown ..." message ends with.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace vsss::bt
