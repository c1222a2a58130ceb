// The decorators of the source design: one child, whose result they change.
#pragma once
#include "core/bt/node.h"

namespace vsss::bt {

// The child's result forced to FAILURE (RUNNING passes through, as in BehaviorTree.CPP).
class AlwaysFail final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

// The child's result forced to SUCCESS (RUNNING passes through).
class AlwaysSucceed final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

// RUNNING until the child returns FAILURE, then FAILURE.
class UntilFail final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

// RUNNING until the child returns SUCCESS, then SUCCESS.
class UntilSucceed final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

// SUCCESS and FAILURE swapped; RUNNING stays RUNNING.
class Invert final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

// A reference to another <BehaviorTree>: ticks the inlined tree's root and returns its result.
class SubTree final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

}  // namespace vsss::bt
