#include "live/realtime_priority.h"

#include <fmt/core.h>
#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace vsss::live {

std::string request_realtime_priority(int priority) {
  if (priority <= 0) return "normal (not requested)";
  sched_param p{};
  p.sched_priority = priority;
  if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); e != 0)
    return fmt::format("normal (SCHED_FIFO {} refused: {})", priority, std::strerror(e));
  return fmt::format("SCHED_FIFO {}", priority);
}

}  // namespace vsss::live
