// UDP sockets for the live loop: a receiver (unicast, or multicast joined on a chosen
// interface) that reads without blocking and gives each datagram's kernel arrival time, and a
// sender whose multicast leaves by a chosen interface with TTL 1 (the field's network only) and
// loops back to this machine (a simulator or referee running here must hear it).
#pragma once
#include <netinet/in.h>

#include <cstdint>
#include <optional>
#include <string>

#include "live/endpoint.h"

namespace vsss::live {

struct Datagram {
  std::size_t size = 0;         // bytes in the receive buffer
  bool truncated = false;       // larger than the buffer: the rest was lost
  std::int64_t arrival_ns = 0;  // CLOCK_REALTIME, from the kernel when it stamps the packet
};

class UdpSocket {
 public:
  // Bound to `local`'s port. A multicast `local` is joined on `interface` (INADDR_ANY: the
  // kernel's choice); a unicast one is bound to its address. Throws std::runtime_error naming
  // the endpoint.
  static UdpSocket receiver(const Endpoint& local, in_addr interface);
  // For sending: multicast leaves by `interface`, TTL 1, looped back to this machine.
  static UdpSocket sender(in_addr interface);

  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  int fd() const { return fd_; }
  // The next queued datagram into `buffer`, or nullopt when none is waiting (never blocks).
  std::optional<Datagram> receive(char* buffer, std::size_t capacity);
  // Sends one datagram; false (and errno) when the kernel refused it.
  bool send_to(const Endpoint& to, const void* data, std::size_t size);
  std::uint16_t local_port() const;

 private:
  explicit UdpSocket(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace vsss::live
