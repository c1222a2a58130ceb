#include "live/live_loop.h"

#include <fmt/core.h>
#include <poll.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <set>
#include <string_view>
#include <vector>

#include "core/team/team.h"
#include "live/clock_ns.h"
#include "live/frame_timeline.h"
#include "live/protocol_codec.h"
#include "live/referee_score.h"
#include "live/status_line.h"
#include "live/udp_socket.h"

namespace vsss::live {

namespace {

std::int64_t seconds_to_ns(double s) {
  return static_cast<std::int64_t>(s * 1e9);
}

// A bound on the datagrams read in one pass, so that a flood of garbage cannot keep the loop
// from ticking on the frames among it.
constexpr int kMaxDrain = 256;
// Larger than any FIRASim or VSSReferee datagram (a few hundred bytes).
constexpr std::size_t kBufferBytes = 65536;

bool same_state(const RefereeCommand& a, const RefereeCommand& b) {
  // The referee may repeat a command with a new timestamp: that is not a new command.
  return a.foul == b.foul && a.team == b.team && a.quadrant == b.quadrant && a.half == b.half;
}

bool set_piece(Foul f) {
  return f != Foul::GameOn && f != Foul::Stop && f != Foul::Halt;
}

// The side of each half comes from the referee's commands (their gameHalf), as in a simulated
// match; without a referee every half is NO_HALF, played on the first half's side.
TeamSetup team_setup(const LiveSettings& s) {
  TeamSetup setup{s.team, s.defends_positive_x, s.match_seed, false};
  setup.swap_sides_at_half = s.swap_sides_at_half;
  return setup;
}

class LiveLoop {
 public:
  LiveLoop(const LiveSettings& s, std::shared_ptr<const TeamConfig> config, CommandOutput& out,
           replay::MatchLogWriter* log, const SignalWatch& signals, const Clock& clock,
           std::FILE* status)
      : s_(s),
        field_(config->field),
        team_(std::move(config), team_setup(s), clock),
        out_(out),
        log_(log),
        signals_(signals),
        vision_(UdpSocket::receiver(s.vision, s.interface)),
        sender_(UdpSocket::sender(s.interface)),
        status_(status, s.status_line),
        buffer_(kBufferBytes) {
    if (s.referee) referee_socket_.emplace(UdpSocket::receiver(*s.referee, s.interface));
    if (!s.referee) {
      // No referee: the team plays from the first frame, and the log says so.
      referee_.foul = Foul::GameOn;
      if (log_) log_->add_referee(0, referee_);
    }
    for (int id = 0; id < 3; ++id) robot_ids_.insert(id);
  }

  LiveSummary run() {
    start_mono_ns_ = monotonic_ns();
    start_real_ns_ = realtime_now_ns();
    last_vision_ns_ = start_mono_ns_;
    const std::int64_t end_ns =
        s_.duration_s > 0 ? start_mono_ns_ + seconds_to_ns(s_.duration_s) : -1;
    while (summary_.stop_reason.empty()) {
      const std::int64_t now = monotonic_ns();
      if (end_ns >= 0 && now >= end_ns) {
        summary_.stop_reason = "duration";
        break;
      }
      std::array<pollfd, 3> fds{};
      nfds_t n = 0;
      fds[n++] = {signals_.fd(), POLLIN, 0};
      fds[n++] = {vision_.fd(), POLLIN, 0};
      if (referee_socket_) fds[n++] = {referee_socket_->fd(), POLLIN, 0};
      poll(fds.data(), n, spin_or_sleep_ms(now, poll_timeout_ms(now, end_ns)));
      if (fds[0].revents & POLLIN) {
        if (const int sig = signals_.take()) summary_.stop_reason = sigabbrev(sig);
        break;
      }
      if (referee_socket_ && (fds[2].revents & POLLIN)) read_referee();
      if (fds[1].revents & POLLIN) read_vision();
      watchdog(monotonic_ns());
      status_.update(monotonic_ns(), to_string(referee_.foul), score_.yellow(), score_.blue(),
                     summary_.garbage_total, summary_.frames_skipped, summary_.batches_failed,
                     output_failing_ ? output_error_ : std::string());
      if (s_.max_frames > 0 && summary_.frames_ticked >= s_.max_frames)
        summary_.stop_reason = "frames";
    }
    status_.finish();
    // Two batches: over UDP one may be lost, and the last command persists in FIRASim.
    stop_all("shutdown: " + summary_.stop_reason);
    stop_all("");
    finish();
    return summary_;
  }

