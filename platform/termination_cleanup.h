// Ctrl-C (SIGINT), SIGTERM or SIGHUP while an output is staged: the staged files go before the
// process exits, so that an interrupted `vsss report` leaves its directory as it was instead of
// a partial-XXXXXX folder in it. The signals are blocked in the creating thread (every thread it
// starts later inherits that) and taken by a thread of this object's, which runs the cleanup
// and exits with 128 + the signal's number: no signal handler, and so no global state. Create it
// before the program starts any other thread. SIGKILL cannot be caught; what it leaves is named
// so that it is found (platform/staged_output_directory.h).
#pragma once
#include <signal.h>

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

namespace vsss {

class TerminationCleanup {
 public:
  // `cleanup` runs on the waiting thread, at most once, while the program may still be writing.
  explicit TerminationCleanup(std::function<void()> cleanup);
  // Stops waiting and restores the creating thread's signal mask: a signal that came after the
  // last hold() is then acted on as it would have been without this object.
  ~TerminationCleanup();
  TerminationCleanup(const TerminationCleanup&) = delete;
  TerminationCleanup& operator=(const TerminationCleanup&) = delete;

  // Runs `f` with the cleanup held off (publishing the output: it must not be half moved): a
  // signal that comes meanwhile is acted on once `f` returns.
  template <class F>
  decltype(auto) hold(F&& f) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return f();
  }

 private:
  void wait_for_signal();

  std::function<void()> cleanup_;
  std::mutex mutex_;
  std::atomic<bool> stop_{false};
  sigset_t signals_{};
  sigset_t previous_{};
  std::thread waiter_;
};

}  // namespace vsss
