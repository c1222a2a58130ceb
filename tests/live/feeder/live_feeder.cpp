// A stand-in for FIRASim's vision: sends the frames of a simulated match as Environment packets
// at a camera's rate, by multicast out of the loopback interface (TTL 1) or unicast to
// 127.0.0.1, and counts the command packets that come back. For the latency measurement of
// docs/live.md and the shell test next to it:
//   live_feeder VISION_ADDR:PORT COMMAND_PORT FRAMES RATE_HZ
//   live_feeder --free-port   (prints a UDP port free on this machine now)
// It starts once `vsss live` is listening: the first command packet (its stop for vision
// silence) says so.
#include <fmt/core.h>
#include <poll.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/clock/clock.h"
#include "live/endpoint.h"
#include "live/protocol_codec.h"
#include "live/udp_socket.h"
#include "sim/match_runner.h"

int main(int argc, char** argv) {
  using namespace vsss;
  if (argc == 2 && std::string(argv[1]) == "--free-port") {
    live::Endpoint any_port;  // port 0: the kernel picks a free one
    any_port.address = live::parse_address("127.0.0.1", "probe");
    live::UdpSocket probe = live::UdpSocket::receiver(any_port, any_port.address);
    fmt::print("{}\n", probe.local_port());
    return 0;
  }
  if (argc != 5) {
    fmt::print(stderr, "usage: live_feeder VISION_ADDR:PORT COMMAND_PORT FRAMES RATE_HZ\n");
    return 2;
  }
  try {
    const live::Endpoint vision = live::parse_endpoint(argv[1], "vision");
    const in_addr lo = live::parse_address("127.0.0.1", "interface");
    if (!vision.multicast() && vision.address.s_addr != lo.s_addr)
      throw std::invalid_argument("this feeder sends to 127.0.0.1 or by loopback multicast only");
    const live::Endpoint commands =
        live::parse_endpoint(fmt::format("127.0.0.1:{}", argv[2]), "command port");
    const int frames = std::atoi(argv[3]);
    const double rate_hz = std::atof(argv[4]);
    if (frames <= 0 || rate_hz <= 0) throw std::invalid_argument("FRAMES and RATE_HZ > 0");

    struct Collect final : sim::MatchObserver {
      std::vector<Frame> frames;
      void on_frame(const Frame& f) override { frames.push_back(f); }
    } collect;
    sim::MatchSettings s;
    s.seed = 21;
    s.duration_s = frames / 60.0 + 1.0;
    s.yellow = s.blue = TeamKind::of(TeamKind::Id::Chaser);
    SteppingClock clock;
    sim::run_match(s, &collect, clock);

    live::UdpSocket out = live::UdpSocket::sender(lo);
    live::UdpSocket in = live::UdpSocket::receiver(commands, lo);
    std::vector<char> buffer(65536);
    pollfd ready{in.fd(), POLLIN, 0};
    if (poll(&ready, 1, 30000) <= 0) throw std::runtime_error("vsss live never answered");
    while (in.receive(buffer.data(), buffer.size())) {
    }
    int answers = 0;
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
      std::this_thread::sleep_until(
          start + std::chrono::duration_cast<std::chrono::nanoseconds>(period * i));
      live::VisionPacket p;
      p.step_ms = static_cast<std::uint32_t>(16 * (i + 1));
      p.frame = collect.frames[static_cast<std::size_t>(i) % collect.frames.size()];
      const std::string bytes = live::encode_environment(p);
      out.send_to(vision, bytes.data(), bytes.size());
      while (in.receive(buffer.data(), buffer.size())) ++answers;
    }
    pollfd pf{in.fd(), POLLIN, 0};
    while (poll(&pf, 1, 50) > 0)
      while (in.receive(buffer.data(), buffer.size())) ++answers;
    fmt::print("sent {} frames at {} Hz, {} command packets back\n", frames, rate_hz, answers);
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "live_feeder: {}\n", e.what());
    return 2;
  }
}