 private:
  static std::string sigabbrev(int sig) {
    return sig == SIGINT ? "SIGINT" : (sig == SIGTERM ? "SIGTERM" : fmt::format("signal {}", sig));
  }

  int poll_timeout_ms(std::int64_t now, std::int64_t end_ns) const {
    std::int64_t wake = last_vision_ns_ + seconds_to_ns(s_.vision_timeout_s);
    if (stopped_for_silence_) wake = last_safety_ns_ + seconds_to_ns(s_.safety_repeat_s);
    if (end_ns >= 0) wake = std::min(wake, end_ns);
    if (s_.status_line) wake = std::min(wake, now + 100'000'000);
    const std::int64_t ms = (wake - now) / 1'000'000 + 1;
    return static_cast<int>(std::clamp<std::int64_t>(ms, 0, 1000));
  }

  // 0 (poll and return at once: spin) inside the window around the next frame's expected
  // arrival, else `timeout_ms` shortened to wake at the window's start.
  int spin_or_sleep_ms(std::int64_t now_mono, int timeout_ms) const {
    if (s_.spin_window_s <= 0.0 || period_ns_ <= 0.0 || summary_.frames_ticked == 0)
      return timeout_ms;
    const std::int64_t window_ns = seconds_to_ns(s_.spin_window_s);
    // The expected arrival on the monotonic clock: the last arrival moved by the clocks' offset.
    const std::int64_t offset_ns = realtime_now_ns() - now_mono;
    const std::int64_t due_ns =
        last_arrival_real_ns_ - offset_ns + static_cast<std::int64_t>(period_ns_);
    if (now_mono >= due_ns - window_ns && now_mono < due_ns + window_ns) return 0;
    if (now_mono < due_ns - window_ns)
      return std::min<int>(timeout_ms,
                           static_cast<int>((due_ns - window_ns - now_mono) / 1'000'000));
    return timeout_ms;
  }

  std::int64_t last_frame_number() const {
    return summary_.frames_ticked > 0 ? summary_.frames_ticked - 1 : 0;
  }

  void event(const std::string& kind, const std::string& detail, TeamColor team = TeamColor::None) {
    if (log_) log_->add_event({last_frame_number(), last_time_s_, kind, team, -1, detail, ""});
  }

  // Counts a batch. Commands that stop reaching the robots are said loudly: an event when the
  // output starts failing and one when it recovers, and the status line while it fails.
  void count_batch(bool written) {
    ++(written ? summary_.batches_sent : summary_.batches_failed);
    if (!written && !output_failing_) {
      output_error_ =
          out_.last_error().empty() ? out_.description() + ": write failed" : out_.last_error();
      if (output_events_++ < s_.max_logged_garbage) event("output_failing", output_error_, s_.team);
      failed_at_start_of_run_ = summary_.batches_failed - 1;
    } else if (written && output_failing_ && output_events_ <= s_.max_logged_garbage) {
      event(
          "output_recovered",
          fmt::format("{} batches not written", summary_.batches_failed - failed_at_start_of_run_),
          s_.team);
    }
    output_failing_ = !written;
  }

  void garbage(const char* socket, Refusal r, const std::string& detail) {
    const std::string key = fmt::format("{}.{}", socket, to_string(r));
    ++summary_.garbage[key];
    ++summary_.garbage_total;
    std::size_t& logged = garbage_logged_[socket];
    if (logged < s_.max_logged_garbage)
      event("garbage", fmt::format("{} {}: {}", socket, to_string(r), detail));
    else if (logged == s_.max_logged_garbage)
      event("garbage", fmt::format("{}: further garbage only counted (final.garbage_*)", socket));
    ++logged;
  }

  // An absurd detection: counted by kind and reason, logged like garbage (the first ones).
  void dropped(const DroppedDetection& x) {
    ++summary_.dropped[x.key()];
    ++summary_.dropped_total;
    if (dropped_logged_ < s_.max_logged_garbage)
      event("dropped", x.detail, x.team);
    else if (dropped_logged_ == s_.max_logged_garbage)
      event("dropped", "further absurd detections only counted (final.dropped_*)");
    ++dropped_logged_;
  }

