// `vsss live`: plays a real match (FIRASim or the real robots) with the strategy core, and
// records it like a simulated one (docs/live.md).
#include <arpa/inet.h>
#include <fmt/core.h>

#include <ctime>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/clock/clock.h"
#include "core/clock/match_timing.h"
#include "live/firasim_output.h"
#include "live/live_loop.h"
#include "live/live_metadata.h"
#include "live/realtime_priority.h"
#include "live/serial_radio_output.h"
#include "live/signal_watch.h"
#include "platform/output_path.h"
#include "platform/tsc_clock.h"
#include "replay/match_log_writer.h"
#include "view/view.h"

namespace vsss::cli {

namespace {

struct LiveOptions {
  std::string team;
  std::string vision = "224.0.0.1:10002";
  std::string referee = "224.5.23.2:10003";
  std::string placement = "224.5.23.2:10004";
  std::string interface = "0.0.0.0";
  std::string output;
  std::string record;
  bool record_given = false;  // --record "" is an error, not the default name
  bool force = false;
  bool no_record = false;
  std::string view;  // --view ADDR:PORT, empty: no viewer
  std::string config = "config";
  double duration_s = 0.0;
  std::int64_t frames = 0;
  std::uint64_t seed = 1;
  std::string side;
  bool swap_sides_at_half = false;
  double vision_timeout_ms = 100.0;
  bool json = false;
  bool no_status = false;
  int realtime_priority = 20;
  double spin_ms = 1.5;
};

std::string utc_now(const char* format) {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, format, std::gmtime(&t));
  return buf;
}

// "firasim", "firasim:HOST:PORT", "serial:DEVICE", "serial:DEVICE@BAUD".
std::unique_ptr<live::CommandOutput> make_output(const std::string& text, TeamColor team,
                                                 in_addr interface) {
  if (text == "firasim")
    return std::make_unique<live::FirasimOutput>(
        team, live::parse_endpoint("127.0.0.1:20011", "--output"), interface);
  if (text.rfind("firasim:", 0) == 0)
    return std::make_unique<live::FirasimOutput>(
        team, live::parse_endpoint(text.substr(8), "--output firasim:HOST:PORT"), interface);
  if (text.rfind("serial:", 0) == 0) {
    std::string device = text.substr(7);
    int baud = 115200;
    if (const auto at = device.rfind('@'); at != std::string::npos) {
      const std::string b = device.substr(at + 1);
      device = device.substr(0, at);
      try {
        std::size_t used = 0;
        baud = std::stoi(b, &used);
        if (used != b.size()) throw std::invalid_argument(b);
      } catch (const std::exception&) {
        throw std::invalid_argument(fmt::format("--output: baud rate '{}' is not a number", b));
      }
    }
    if (device.empty()) throw std::invalid_argument("--output serial: needs a device path");
    auto radio = std::make_unique<live::SerialRadioOutput>(device, baud);  // checks the baud rate
    if (const std::string why = live::why_not_a_serial_port(device); !why.empty())
      throw std::invalid_argument("--output serial:" + device + ": " + why);
    return radio;
  }
  throw std::invalid_argument(fmt::format(
      "--output: expected firasim[:HOST:PORT] or serial:DEVICE[@BAUD], got '{}'", text));
}

// --record's path, or the default one (logs/ created for it); refused before any socket or
// serial port is opened when the log could not be written there.
std::string record_path(const LiveOptions& o) {
  std::string path = o.record;
  if (!o.record_given) {
    std::filesystem::create_directories("logs");
    path = fmt::format("logs/live-{}-{}.vsslog", utc_now("%Y%m%dT%H%M%SZ"), o.team);
  }
  check_output_file({"--record", path, o.force, {}});
  return path;
}

nlohmann::ordered_json to_json(const live::LiveSummary& m, const std::string& log_path,
                               const std::string& scheduling) {
  nlohmann::ordered_json j;
  j["stop_reason"] = m.stop_reason;
  j["frames_ticked"] = m.frames_ticked;
  j["frames_skipped"] = m.frames_skipped;
  j["frames_stale"] = m.frames_stale;
  j["datagrams"] = m.datagrams;
  j["garbage_total"] = m.garbage_total;
  j["garbage"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : m.garbage) j["garbage"][k] = v;
  j["dropped_total"] = m.dropped_total;
  j["dropped"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : m.dropped) j["dropped"][k] = v;
  j["referee_commands"] = m.referee_commands;
  j["placements_sent"] = m.placements_sent;
  j["safety_stops"] = m.safety_stops;
  j["batches_sent"] = m.batches_sent;
  j["batches_failed"] = m.batches_failed;
  j["score"] = {{"yellow", m.score_yellow}, {"blue", m.score_blue}};
  j["latency_ms"] = {{"p50", ns_to_ms(m.latency_p50_ns)},
                     {"p99", ns_to_ms(m.latency_p99_ns)},
                     {"max", ns_to_ms(m.latency_max_ns)}};
  j["horizon_frames"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : m.horizon_frames) j["horizon_frames"][std::to_string(k)] = v;
  j["output"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : m.output_counters) j["output"][k] = v;
  j["scheduling"] = scheduling;
  j["log"] = log_path;
  return j;
}

// --view's ADDR:PORT; checked before anything is opened or created.
view::ServerOptions view_server_options(const std::string& address) {
  const auto colon = address.rfind(':');
  int port = -1;
  if (colon != std::string::npos) {
    try {
      std::size_t used = 0;
      port = std::stoi(address.substr(colon + 1), &used);
      if (used != address.size() - colon - 1) port = -1;
    } catch (const std::exception&) {
      port = -1;
    }
  }
  if (colon == std::string::npos || colon == 0 || port < 0 || port > 65535)
    throw std::runtime_error("--view " + address + ": expected ADDR:PORT (127.0.0.1:0)");
  view::ServerOptions o;
  o.bind_address = address.substr(0, colon);
  o.port = port;
  return o;
}

// `vsss view --follow` inside the live process, on the log being recorded.
class LiveViewer {
 public:
  LiveViewer(const std::string& log_path, const view::ServerOptions& options)
      : log_(log_path, kTickBudgetNs), server_(log_, options) {
    fmt::print(stderr, "vsss live: view {}\n", server_.url());
    serving_ = std::thread([this] { server_.run(); });
  }
  ~LiveViewer() {
    log_.stop();  // wakes the long polls and closes the log
    server_.stop();
    serving_.join();
  }
  LiveViewer(const LiveViewer&) = delete;
  LiveViewer& operator=(const LiveViewer&) = delete;

