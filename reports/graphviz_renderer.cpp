// The one file of the module that includes Graphviz (see graphviz_renderer.h).
#include "reports/graphviz_renderer.h"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <cstdio>
#include <mutex>
#include <stdexcept>

namespace vsss::reports {

namespace {

// One Graphviz context for the whole process, made on first use and never freed: Graphviz 2.42's
// pango plugin keeps state across contexts, and a context made after another was freed reads
// freed memory (ASan: heap-use-after-free in the second report rendered in one process). It
// stays reachable, so it is no leak. Graphviz is not thread-safe: the lock serialises its use.
struct SharedContext {
  GVC_t* gvc = nullptr;
  std::mutex mutex;
};

SharedContext& shared_context() {
  static SharedContext* const context = [] {
    GVC_t* gvc = gvContext();
    if (!gvc) throw std::runtime_error("Graphviz: cannot create a context");
    auto* c = new SharedContext;
    c->gvc = gvc;
    return c;
  }();
  return *context;
}

}  // namespace

GraphvizRenderer::GraphvizRenderer() {
  shared_context();  // a Graphviz that cannot start fails here, before any figure is drawn
}

void GraphvizRenderer::render_png(const std::string& dot, const std::string& png_path) {
  SharedContext& context = shared_context();
  const std::lock_guard lock(context.mutex);
  Agraph_t* graph = agmemread(dot.c_str());
  if (!graph)
    throw std::runtime_error("Graphviz: the DOT text for " + png_path + " does not parse");
  std::string error;
  if (gvLayout(context.gvc, graph, "dot") != 0) {
    error = "Graphviz: layout failed for " + png_path;
  } else {
    if (gvRenderFilename(context.gvc, graph, "png", png_path.c_str()) != 0)
      error = "Graphviz: cannot render " + png_path;
    gvFreeLayout(context.gvc, graph);
  }
  agclose(graph);
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace vsss::reports