  void read_vision() {
    std::optional<VisionPacket> newest;
    std::int64_t newest_arrival_ns = 0;
    int superseded = 0;
    for (int i = 0; i < kMaxDrain; ++i) {
      const auto d = vision_.receive(buffer_.data(), buffer_.size());
      if (!d) break;
      ++summary_.datagrams;
      if (d->truncated) {
        garbage("vision", Refusal::NotProtobuf, "datagram larger than 64 KiB");
        continue;
      }
      auto decoded = decode_environment(std::string_view(buffer_.data(), d->size), field_);
      if (!decoded.value) {
        garbage("vision", decoded.refusal, decoded.detail);
        continue;
      }
      for (const DroppedDetection& x : decoded.dropped) dropped(x);
      const std::uint32_t step = decoded.value->step_ms;
      const bool older_than_pending = newest && step != 0 && newest->step_ms != 0 &&
                                      step <= newest->step_ms &&
                                      newest->step_ms - step < FrameTimeline::kRestartBackwardsMs;
      const double arrival_s = static_cast<double>(d->arrival_ns - start_real_ns_) / 1e9;
      const FrameTimeline::Verdict verdict = timeline_.judge(step, arrival_s);
      if (verdict == FrameTimeline::Verdict::Leap) {
        timeline_.reject_leap(step, arrival_s);
        garbage(
            "vision", Refusal::AbsurdValue,
            fmt::format("step {} ms: further ahead of the last frame than time explains", step));
        continue;
      }
      if (verdict == FrameTimeline::Verdict::Stale || older_than_pending) {
        ++summary_.frames_stale;
        continue;
      }
      if (newest) ++superseded;
      newest = std::move(decoded.value);
      newest_arrival_ns = d->arrival_ns;
    }
    if (newest) tick(std::move(*newest), newest_arrival_ns, superseded);
  }

  void tick(VisionPacket packet, std::int64_t arrival_ns, int superseded) {
    Frame& frame = packet.frame;
    frame.number = summary_.frames_ticked;
    frame.time_s =
        timeline_.accept(packet.step_ms, static_cast<double>(arrival_ns - start_real_ns_) / 1e9);
    const TickTrace& trace = team_.tick(frame, referee_);
    ++summary_.horizon_frames[team_.world_model().horizon_frames()];
    // Robots stop on every command but GAME_ON (docs/protocols.md); the core does so too, and this
    // keeps it true whatever a tree does.
    const bool playing = referee_.foul == Foul::GameOn;
    wheels_.clear();
    for (const RobotTrace& r : trace.robots) {
      wheels_.push_back(playing
                            ? RobotWheels{r.robot_id, r.command.left_radps, r.command.right_radps}
                            : RobotWheels{r.robot_id, 0.0, 0.0});
      robot_ids_.insert(r.robot_id);
    }
    const bool written = out_.send(wheels_, monotonic_ns());
    const std::int64_t latency_ns = realtime_now_ns() - arrival_ns;
    count_batch(written);
    summary_.frames_skipped += superseded;
    ++summary_.frames_ticked;
    last_vision_ns_ = monotonic_ns();
    // The camera's period, smoothed, from arrivals that look like consecutive frames.
    const double dt_ns = static_cast<double>(arrival_ns - last_arrival_real_ns_);
    if (last_arrival_real_ns_ > 0 && dt_ns > 5e6 && dt_ns < 50e6)
      period_ns_ = period_ns_ > 0.0 ? 0.9 * period_ns_ + 0.1 * dt_ns : dt_ns;
    last_arrival_real_ns_ = arrival_ns;
    last_time_s_ = frame.time_s;
    if (stopped_for_silence_) event("vision", "frames again: play resumes");
    stopped_for_silence_ = false;
    latencies_.push_back(latency_ns);
    status_.tick(trace.total_ns, latency_ns);
    // Recording after the command is out: the log never delays the robots.
    if (log_) {
      log_->add_frame(frame);
      log_->add_trace(s_.team, trace);
      log_->add_latency(s_.team, frame.number, latency_ns, superseded);
    }
    last_frame_ = std::move(frame);
  }

  void read_referee() {
    for (int i = 0; i < kMaxDrain; ++i) {
      const auto d = referee_socket_->receive(buffer_.data(), buffer_.size());
      if (!d) break;
      if (d->truncated) {
        garbage("referee", Refusal::NotProtobuf, "datagram larger than 64 KiB");
        continue;
      }
      auto decoded = decode_referee_command(std::string_view(buffer_.data(), d->size));
      if (!decoded.value) {
        garbage("referee", decoded.refusal, decoded.detail);
        continue;
      }
      apply_referee(*decoded.value);
    }
  }

  void apply_referee(const RefereeCommand& c) {
    if (have_referee_ && same_state(c, referee_)) return;
    have_referee_ = true;
    referee_ = c;
    ++summary_.referee_commands;
    // In force from the next frame the team ticks: re-execution gives it to that frame.
    if (log_) log_->add_referee(summary_.frames_ticked, c);
    if (auto scorer = score_.update(c))
      event("goal",
            fmt::format("{} scores (inferred from the KICKOFF for {})", to_string(*scorer),
                        to_string(c.team)),
            *scorer);
    if (c.foul != Foul::GameOn)
      stop_all(fmt::format("referee {}", to_string(c.foul)));  // at once, not at the next frame
    if (set_piece(c.foul) && last_frame_) send_placement(c);
  }

