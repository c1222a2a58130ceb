// Commands to FIRASim: one fira_message.sim_to_ref.Packet per batch, wheel speeds in rad/s, to
// the simulator's command port (UDP 20011 by default).
#pragma once
#include <memory>

#include "live/command_output.h"
#include "live/endpoint.h"
#include "live/udp_socket.h"

namespace vsss::live {

class FirasimOutput final : public CommandOutput {
 public:
  // `interface` is the multicast interface, used only when `to` is a multicast group.
  FirasimOutput(TeamColor team, Endpoint to, in_addr interface);
  bool send(const std::vector<RobotWheels>& robots, std::int64_t now_ns) override;
  std::string description() const override;
  std::vector<std::pair<std::string, std::int64_t>> counters() const override;

 private:
  TeamColor team_;
  Endpoint to_;
  UdpSocket socket_;
  std::int64_t sent_ = 0, failed_ = 0;
};

}  // namespace vsss::live
