// The one file of the module that includes Graphviz (see graphviz_renderer.h).
#include "reports/graphviz_renderer.h"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <cstdio>
#include <stdexcept>

namespace vsss::reports {

struct GraphvizRenderer::Impl {
  GVC_t* context = nullptr;
};

GraphvizRenderer::GraphvizRenderer() : impl_(std::make_unique<Impl>()) {
  impl_->context = gvContext();
  if (!impl_->context) throw std::runtime_error("Graphviz: cannot create a context");
}

GraphvizRenderer::~GraphvizRenderer() {
  gvFreeContext(impl_->context);
}

void GraphvizRenderer::render_png(const std::string& dot, const std::string& png_path) {
  Agraph_t* graph = agmemread(dot.c_str());
  if (!graph)
    throw std::runtime_error("Graphviz: the DOT text for " + png_path + " does not parse");
  std::string error;
  if (gvLayout(impl_->context, graph, "dot") != 0) {
    error = "Graphviz: layout failed for " + png_path;
  } else {
    if (gvRenderFilename(impl_->context, graph, "png", png_path.c_str()) != 0)
      error = "Graphviz: cannot render " + png_path;
    gvFreeLayout(impl_->context, graph);
  }
  agclose(graph);
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace vsss::reports
