#include "platform/termination_cleanup.h"

#include <pthread.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <string>
#include <utility>

namespace vsss {

namespace {

// How often the waiting thread looks whether it should stop: the cost of leaving the object.
constexpr long kPollNs = 20'000'000;

}  // namespace

TerminationCleanup::TerminationCleanup(std::function<void()> cleanup)
    : cleanup_(std::move(cleanup)) {
  sigemptyset(&signals_);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&signals_, s);
  if (const int e = pthread_sigmask(SIG_BLOCK, &signals_, &previous_); e != 0)
    throw std::runtime_error(std::string("cannot block the termination signals: ") +
                             std::strerror(e));
  waiter_ = std::thread([this] { wait_for_signal(); });
}

TerminationCleanup::~TerminationCleanup() {
  stop_ = true;
  waiter_.join();
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

void TerminationCleanup::wait_for_signal() {
  const timespec poll{0, kPollNs};
  while (!stop_) {
    const int s = sigtimedwait(&signals_, nullptr, &poll);
    if (s <= 0) continue;  // the poll's timeout (EAGAIN), or EINTR
    const std::lock_guard<std::mutex> lock(mutex_);
    cleanup_();
    // Not exit(): the program's other thread is still running, and static destructors must not
    // race with it.
    ::_exit(128 + s);
  }
}

}  // namespace vsss