 private:
  view::FollowedLog log_;
  view::ViewerServer server_;
  std::thread serving_;
};

int run_live_command(const LiveOptions& o) {
  const std::optional<view::ServerOptions> viewing =
      o.view.empty() ? std::nullopt : std::optional(view_server_options(o.view));
  live::LiveSettings s;
  s.team = parse_team_color(o.team);
  // FIRASim's default: blue defends the left goal (-x), yellow the right one.
  const std::string side = o.side.empty() ? (s.team == TeamColor::Blue ? "left" : "right") : o.side;
  s.defends_positive_x = side == "right";
  s.swap_sides_at_half = o.swap_sides_at_half;
  s.match_seed = o.seed;
  s.interface = live::parse_address(o.interface, "--interface");
  s.vision = live::parse_endpoint(o.vision, "--vision");
  if (o.referee != "none") s.referee = live::parse_endpoint(o.referee, "--referee");
  s.placement = live::parse_endpoint(o.placement, "--placement");
  s.duration_s = o.duration_s;
  s.max_frames = o.frames;
  s.vision_timeout_s = o.vision_timeout_ms / 1000.0;
  s.status_line = !o.no_status;
  s.spin_window_s = o.spin_ms / 1000.0;
  auto config = std::make_shared<const TeamConfig>(load_team_config(o.config));
  const std::string log_path = o.no_record ? std::string() : record_path(o);
  std::unique_ptr<live::CommandOutput> output = make_output(o.output, s.team, s.interface);

  // Before the log writer's thread starts, so that it inherits the blocked signals.
  live::SignalWatch signals;
  std::unique_ptr<replay::MatchLogWriter> log;
  if (!o.no_record) {
    replay::LogWriterOptions writing;
    writing.option = "--record";
    writing.replace = o.force;
    // Under its own name from the start: `vsss replay` reads a live recording while it grows.
    writing.readable_while_recording = true;
    log = std::make_unique<replay::MatchLogWriter>(
        log_path,
        live::live_metadata(s, *config, output->description(), utc_now("%Y-%m-%dT%H:%M:%SZ")),
        writing);
  }
  if (!o.json)
    fmt::print(stderr, "vsss live: {} team, vision {}, referee {}, commands to {}, {}\n", o.team,
               s.vision.to_string(), s.referee ? s.referee->to_string() : "none",
               output->description(), log ? "recording " + log_path : "not recording");
  // --view: the recording in a browser while it is played (docs/viewer.md), its server's
  // threads started here, so that they inherit the blocked signals and are not raised.
  std::unique_ptr<LiveViewer> viewer;
  if (viewing) viewer = std::make_unique<LiveViewer>(log_path, *viewing);
  // After the log writer's thread exists, so that only this (the loop's) thread is raised.
  const std::string scheduling = live::request_realtime_priority(o.realtime_priority);
  if (!o.json && scheduling.rfind("SCHED_FIFO", 0) != 0)
    fmt::print(stderr, "vsss live: scheduling {}\n", scheduling);
  TscClock clock;
  const live::LiveSummary m = live::run_live(s, config, *output, log.get(), signals, clock, stderr);
  // Before the log closes: a reader attached then keeps the writer from folding its WAL in.
  viewer.reset();
  if (log) {
    log->set_final("frames", std::to_string(m.frames_ticked));
    log->set_final("frames_skipped", std::to_string(m.frames_skipped));
    log->set_final("frames_stale", std::to_string(m.frames_stale));
    log->set_final("garbage_total", std::to_string(m.garbage_total));
    for (const auto& [k, v] : m.garbage) log->set_final("garbage_" + k, std::to_string(v));
    log->set_final("dropped_total", std::to_string(m.dropped_total));
    for (const auto& [k, v] : m.dropped) log->set_final("dropped_" + k, std::to_string(v));
    log->set_final("score_yellow", std::to_string(m.score_yellow));
    log->set_final("score_blue", std::to_string(m.score_blue));
    log->set_final("safety_stops", std::to_string(m.safety_stops));
    for (const auto& [k, v] : m.horizon_frames)
      log->set_final("horizon_frames_" + std::to_string(k), std::to_string(v));
    log->set_final("stop_reason", m.stop_reason);
    log->set_final("scheduling", scheduling);
    log->close();
  }
  // Played, but commands were lost on the way to the robots: exit 3, whatever the output.
  const int status = m.batches_failed > 0 ? 3 : 0;
  if (o.json) {
    fmt::print("{}\n", to_json(m, log_path, scheduling).dump());
    return status;
  }
  fmt::print(
      "stopped ({}): {} frames ticked, {} skipped, {} stale, {} garbage datagrams, {} absurd "
      "detections dropped\n",
      m.stop_reason, m.frames_ticked, m.frames_skipped, m.frames_stale, m.garbage_total,
      m.dropped_total);
  fmt::print("latency arrival to command written: p50 {:.3f} ms, p99 {:.3f} ms, max {:.3f} ms\n",
             ns_to_ms(m.latency_p50_ns), ns_to_ms(m.latency_p99_ns), ns_to_ms(m.latency_max_ns));
  fmt::print("score (from the referee): yellow {} - {} blue\n", m.score_yellow, m.score_blue);
  if (!m.horizon_frames.empty() && m.frames_ticked > 0) {
    std::string shares;
    for (const auto& [k, v] : m.horizon_frames)
      shares += fmt::format("{}{} in {:.0f} %", shares.empty() ? "" : ", ", k,
                            100.0 * static_cast<double>(v) / static_cast<double>(m.frames_ticked));
    fmt::print("predicted ahead (frames, docs/world-model.md): {}\n", shares);
  }
  fmt::print("scheduling: {}\n", scheduling);
  if (log) fmt::print("match log: {}\n", log_path);
  if (status != 0)
    fmt::print(stderr,
               "vsss live: {} of {} command batches were NOT written to {} (the log's "
               "output_failing events say when and why)\n",
               m.batches_failed, m.batches_failed + m.batches_sent, output->description());
  return status;
}

}  // namespace

