#include "core/bt/decorators.h"

namespace vsss::bt {

Status AlwaysFail::tick(TickRecorder* rec) {
  const Status s = tick_child(0, rec);
  return s == Status::Running ? s : Status::Failure;
}

Status AlwaysSucceed::tick(TickRecorder* rec) {
  const Status s = tick_child(0, rec);
  return s == Status::Running ? s : Status::Success;
}

Status UntilFail::tick(TickRecorder* rec) {
  return tick_child(0, rec) == Status::Failure ? Status::Failure : Status::Running;
}

Status UntilSucceed::tick(TickRecorder* rec) {
  return tick_child(0, rec) == Status::Success ? Status::Success : Status::Running;
}

Status Invert::tick(TickRecorder* rec) {
  switch (tick_child(0, rec)) {
    case Status::Success: return Status::Failure;
    case Status::Failure: return Status::Success;
    case Status::Running: break;
  }
  return Status::Running;
}

Status SubTree::tick(TickRecorder* rec) {
  return tick_child(0, rec);
}

}  // namespace vsss::bt
