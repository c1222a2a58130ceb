// The behaviour-tree node: one virtual tick, reactive halting of children that were RUNNING and
// are no longer ticked, and the tracing wrapper every tick passes through.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "core/bt/status.h"
#include "core/bt/tick_recorder.h"

namespace vsss::bt {

class Node {
 public:
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // Ticks this node (recording it when `rec` is not null). After a result other than RUNNING,
  // every child still RUNNING is halted: it will not be ticked again by this run.
  Status execute(TickRecorder* rec) {
    Status s;
    if (rec) {
      const std::int64_t start_ns = rec->now_ns();
      const std::size_t index = rec->enter(id_);
      s = tick(rec);
      rec->exit(index, s, start_ns);
    } else {
      s = tick(nullptr);
    }
    if (s != Status::Running) halt_children_from(0, rec);
    running_ = s == Status::Running;
    return s;
  }

  // Stops a RUNNING node and its RUNNING descendants (leaves release what they hold).
  void halt(TickRecorder* rec) {
    if (!running_) return;
    halt_children_from(0, rec);
    on_halt();
    running_ = false;
    if (rec) rec->halted(id_);
  }

  std::uint16_t id() const { return id_; }
  bool running() const { return running_; }
  const std::vector<std::unique_ptr<Node>>& children() const { return children_; }

  // Set once by the tree builder.
  void set_id(std::uint16_t id) { id_ = id; }
  void add_child(std::unique_ptr<Node> child) { children_.push_back(std::move(child)); }

 protected:
  Node() = default;
  virtual Status tick(TickRecorder* rec) = 0;
  virtual void on_halt() {}

  Status tick_child(std::size_t i, TickRecorder* rec) { return children_[i]->execute(rec); }
  void halt_children_from(std::size_t first, TickRecorder* rec) {
    for (std::size_t i = first; i < children_.size(); ++i) children_[i]->halt(rec);
  }

 private:
  std::uint16_t id_ = 0;
  bool running_ = false;
  std::vector<std::unique_ptr<Node>> children_;
};

// Base of the leaves that do something (move to the ball); they may return RUNNING.
class ActionNode : public Node {};

// Base of the leaves that only look at the world; they return SUCCESS or FAILURE.
class ConditionNode : public Node {
 protected:
  virtual bool check() = 0;
  Status tick(TickRecorder*) final { return check() ? Status::Success : Status::Failure; }
};

}  // namespace vsss::bt
