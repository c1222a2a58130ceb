// Graphviz as a library (gvc): a DOT text laid out with "dot" and handed back as positions, which
// the module's own canvas draws (tree_drawing.h): the tree figures' layout is Graphviz's, never
// hand-made, and their drawing is every other figure's. Graphviz stays inside
// graphviz_renderer.cpp.
#pragma once
#include <string>
#include <vector>

namespace vsss::reports {

// Every renderer draws with the process's one Graphviz context, made by the first (it loads the
// plugins once) and kept to the end: Graphviz cannot safely make a context again after freeing
// one. Renderers may be used from several threads: their calls are serialised.
class GraphvizRenderer {
 public:
  // Throws std::runtime_error when Graphviz cannot start.
  GraphvizRenderer();

  // Where "dot" puts each node: its name and centre, in points from the drawing's top-left (y
  // down), and the drawing's size. Throws std::runtime_error when the DOT does not parse or the
  // layout fails.
  struct NodePlace {
    std::string name;
    double x_pt = 0.0, y_pt = 0.0;
  };
  struct Layout {
    double width_pt = 0.0, height_pt = 0.0;
    std::vector<NodePlace> nodes;
  };
  Layout layout(const std::string& dot);
};

}  // namespace vsss::reports
