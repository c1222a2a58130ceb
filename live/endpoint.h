// A UDP address as the command line gives it ("224.0.0.1:10002", "localhost:20011").
#pragma once
#include <netinet/in.h>

#include <cstdint>
#include <string>

namespace vsss::live {

struct Endpoint {
  std::string host;  // as given
  in_addr address{};
  std::uint16_t port = 0;

  bool multicast() const;
  std::string to_string() const;
};

// "HOST:PORT"; HOST is an IPv4 address or a name that resolves to one. Throws
// std::invalid_argument with a message naming `what` on anything else.
Endpoint parse_endpoint(const std::string& text, const std::string& what);
// An IPv4 address or host name alone; throws std::invalid_argument.
in_addr parse_address(const std::string& text, const std::string& what);

}  // namespace vsss::live
