// The tick observer: records, for one tick, every node ticked in pre-order with its status and
// its duration from the injected clock, and every RUNNING node that was halted. Durations are
// only ever written here, so they can never change a result.
#pragma once
#include <cstdint>
#include <vector>

#include "core/bt/node_tick.h"
#include "core/clock/clock.h"

namespace vsss::bt {

class TickRecorder {
 public:
  explicit TickRecorder(const Clock& clock) : clock_(&clock) {}

  // Where the next tick's records go (kept by the caller, reused across ticks).
  void begin(std::vector<NodeTick>* nodes, std::vector<std::uint16_t>* halted) {
    nodes_ = nodes;
    halted_ = halted;
    nodes_->clear();
    halted_->clear();
  }

  std::size_t enter(std::uint16_t node_id) {
    nodes_->push_back({node_id, Status::Failure, 0});
    return nodes_->size() - 1;
  }
  void exit(std::size_t index, Status status, std::int64_t start_ns) {
    NodeTick& t = (*nodes_)[index];
    t.status = status;
    const std::int64_t d = clock_->now_ns() - start_ns;
    t.duration_ns = d < 0 ? 0 : d > 0xffffffffLL ? 0xffffffffu : static_cast<std::uint32_t>(d);
  }
  void halted(std::uint16_t node_id) { halted_->push_back(node_id); }
  std::int64_t now_ns() const { return clock_->now_ns(); }

 private:
  const Clock* clock_;
  std::vector<NodeTick>* nodes_ = nullptr;
  std::vector<std::uint16_t>* halted_ = nullptr;
};

}  // namespace vsss::bt
