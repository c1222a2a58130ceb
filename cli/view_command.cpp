// `vsss view LOG [--port N] [--bind ADDR] [--open] [--follow]`: the match in a browser
// (docs/viewer.md).
#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "cli/commands.h"
#include "cli/option_values.h"
#include "core/clock/match_timing.h"
#include "platform/termination_cleanup.h"
#include "view/view.h"

extern char** environ;

namespace vsss::cli {

namespace {

struct ViewCommandOptions {
  std::string log;
  int port = 0;
  std::string bind = "127.0.0.1";
  bool open = false;
  bool follow = false;
  double budget_ms = kTickBudgetMs;
};

// Starts the desktop's browser on `url` when there is a desktop (xdg-open and a display);
// says so otherwise. The browser is not waited for.
void open_in_browser(const std::string& url) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    fmt::print(stderr, "view: no desktop here (DISPLAY is not set): open {} yourself\n", url);
    return;
  }
  pid_t pid = 0;
  const char* argv[] = {"xdg-open", url.c_str(), nullptr};
  if (posix_spawnp(&pid, "xdg-open", nullptr, nullptr, const_cast<char* const*>(argv), environ) !=
      0) {
    fmt::print(stderr, "view: cannot run xdg-open: open {} yourself\n", url);
    return;
  }
  // xdg-open hands the URL to the browser and returns; reaped so that it leaves no zombie.
  waitpid(pid, nullptr, 0);
}

int run_view(const ViewCommandOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto budget_ns = static_cast<std::int64_t>(o.budget_ms * 1e6);
  std::unique_ptr<view::FollowedLog> followed;
  std::unique_ptr<view::LogSource> source;
  if (o.follow) {
    followed = std::make_unique<view::FollowedLog>(o.log, budget_ns);
  } else {
    source = std::make_unique<view::FixedLog>(view::LoadedLog::open(o.log, budget_ns));
  }
  const view::LogSource& log = followed ? *followed : *source;
  view::ServerOptions options;
  options.bind_address = o.bind;
  options.port = o.port;
  view::ViewerServer server(log, options);
  const auto s = log.snapshot();
  fmt::print("view: {} ({} frames, {:.1f} s{}), loaded in {:.2f} s\n", o.log, s->frame_count,
             static_cast<double>(s->frame_count > 0 ? s->last_frame + 1 : 0) / kCameraRateHz,
             o.follow ? ", following" : "",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  fmt::print("{}\n", server.url());
  std::fflush(stdout);
  // Ctrl-C, SIGTERM: the server stops taking requests and the process ends (128 + the signal);
  // the log was only ever read.
  TerminationCleanup stop_on_signal([&server, &followed] {
    if (followed) followed->stop();  // wakes the long polls, which hold the server's threads
    server.stop();
    fmt::print(stderr, "view: stopped\n");
  });
  if (o.open) open_in_browser(server.url());
  server.run();
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ViewCommandOptions>();
  CLI::App* c = app.add_subcommand(
      "view",
      "The match in a browser: field, timeline, every robot's tree (docs/viewer.md). Serves on "
      "127.0.0.1 (this machine only) unless --bind says otherwise; prints the URL");
  c->add_option("log", o->log, "Match log (.vsslog), opened read-only")->required();
  c->add_option("--port", o->port, "TCP port (default 0: the kernel picks a free one)")
      ->check(CLI::Range(0, 65535));
  c->add_option("--bind", o->bind,
                "Address to listen on (default 127.0.0.1, loopback only; 0.0.0.0 serves every "
                "network this machine is on)");
  c->add_flag("--open", o->open, "Start the desktop's browser on the page (xdg-open)");
  c->add_flag("--follow", o->follow,
              "The log is still being written (live play, a simulation's LOG.partial): show "
              "each frame as it is committed");
  c->add_option("--budget-ms", o->budget_ms,
                "The team tick's budget the timeline marks ticks over, milliseconds (default 10)")
      ->check(finite_in(0.001, 1000.0, "ms"));
  c->callback([o, &run] { run = [o] { return run_view(*o); }; });
}

}  // namespace vsss::cli
