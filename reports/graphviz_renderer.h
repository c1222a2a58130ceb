// Graphviz as a library (gvc): a DOT text laid out with "dot" and rendered to PNG. The tree
// figures' layout is Graphviz's, never hand-made. Graphviz stays inside graphviz_renderer.cpp.
#pragma once
#include <string>

namespace vsss::reports {

// Every renderer draws with the process's one Graphviz context, made by the first (it loads the
// plugins once) and kept to the end: Graphviz cannot safely make a context again after freeing
// one. Renderers may be used from several threads: their calls are serialised.
class GraphvizRenderer {
 public:
  // Throws std::runtime_error when Graphviz cannot start.
  GraphvizRenderer();

  // Throws std::runtime_error when the DOT does not parse, the layout fails or the file cannot
  // be written.
  void render_png(const std::string& dot, const std::string& png_path);
};

}  // namespace vsss::reports