  void send_placement(const RefereeCommand& c) {
    const std::vector<PlacedRobot> placed = team_.placement(c, *last_frame_);
    if (placed.empty()) return;  // the referee places a team that sends nothing
    const std::string bytes = encode_placement({s_.team, placed});
    if (sender_.send_to(s_.placement, bytes.data(), bytes.size())) {
      ++summary_.placements_sent;
      std::string where;
      for (const PlacedRobot& p : placed)
        where += fmt::format(" {}:({:.3f},{:.3f},{:.0f}deg)", p.id, p.pose.position_m.x,
                             p.pose.position_m.y, p.pose.heading_rad * 180.0 / 3.141592653589793);
      event("placement", fmt::format("{} for {}:{}", to_string(c.foul), to_string(c.team), where),
            s_.team);
    }
  }

  // Zero speeds to every robot the team has commanded (0, 1, 2 before the first frame).
  void stop_all(const std::string& why) {
    wheels_.clear();
    for (int id : robot_ids_) wheels_.push_back({id, 0.0, 0.0});
    const std::int64_t now = monotonic_ns();
    count_batch(out_.send(wheels_, now));
    last_safety_ns_ = now;
    if (!why.empty()) {
      ++summary_.safety_stops;
      event("safety_stop", why, s_.team);
    }
  }

  void watchdog(std::int64_t now) {
    if (now - last_vision_ns_ <= seconds_to_ns(s_.vision_timeout_s)) return;
    if (!stopped_for_silence_) {
      stopped_for_silence_ = true;
      stop_all(fmt::format("vision silent for more than {:.0f} ms", s_.vision_timeout_s * 1e3));
    } else if (now - last_safety_ns_ >= seconds_to_ns(s_.safety_repeat_s)) {
      // Repeated: a radio that was reconnected, or a datagram that was lost, still stops.
      stop_all("");
    }
  }

  void finish() {
    std::sort(latencies_.begin(), latencies_.end());
    const auto at = [this](double q) {
      return latencies_[static_cast<std::size_t>(q * static_cast<double>(latencies_.size() - 1))];
    };
    if (!latencies_.empty()) {
      summary_.latency_p50_ns = at(0.50);
      summary_.latency_p99_ns = at(0.99);
      summary_.latency_max_ns = latencies_.back();
    }
    summary_.score_yellow = score_.yellow();
    summary_.score_blue = score_.blue();
    summary_.output_counters = out_.counters();
  }

  const LiveSettings& s_;
  FieldGeometry field_;
  Team team_;
  CommandOutput& out_;
  replay::MatchLogWriter* log_;
  const SignalWatch& signals_;
  UdpSocket vision_;
  std::optional<UdpSocket> referee_socket_;
  UdpSocket sender_;
  StatusLine status_;
  std::vector<char> buffer_;
  FrameTimeline timeline_;
  RefereeScore score_;
  RefereeCommand referee_;  // HALT until the referee speaks
  bool have_referee_ = false;
  std::set<int> robot_ids_;
  std::vector<RobotWheels> wheels_;
  std::optional<Frame> last_frame_;
  double last_time_s_ = 0.0;
  std::int64_t start_mono_ns_ = 0, start_real_ns_ = 0;
  std::int64_t last_vision_ns_ = 0, last_safety_ns_ = 0;
  bool stopped_for_silence_ = false;
  std::int64_t last_arrival_real_ns_ = 0;
  double period_ns_ = 0.0;  // between frames, 0 until known
  std::map<std::string, std::size_t> garbage_logged_;
  bool output_failing_ = false;  // the last batch was not written
  std::string output_error_;
  std::int64_t failed_at_start_of_run_ = 0;
  std::size_t output_events_ = 0;  // output_failing events logged (bounded like garbage)
  std::size_t dropped_logged_ = 0;
  std::vector<std::int64_t> latencies_;
  LiveSummary summary_;
};

}  // namespace

LiveSummary run_live(const LiveSettings& settings, std::shared_ptr<const TeamConfig> config,
                     CommandOutput& output, replay::MatchLogWriter* log, const SignalWatch& signals,
                     const Clock& clock, std::FILE* status) {
  LiveLoop loop(settings, std::move(config), output, log, signals, clock, status);
  return loop.run();
}

}  // namespace vsss::live
