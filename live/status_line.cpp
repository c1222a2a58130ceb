#include "live/status_line.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>

#include "core/clock/clock.h"

namespace vsss::live {

namespace {
constexpr std::int64_t kWindowNs = 500'000'000;
constexpr std::int64_t kPipePeriodNs = 5'000'000'000;
}  // namespace

StatusLine::StatusLine(std::FILE* out, bool enabled)
    : out_(out), enabled_(enabled && out), terminal_(out && isatty(fileno(out))) {}

void StatusLine::tick(std::int64_t tick_ns, std::int64_t latency_ns) {
  ++ticks_;
  tick_sum_ns_ += tick_ns;
  latency_sum_ns_ += latency_ns;
  latency_max_ns_ = std::max(latency_max_ns_, latency_ns);
}

void StatusLine::update(std::int64_t now_ns, std::string_view referee, int score_yellow,
                        int score_blue, std::int64_t garbage, std::int64_t skipped,
                        std::int64_t batches_lost, std::string_view output_error) {
  if (!enabled_) return;
  if (window_start_ns_ < 0) window_start_ns_ = last_print_ns_ = now_ns;
  const std::int64_t elapsed_ns = now_ns - window_start_ns_;
  if (elapsed_ns < kWindowNs) return;
  if (!terminal_ && now_ns - last_print_ns_ < kPipePeriodNs) return;
  const double n = static_cast<double>(std::max<std::int64_t>(ticks_, 1));
  std::string line = fmt::format(
      "{:5.1f} fps | tick {:6.3f} ms | latency {:6.3f} ms (max {:6.3f}) | {} | yellow {} - {} "
      "blue | skipped {} | garbage {}",
      static_cast<double>(ticks_) * 1e9 / static_cast<double>(elapsed_ns),
      ns_to_ms(tick_sum_ns_) / n, ns_to_ms(latency_sum_ns_) / n, ns_to_ms(latency_max_ns_), referee,
      score_yellow, score_blue, skipped, garbage);
  if (!output_error.empty())
    line += fmt::format(" | COMMANDS NOT WRITTEN ({} lost): {}", batches_lost, output_error);
  else if (batches_lost > 0)
    line += fmt::format(" | lost {}", batches_lost);
  if (terminal_)
    fmt::print(out_, "\r\x1b[K{}", line);
  else
    fmt::print(out_, "{}\n", line);
  std::fflush(out_);
  drawn_ = terminal_;
  window_start_ns_ = last_print_ns_ = now_ns;
  ticks_ = tick_sum_ns_ = latency_sum_ns_ = latency_max_ns_ = 0;
}

void StatusLine::finish() {
  if (drawn_) fmt::print(out_, "\n");
  drawn_ = false;
}

}  // namespace vsss::live
