#include "live/firasim_output.h"

#include <fmt/core.h>

#include "live/protocol_codec.h"

namespace vsss::live {

FirasimOutput::FirasimOutput(TeamColor team, Endpoint to, in_addr interface)
    : team_(team), to_(std::move(to)), socket_(UdpSocket::sender(interface)) {}

bool FirasimOutput::send(const std::vector<RobotWheels>& robots, std::int64_t) {
  const std::string bytes = encode_command_packet({team_, robots});
  const bool ok = socket_.send_to(to_, bytes.data(), bytes.size());
  ++(ok ? sent_ : failed_);
  return ok;
}

std::string FirasimOutput::description() const {
  return fmt::format("FIRASim at {}", to_.to_string());
}

std::vector<std::pair<std::string, std::int64_t>> FirasimOutput::counters() const {
  return {{"packets_sent", sent_}, {"send_failures", failed_}};
}

}  // namespace vsss::live
