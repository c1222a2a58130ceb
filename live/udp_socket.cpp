#include "live/udp_socket.h"

#include "live/clock_ns.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/core.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <utility>

namespace vsss::live {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", what, std::strerror(errno)));
}

int new_socket() {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) fail("UDP socket");
  return fd;
}

void set(int fd, int level, int option, const void* value, socklen_t size, const char* what) {
  if (setsockopt(fd, level, option, value, size) != 0) {
    const int e = errno;
    close(fd);
    errno = e;
    fail(what);
  }
}

}  // namespace

UdpSocket UdpSocket::receiver(const Endpoint& local, in_addr interface) {
  const int fd = new_socket();
  const int on = 1;
  // Both teams' programs (and a viewer) listen to the same vision group on one machine.
  set(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on, "SO_REUSEADDR");
  set(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on, "SO_TIMESTAMPNS");
  // A larger buffer keeps a burst of frames during a slow tick; the loop drains it and keeps
  // only the newest.
  const int buffer_bytes = 1 << 20;
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer_bytes, sizeof buffer_bytes);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(local.port);
  // Bound to the group itself, the socket hears only that group on this port, not every
  // datagram to the port.
  addr.sin_addr = local.address;
  if (bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    close(fd);
    errno = e;
    fail(fmt::format("cannot listen on {}", local.to_string()));
  }
  if (local.multicast()) {
    ip_mreq join{};
    join.imr_multiaddr = local.address;
    join.imr_interface = interface;
    set(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join,
        fmt::format("cannot join {} on interface {}", local.to_string(), inet_ntoa(interface))
            .c_str());
  }
  return UdpSocket(fd);
}

UdpSocket UdpSocket::sender(in_addr interface) {
  const int fd = new_socket();
  set(fd, IPPROTO_IP, IP_MULTICAST_IF, &interface, sizeof interface,
      fmt::format("cannot send multicast by interface {}", inet_ntoa(interface)).c_str());
  const unsigned char ttl = 1, loop = 1;
  set(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl, "IP_MULTICAST_TTL");
  set(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop, "IP_MULTICAST_LOOP");
  return UdpSocket(fd);
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) close(fd_);
}

std::optional<Datagram> UdpSocket::receive(char* buffer, std::size_t capacity) {
  iovec iov{buffer, capacity};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) return std::nullopt;  // EAGAIN, or an error the next poll reports again
  Datagram d;
  d.size = static_cast<std::size_t>(n);
  d.truncated = (msg.msg_flags & MSG_TRUNC) != 0;
  d.arrival_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c))
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      d.arrival_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
    }
  if (d.arrival_ns == 0) d.arrival_ns = realtime_now_ns();
  return d;
}

bool UdpSocket::send_to(const Endpoint& to, const void* data, std::size_t size) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(to.port);
  addr.sin_addr = to.address;
  return sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) ==
         static_cast<ssize_t>(size);
}

std::uint16_t UdpSocket::local_port() const {
  sockaddr_in addr{};
  socklen_t size = sizeof addr;
  if (getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &size) != 0) return 0;
  return ntohs(addr.sin_port);
}

}  // namespace vsss::live
