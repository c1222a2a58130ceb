// Real-time scheduling for the live loop's thread. On a shared or busy laptop most of the
// latency from vision packet to command is the wait for the scheduler to wake the loop, not the
// tick; SCHED_FIFO makes the loop preempt ordinary work. Only the calling thread changes: the
// match log writer's thread, started before, keeps ordinary scheduling, so recording never
// competes with the loop.
#pragma once
#include <string>

namespace vsss::live {

// Asks SCHED_FIFO at `priority` (1 to 99) for the calling thread; 0 leaves it as it is.
// Returns what was obtained, in words ("SCHED_FIFO 20", or why not: no permission); never
// throws.
std::string request_realtime_priority(int priority);

}  // namespace vsss::live
