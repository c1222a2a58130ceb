#include "live/endpoint.h"

#include <arpa/inet.h>
#include <fmt/core.h>
#include <netdb.h>

#include <charconv>
#include <stdexcept>

namespace vsss::live {

bool Endpoint::multicast() const {
  return IN_MULTICAST(ntohl(address.s_addr));
}

std::string Endpoint::to_string() const {
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &address, text, sizeof text);
  return fmt::format("{}:{}", text, port);
}

in_addr parse_address(const std::string& text, const std::string& what) {
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) == 1) return a;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (text.empty() || getaddrinfo(text.c_str(), nullptr, &hints, &found) != 0 || !found)
    throw std::invalid_argument(
        fmt::format("{}: '{}' is not an IPv4 address or a known host name", what, text));
  a = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  return a;
}

Endpoint parse_endpoint(const std::string& text, const std::string& what) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos)
    throw std::invalid_argument(fmt::format("{}: expected ADDR:PORT, got '{}'", what, text));
  const std::string port_text = text.substr(colon + 1);
  unsigned port = 0;
  const auto [end, error] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (error != std::errc{} || end != port_text.data() + port_text.size() || port == 0 ||
      port > 65535)
    throw std::invalid_argument(
        fmt::format("{}: '{}' is not a port number (1 to 65535)", what, port_text));
  Endpoint e;
  e.host = text.substr(0, colon);
  e.address = parse_address(e.host, what);
  e.port = static_cast<std::uint16_t>(port);
  return e;
}

}  // namespace vsss::live
