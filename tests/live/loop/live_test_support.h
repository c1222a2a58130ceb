// What the end-to-end tests of `vsss live` share: the `vsss` binary run as a child process,
// free ports, recorded frames from a short simulated match, and loopback-only UDP. Every socket
// here sends to this machine only: unicast to 127.0.0.1, multicast out of and joined on the
// loopback interface with TTL 1.
#pragma once
#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#include "tests/support/temp_dir.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/clock/clock.h"
#include "live/endpoint.h"
#include "live/protocol_codec.h"
#include "live/udp_socket.h"
#include "replay/match_log_reader.h"
#include "replay/reexecution.h"
#include "sim/match_runner.h"

extern char** environ;

namespace vsss::live::test {

using vsss::test::TempDir;

inline in_addr loopback() {
  return parse_address("127.0.0.1", "test");
}

// A UDP port nobody on this machine uses now (the kernel's choice), so that tests running in
// parallel never share one.
inline std::uint16_t free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr = loopback();
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  close(fd);
  return ntohs(a.sin_port);
}

inline Endpoint endpoint(const std::string& host, std::uint16_t port) {
  return parse_endpoint(host + ":" + std::to_string(port), "test");
}

// `vsss live ...` as a child, its stdout into a file.
class VsssProcess {
 public:
  VsssProcess(const std::vector<std::string>& args, const std::string& stdout_path)
      : stdout_path_(stdout_path) {
    std::vector<std::string> all = {VSSS_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~VsssProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  void signal(int sig) const { kill(pid_, sig); }
  // The exit status, or nullopt when it is still running after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
  }
  std::string output() const {
    std::ifstream in(stdout_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string stdout_path_;
  pid_t pid_ = -1;
  bool exited_ = false;
};

// Frames of a short simulated match (chaser against chaser, so that every robot moves), as a
// vision system would have recorded them.
inline std::vector<Frame> recorded_frames(int count, std::uint64_t seed = 5) {
  struct Collect final : sim::MatchObserver {
    std::vector<Frame> frames;
    void on_frame(const Frame& f) override { frames.push_back(f); }
  } collect;
  sim::MatchSettings s;
  s.seed = seed;
  s.duration_s = count / 60.0 + 0.5;
  s.yellow = TeamKind::of(TeamKind::Id::Chaser);
  s.blue = TeamKind::of(TeamKind::Id::Chaser);
  SteppingClock clock;
  sim::run_match(s, &collect, clock);
  collect.frames.resize(static_cast<std::size_t>(count));
  return collect.frames;
}

// FIRASim's Environment for frame `i`: step 16 ms a frame, starting at 16.
inline std::string environment_bytes(const Frame& f, std::uint32_t step_ms) {
  VisionPacket p;
  p.step_ms = step_ms;
  p.frame = f;
  p.field = FiraField{1.3, 1.5, 0.4, 0.1, 0.2, 0.7, 0.15, 0.375};
  return encode_environment(p);
}

// Waits up to `timeout` for a datagram on `s`.
inline std::optional<std::string> receive(UdpSocket& s, std::chrono::milliseconds timeout) {
  pollfd p{s.fd(), POLLIN, 0};
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::vector<char> buffer(65536);
  while (true) {
    if (auto d = s.receive(buffer.data(), buffer.size()))
      return std::string(buffer.data(), d->size);
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    poll(&p, 1, static_cast<int>(left.count()));
  }
}

inline bool all_zero(const std::vector<RobotWheels>& robots) {
  for (const RobotWheels& w : robots)
    if (w.left_radps != 0.0 || w.right_radps != 0.0) return false;
  return !robots.empty();
}

// What the core decides for every recorded frame of `team`, re-executed from the log (the
// robots stop on every command but GAME_ON, as the live loop sends them), and how many of those
// frames it ticked at each world-model horizon (frames predicted ahead).
struct Reexecuted {
  std::vector<std::vector<RobotWheels>> commands;
  std::map<int, std::int64_t> horizons;
};
inline Reexecuted reexecute(const std::string& log_path, TeamColor team) {
  const auto log = replay::MatchLogReader::open(log_path);
  const auto inputs = replay::RecordedInputs::load(log);
  SteppingClock clock;
  replay::Reexecution rx(log.metadata(), team, nullptr, false, clock);
  Reexecuted out;
  for (const Frame& f : inputs.frames()) {
    const RefereeCommand referee = inputs.referee_at(f.number);
    const TickTrace& t = rx.tick(f, referee, nullptr);
    std::vector<RobotWheels> batch;
    for (const RobotTrace& r : t.robots)
      batch.push_back(referee.foul == Foul::GameOn
                          ? RobotWheels{r.robot_id, r.command.left_radps, r.command.right_radps}
                          : RobotWheels{r.robot_id, 0.0, 0.0});
    out.commands.push_back(batch);
    ++out.horizons[rx.team().world_model().horizon_frames()];
  }
  return out;
}

// Runs a command line, returns its exit status and output.
inline std::pair<int, std::string> run_command(const std::string& command) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return {-1, ""};
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace vsss::live::test
