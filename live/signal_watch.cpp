#include "live/signal_watch.h"

#include <fmt/core.h>
#include <pthread.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vsss::live {

SignalWatch::SignalWatch() {
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  if (pthread_sigmask(SIG_BLOCK, &mask, &previous_) != 0)
    throw std::runtime_error("cannot block SIGINT and SIGTERM");
  fd_ = signalfd(-1, &mask, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
    throw std::runtime_error(fmt::format("signalfd: {}", std::strerror(e)));
  }
}

SignalWatch::~SignalWatch() {
  close(fd_);
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

int SignalWatch::take() const {
  signalfd_siginfo info{};
  const ssize_t n = read(fd_, &info, sizeof info);
  return n == static_cast<ssize_t>(sizeof info) ? static_cast<int>(info.ssi_signo) : 0;
}

}  // namespace vsss::live
