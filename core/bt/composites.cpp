#include "core/bt/composites.h"

namespace vsss::bt {

Status Selector::tick(TickRecorder* rec) {
  const std::size_t n = children().size();
  for (std::size_t i = 0; i < n; ++i) {
    const Status s = tick_child(i, rec);
    if (s != Status::Failure) {
      // A later child that was RUNNING lost its turn to an earlier one.
      halt_children_from(i + 1, rec);
      return s;
    }
  }
  return Status::Failure;
}

Status Sequence::tick(TickRecorder* rec) {
  const std::size_t n = children().size();
  for (std::size_t i = 0; i < n; ++i) {
    const Status s = tick_child(i, rec);
    if (s != Status::Success) {
      halt_children_from(i + 1, rec);
      return s;
    }
  }
  return Status::Success;
}

Status Parallel::tick(TickRecorder* rec) {
  bool any_failed = false, all_succeeded = true;
  const std::size_t n = children().size();
  for (std::size_t i = 0; i < n; ++i) {
    const Status s = tick_child(i, rec);
    any_failed |= s == Status::Failure;
    all_succeeded &= s == Status::Success;
  }
  if (any_failed) return Status::Failure;
  return all_succeeded ? Status::Success : Status::Running;
}

}  // namespace vsss::bt
