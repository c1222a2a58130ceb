// The composite nodes of the source design. All are reactive: every tick starts again from the
// first child, so conditions are re-checked at every camera frame.
#pragma once
#include "core/bt/node.h"

namespace vsss::bt {

// Ticks children in order; returns the first SUCCESS or RUNNING; FAILURE when all fail.
class Selector final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

// Ticks children in order; returns the first FAILURE or RUNNING; SUCCESS when all succeed.
class Sequence final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

// Ticks every child each tick (one thread): FAILURE if any fails, SUCCESS if all succeed,
// otherwise RUNNING.
class Parallel final : public Node {
 protected:
  Status tick(TickRecorder* rec) override;
};

}  // namespace vsss::bt
