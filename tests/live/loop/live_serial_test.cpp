// `vsss live` driving the radio over a pseudo-terminal pair (posix_openpt): every packet decodes
// with a valid CRC and the speeds the core decided; the port closed mid-run is reopened; every
// robot gets zero speeds when vision stops and after SIGINT.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <nlohmann/json.hpp>

#include "live/radio_packet.h"
#include "tests/live/loop/live_test_support.h"

namespace vsss::live {
namespace {

using namespace std::chrono_literals;

// The master side of a pseudo-terminal, read as the radio transmitter would read its serial
// line.
class PtyMaster {
 public:
  PtyMaster() {
    fd_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    // Not inherited by `vsss`: the line must really go away when the test closes it.
    if (fd_ >= 0) fcntl(fd_, F_SETFD, FD_CLOEXEC);
    if (fd_ >= 0 && grantpt(fd_) == 0 && unlockpt(fd_) == 0) slave_ = ptsname(fd_);
  }
  ~PtyMaster() { close_master(); }
  void close_master() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }
  const std::string& slave() const { return slave_; }

  // The next whole batch (one packet per robot, one sequence number), within `timeout`.
  std::optional<std::vector<RadioPacket>> batch(std::chrono::milliseconds timeout,
                                                std::size_t robots = 3) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (true) {
      while (!packets_.empty()) {
        // A batch is the packets of one sequence number, in a row.
        std::size_t n = 1;
        while (n < packets_.size() && packets_[n].sequence == packets_[0].sequence) ++n;
        if (n < packets_.size() || n >= robots) {
          std::vector<RadioPacket> b(packets_.begin(), packets_.begin() + static_cast<long>(n));
          packets_.erase(packets_.begin(), packets_.begin() + static_cast<long>(n));
          if (b.size() == robots) return b;
          incomplete_ += 1;
          continue;
        }
        break;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now());
      pollfd p{fd_, POLLIN, 0};
      if (left.count() > 0) poll(&p, 1, static_cast<int>(left.count()));
      char buf[4096];
      const ssize_t n = read(fd_, buf, sizeof buf);
      if (n > 0) {
        for (const RadioPacket& pk :
             parser_.feed(std::string_view(buf, static_cast<std::size_t>(n))))
          packets_.push_back(pk);
        continue;
      }
      if (left.count() <= 0) return std::nullopt;
      if (n < 0 && errno == EIO) std::this_thread::sleep_for(1ms);  // no slave open yet
    }
  }
  const RadioStreamParser& parser() const { return parser_; }
  int incomplete() const { return incomplete_; }

 private:
  int fd_ = -1;
  std::string slave_;
  RadioStreamParser parser_;
  std::vector<RadioPacket> packets_;
  int incomplete_ = 0;
};

bool all_zero(const std::vector<RadioPacket>& b) {
  for (const RadioPacket& p : b)
    if (p.left_radps != 0.0 || p.right_radps != 0.0) return false;
  return !b.empty();
}

// Points `link` at `target` in one step (rename), as udev does for /dev/serial/by-id.
void point(const std::string& link, const std::string& target) {
  const std::string tmp = link + ".new";
  std::filesystem::remove(tmp);
  std::filesystem::create_symlink(target, tmp);
  std::filesystem::rename(tmp, link);
}

