// SIGINT and SIGTERM as a file descriptor the live loop polls with its sockets, so that an
// interrupted match still sends every robot zero speeds and closes its log. signalfd needs no
// handler and hence no global state at all: the signals are blocked and read as data. Create
// the watch before any thread (the match log writer's) starts, so that every thread inherits
// the blocked mask and no thread is killed by the default action instead.
#pragma once
#include <csignal>

namespace vsss::live {

class SignalWatch {
 public:
  SignalWatch();   // throws std::runtime_error when signalfd fails
  ~SignalWatch();  // restores the previous mask of this thread
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

  int fd() const { return fd_; }
  // The pending signal's number, or 0 when none is pending (never blocks).
  int take() const;

 private:
  int fd_ = -1;
  sigset_t previous_{};
};

}  // namespace vsss::live
