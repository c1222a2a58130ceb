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

GraphvizRenderer::Layout GraphvizRenderer::layout(const std::string& dot) {
  SharedContext& context = shared_context();
  const std::lock_guard lock(context.mutex);
  Agraph_t* graph = agmemread(dot.c_str());
  if (!graph) throw std::runtime_error("Graphviz: the DOT text of a tree does not parse");
  Layout out;
  if (gvLayout(context.gvc, graph, "dot") != 0) {
    agclose(graph);
    throw std::runtime_error("Graphviz: the layout of a tree failed");
  }
  // Graphviz's y goes up from the bounding box's bottom; the canvas's goes down from its top.
  const boxf bb = GD_bb(graph);
  out.width_pt = bb.UR.x - bb.LL.x;
  out.height_pt = bb.UR.y - bb.LL.y;
  for (Agnode_t* n = agfstnode(graph); n; n = agnxtnode(graph, n))
    out.nodes.push_back({agnameof(n), ND_coord(n).x - bb.LL.x, bb.UR.y - ND_coord(n).y});
  gvFreeLayout(context.gvc, graph);
  agclose(graph);
  return out;
}

}  // namespace vsss::reports
