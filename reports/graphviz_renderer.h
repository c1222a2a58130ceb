// Graphviz as a library (gvc): a DOT text laid out with "dot" and rendered to PNG. The tree
// figures' layout is Graphviz's, never hand-made. Graphviz stays inside graphviz_renderer.cpp.
#pragma once
#include <memory>
#include <string>

namespace vsss::reports {

// Holds one Graphviz context (it loads the plugins once). Graphviz is not thread-safe: use an
// instance from one thread at a time.
class GraphvizRenderer {
 public:
  GraphvizRenderer();
  GraphvizRenderer(const GraphvizRenderer&) = delete;
  GraphvizRenderer& operator=(const GraphvizRenderer&) = delete;
  ~GraphvizRenderer();

  // Throws std::runtime_error when the DOT does not parse, the layout fails or the file cannot
  // be written.
  void render_png(const std::string& dot, const std::string& png_path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsss::reports