void add_live_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<LiveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "live", "Play live: FIRASim/VSSReferee in, FIRASim or the radio out, recorded");
  cmd->add_option("--team", o->team, "yellow | blue")
      ->required()
      ->check(CLI::IsMember({"yellow", "blue"}));
  cmd->add_option("--vision", o->vision, "FIRASim vision, multicast or unicast ADDR:PORT")
      ->capture_default_str();
  cmd->add_option("--referee", o->referee, "VSSReferee commands ADDR:PORT, or none (GAME_ON)")
      ->capture_default_str();
  cmd->add_option("--placement", o->placement, "Where set-piece placements go, ADDR:PORT")
      ->capture_default_str();
  cmd->add_option("--interface", o->interface,
                  "Address of the interface that joins and sends multicast")
      ->capture_default_str();
  cmd->add_option("--output", o->output, "firasim[:HOST:PORT] | serial:DEVICE[@BAUD]")->required();
  auto* record = cmd->add_option(
      "--record", o->record, "Match log to write (default: logs/live-<UTC time>-<team>.vsslog)");
  cmd->add_flag("--no-record", o->no_record, "Do not record")
      ->excludes(record)
      ->excludes(add_force_flag(*cmd, o->force, "an existing --record log"));
  cmd->add_option("--view", o->view,
                  "Serve the recording in a browser while playing (vsss view --follow) on "
                  "ADDR:PORT, loopback unless ADDR says otherwise; 127.0.0.1:0 lets the kernel "
                  "pick the port (the URL is printed)")
      ->excludes("--no-record");
  cmd->add_option("--config", o->config, "Configuration directory")->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Stop after this many seconds (0: on SIGINT)")
      ->check(finite_in(0.0, kMaxTimeOptionS, "s"));
  // As many frames as the longest --duration holds at the camera's rate.
  cmd->add_option("--frames", o->frames, "Stop after this many frames ticked (0: no limit)")
      ->check(
          CLI::Range(std::int64_t{0}, static_cast<std::int64_t>(kMaxTimeOptionS * kCameraRateHz)));
  cmd->add_option("--seed", o->seed, "Match seed (planner)")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_option("--side", o->side,
                  "The goal the team defends in the first half: left (-x) or right (+x); "
                  "default FIRASim's (blue left, yellow right)")
      ->check(CLI::IsMember({"left", "right"}));
  cmd->add_flag("--swap-sides-at-half", o->swap_sides_at_half,
                "Change ends when the referee's gameHalf is a second half (SECOND_HALF, "
                "OVERTIME_SECOND_HALF); off: --side all match");
  cmd->add_option("--vision-timeout-ms", o->vision_timeout_ms,
                  "Vision silence after which every robot is stopped")
      ->check(CLI::Range(1.0, 10000.0))
      ->capture_default_str();
  cmd->add_option("--realtime-priority", o->realtime_priority,
                  "SCHED_FIFO priority of the loop (0: ordinary scheduling)")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
  cmd->add_option("--spin-ms", o->spin_ms,
                  "Busy-wait this long either side of a frame's expected arrival (0: never)")
      ->check(CLI::Range(0.0, 8.0))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  cmd->add_flag("--no-status", o->no_status, "No status line on stderr");
  cmd->callback([o, record, &run] {
    o->record_given = record->count() > 0;
    run = [o] { return run_live_command(*o); };
  });
}

}  // namespace vsss::cli
