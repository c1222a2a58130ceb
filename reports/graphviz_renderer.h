// Graphviz as a library (gvc): a DOT text laid out with "dot", and either rendered to PNG or SVG
// by Graphviz or handed back as positions for the module's own canvas to draw (the tree figures
// at a frame: tree_at_frame_figure.h). The layout is Graphviz's, never hand-made. Graphviz stays
// inside graphviz_renderer.cpp.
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

  // Throws std::runtime_error when the DOT does not parse, the layout fails or the file cannot
  // be written.
  void render_png(const std::string& dot, const std::string& png_path);
  // The same drawn by Graphviz's SVG renderer (text as <text>).
  void render_svg(const std::string& dot, const std::string& svg_path);

  // Where "dot" puts each node: its name and centre, in points from the drawing's top-left (y
  // down), and the drawing's size. Throws as render_png does.
  struct NodePlace {
    std::string name;
    double x_pt = 0.0, y_pt = 0.0;
  };
  struct Layout {
    double width_pt = 0.0, height_pt = 0.0;
    std::vector<NodePlace> nodes;
  };
  Layout layout(const std::string& dot);

 private:
  void render(const std::string& dot, const char* format, const std::string& path);
};

}  // namespace vsss::reports
