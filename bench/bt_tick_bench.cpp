// A traced tick of a 30-node tree (the size of the main role's tree with its conditions), with
// the clock the team uses: the per-node cost of the engine and its tracing.
#include <benchmark/benchmark.h>

#include "core/bt/bt.h"
#include "platform/tsc_clock.h"

namespace {

using namespace vsss;
using namespace vsss::bt;

struct Env {};

class Fixed final : public ActionNode {
 public:
  Fixed(const Params& p, Env&) : result_(static_cast<Status>(p.get_int("status"))) {}

 protected:
  Status tick(TickRecorder*) override { return result_; }

 private:
  Status result_;
};

// 30 nodes, every one ticked: a Parallel over six branches of five nodes each.
std::string thirty_node_tree() {
  std::string x = R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Parallel>)";
  for (int b = 0; b < 6; ++b) {
    x += "<Sequence>";                                                  // 1
    x += R"(<Fixed status="0"/><Invert><Fixed status="1"/></Invert>)";  // 3
    x += R"(<Fixed status="2"/>)";                                      // 1
    x += "</Sequence>";
  }
  x += "<Fixed status=\"2\"/></Parallel></BehaviorTree></root>";
  return x;
}

template <class ClockT>
void BM_TracedTick30Nodes(benchmark::State& state) {
  Factory<Env> f;
  f.register_leaf<Fixed>({"Fixed", NodeKind::Action, {{"status", ParamType::Int, "", ""}}, ""});
  const LoadResult r = f.load_text(thirty_node_tree(), "bench.xml");
  if (!r.ok()) {
    state.SkipWithError(r.error_text().c_str());
    return;
  }
  Env env;
  Tree tree = f.instantiate(r.tree, env);
  const ClockT clock;
  TickRecorder rec(clock);
  std::vector<NodeTick> nodes;
  std::vector<std::uint16_t> halted;
  nodes.reserve(64);
  std::size_t ticked = 0;
  for (auto _ : state) {
    rec.begin(&nodes, &halted);
    benchmark::DoNotOptimize(tree.tick(&rec));
    ticked += nodes.size();
  }
  state.counters["nodes_per_tick"] = static_cast<double>(ticked) / state.iterations();
  state.counters["ns_per_node"] = benchmark::Counter(
      static_cast<double>(ticked), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// TscClock is what the team's tick uses; SteadyClock is shown for comparison.
BENCHMARK(BM_TracedTick30Nodes<TscClock>);
BENCHMARK(BM_TracedTick30Nodes<SteadyClock>);

}  // namespace