TEST(live_serial, PacketsDecodeWithTheCoresSpeedsAcrossAReopenAndStopOnSilenceAndSigint) {
  const auto frames = test::recorded_frames(400, 13);
  test::TempDir dir;
  auto pty1 = std::make_unique<PtyMaster>();
  ASSERT_FALSE(pty1->slave().empty());
  const std::string radio = dir / "radio";
  point(radio, pty1->slave());
  const auto vision = test::endpoint("224.0.0.1", test::free_udp_port());
  UdpSocket out = UdpSocket::sender(test::loopback());
  const std::string log = dir / "serial.vsslog";
  test::VsssProcess vsss(
      {"live", "--team", "yellow", "--vision", vision.to_string(), "--interface", "127.0.0.1",
       "--referee", "none", "--output", "serial:" + radio + "@115200", "--record", log,
       "--duration", "120", "--json", "--no-status"},
      dir / "serial.json");
  ASSERT_TRUE(vsss.started());
  std::size_t next = 0;
  auto send_frame = [&] {
    const std::string bytes =
        test::environment_bytes(frames[next], static_cast<std::uint32_t>(16 * (next + 1)));
    ASSERT_TRUE(out.send_to(vision, bytes.data(), bytes.size()));
    ++next;
  };

  // Ready: no vision yet, so every robot is stopped.
  auto ready = pty1->batch(20000ms);
  ASSERT_TRUE(ready) << "no batch from vsss live";
  EXPECT_TRUE(all_zero(*ready));
  // Frame 0 ends the silence; its answer may come after a repeated stop: drain both.
  send_frame();
  while (pty1->batch(50ms)) {
  }
  // From here every frame answers with exactly one batch, and the sequence number advances by
  // one a batch, written or not: the frame of a batch follows from its sequence number.
  std::vector<std::pair<std::size_t, std::vector<RadioPacket>>> answered;
  for (int i = 0; i < 150; ++i) {
    send_frame();
    auto b = pty1->batch(3000ms);
    ASSERT_TRUE(b) << "no answer to frame " << next - 1;
    answered.emplace_back(next - 1, *b);
  }
  const auto [anchor_frame, anchor_batch] = answered.back();
  const std::uint8_t anchor_seq = anchor_batch[0].sequence;

  // The port disappears (the transmitter unplugged) and comes back at the same path.
  pty1->close_master();
  auto pty2 = std::make_unique<PtyMaster>();
  point(radio, pty2->slave());
  int after_reopen = 0;
  for (int i = 0; i < 200 && after_reopen < 60; ++i) {
    send_frame();
    // Frames keep coming faster than the 100 ms silence limit, so no stop batch interleaves.
    if (auto b = pty2->batch(after_reopen > 0 ? 3000ms : 40ms)) {
      const std::size_t frame =
          anchor_frame + static_cast<std::uint8_t>((*b)[0].sequence - anchor_seq);
      answered.emplace_back(frame, *b);
      EXPECT_EQ(frame, next - 1) << "a batch late or skipped";
      ++after_reopen;
    }
  }
  if (after_reopen < 60) {
    vsss.signal(SIGINT);
    vsss.wait(20000ms);
    FAIL() << "the port was not reopened: " << vsss.output();
  }

  // Vision stops: zero speeds within 100 ms, repeated while silent.
  int zero_batches = 0;
  const auto silence_end = std::chrono::steady_clock::now() + 350ms;
  while (std::chrono::steady_clock::now() < silence_end)
    if (auto b = pty2->batch(50ms)) {
      EXPECT_TRUE(all_zero(*b));
      ++zero_batches;
    }
  EXPECT_GE(zero_batches, 2);
  // Vision again, then SIGINT: the last thing on the line stops every robot.
  send_frame();
  auto resumed = pty2->batch(3000ms);
  ASSERT_TRUE(resumed);
  answered.emplace_back(next - 1, *resumed);
  vsss.signal(SIGINT);
  std::optional<std::vector<RadioPacket>> last;
  while (auto b = pty2->batch(1000ms)) last = b;
  ASSERT_TRUE(last);
  EXPECT_TRUE(all_zero(*last));
  // Batches were lost while the transmitter was away: the match ran, and the exit code says so.
  EXPECT_EQ(vsss.wait(20000ms), 3);
  const auto summary = nlohmann::json::parse(vsss.output());
  EXPECT_EQ(summary["frames_skipped"], 0);
  EXPECT_GE(summary["output"]["port_opens"], 2) << summary.dump();
  EXPECT_GE(summary["output"]["port_failures"], 1) << summary.dump();
  EXPECT_GE(summary["batches_failed"], 1) << summary.dump();
  // ... and the log says when the commands stopped reaching the port, why, and when they came back.
  const auto [q, events] = test::run_command(
      "sqlite3 " + log +
      " \"SELECT kind || ':' || detail FROM events WHERE kind LIKE 'output_%' ORDER BY id\"");
  EXPECT_EQ(q, 0) << events;
  EXPECT_NE(events.find("output_failing:"), std::string::npos) << events;
  EXPECT_NE(events.find("output_recovered:"), std::string::npos) << events;
  EXPECT_LT(events.find("output_failing:"), events.find("output_recovered:")) << events;

  // Every byte on both lines was a whole packet with a valid CRC.
  for (const PtyMaster* p : {pty1.get(), pty2.get()}) {
    EXPECT_EQ(p->parser().crc_errors(), 0);
    EXPECT_EQ(p->parser().skipped_bytes(), 0);
    EXPECT_EQ(p->incomplete(), 0);
  }
  // The speeds are the core's, as re-executing the log decides them, at the wire's 0.01 rad/s.
  const auto expected = test::reexecute(log, TeamColor::Yellow).commands;
  ASSERT_EQ(expected.size(), next);
  int moving = 0;
  for (const auto& [frame, batch] : answered) {
    ASSERT_LT(frame, expected.size());
    ASSERT_EQ(batch.size(), expected[frame].size());
    for (std::size_t r = 0; r < batch.size(); ++r) {
      EXPECT_EQ(batch[r].robot_id, expected[frame][r].id);
      EXPECT_EQ(batch[r].left_radps,
                radio_speed_units(expected[frame][r].left_radps) * kRadioSpeedUnitRadps)
          << "frame " << frame << " robot " << r;
      EXPECT_EQ(batch[r].right_radps,
                radio_speed_units(expected[frame][r].right_radps) * kRadioSpeedUnitRadps);
    }
    moving += !all_zero(batch);
  }
  EXPECT_GT(moving, static_cast<int>(answered.size()) / 2);
  const auto [status, text] = test::run_command(std::string(VSSS_BINARY) + " replay verify " + log);
  EXPECT_EQ(status, 0) << text;
}

}  // namespace
}  // namespace vsss::live
