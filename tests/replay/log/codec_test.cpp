// The blob decoders are bounds-checked: a blob cut short, flipped or made of garbage throws
// DecodeError (or decodes to something), and never reads past its end or allocates wildly.
#include <bit>
#include <limits>
#include <random>

#include "core/planning/rrt_planner.h"
#include "replay/log_codec.h"
#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

using detail::BitReader;
using detail::BitWriter;
using detail::DecodeError;

constexpr std::uint64_t kMatchSeed = 99;

struct Encoded {
  detail::TickColumns cols;
  std::string blob;
  TickTrace trace;
};

std::vector<Encoded> sample_traces(int n) {
  SyntheticMatch match({.seed = kMatchSeed, .edge_cases = true});
  std::vector<std::string> strings;
  std::vector<Encoded> out;
  BitWriter w;
  for (int i = 0; i < n; ++i) {
    match.next_frame();
    Encoded e;
    e.trace = match.trace(TeamColor::Blue);
    detail::encode_trace(
        e.trace, kMatchSeed,
        [&](const std::string& s) {
          for (std::size_t k = 0; k < strings.size(); ++k)
            if (strings[k] == s) return k + 1;
          strings.push_back(s);
          return strings.size();
        },
        e.cols, w);
    e.blob = w.bytes();
    out.push_back(std::move(e));
  }
  return out;
}

// Strings are looked up by id; a missing one is counted, not fatal.
const std::string* any_string(std::uint64_t id) {
  static const std::string kText = "purpose";
  return id < 100 ? &kText : nullptr;
}

TEST(MatchLogCodec, ExpGolombLimits) {
  BitWriter w;
  const std::uint64_t values[] = {0,   1,         127,
                                  128, 1'000'000, std::numeric_limits<std::uint64_t>::max()};
  for (int k : {0, 1, 3, 10, 14})
    for (std::uint64_t v : values) w.eg(v, k);
  w.se(std::numeric_limits<std::int64_t>::min(), 0);
  w.se(std::numeric_limits<std::int64_t>::max(), 8);
  w.se(-1, 0);
  const std::string bytes = w.bytes();
  BitReader r(bytes);
  for (int k : {0, 1, 3, 10, 14})
    for (std::uint64_t v : values) EXPECT_EQ(r.eg(k), v) << "k " << k;
  EXPECT_EQ(r.se(0), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(r.se(8), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(r.se(0), -1);
  EXPECT_NO_THROW(r.expect_end());

  const std::string zeros(10, '\0');  // 80 zero bits: a prefix longer than any code
  BitReader bad(zeros);
  EXPECT_THROW(bad.eg(0), DecodeError);
}

TEST(MatchLogCodec, EveryDoubleCodesExactly) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                0.3,
                                1e-310,
                                -1e-320,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                std::bit_cast<double>(std::uint64_t{0x7ff0000000000123}),  // sNaN
                                std::bit_cast<double>(std::uint64_t{0xfff8000000abcdef}),
                                static_cast<double>(0.3f),
                                static_cast<double>(12.7f) / 10.0,
                                static_cast<double>(-431.25f) / 1000.0,
                                40.0,
                                1e300,
                                3e38,
                                4e38};
  std::mt19937_64 rng(8);
  for (int i = 0; i < 2000; ++i) values.push_back(std::bit_cast<double>(rng()));
  for (int exponent : {0, 1021, 1027, 2047}) {
    BitWriter w;
    for (double v : values) w.f64(v, exponent);
    const std::string bytes = w.bytes();
    BitReader r(bytes);
    for (double v : values) EXPECT_EQ(bits(r.f64(exponent)), bits(v)) << v;
    EXPECT_NO_THROW(r.expect_end());
  }
}

// The log's frozen copy of the core's seed derivation still matches the core: if it does not,
// logs stay correct but store every seed in full.
TEST(MatchLogCodec, StandardSeedMatchesTheCore) {
  for (std::int64_t frame : {0, 1, 35999})
    for (int robot : {0, 2})
      for (int call : {0, 3})
        EXPECT_EQ(detail::standard_rrt_seed(42, frame, robot, call),
                  rrt_seed(42, frame, robot, call));
}

TEST(MatchLogCodec, HugeCountsAreRefusedNotAllocated) {
  BitWriter w;
  w.bits(0, 1);                     // time in the column
  w.eg(0, 0);                       // no switches
  w.eg(std::uint64_t{1} << 40, 1);  // robots
  w.bits(0, 64);
  int missing = 0;
  EXPECT_THROW(detail::decode_trace(0, {}, w.bytes(), kMatchSeed, any_string, missing),
               DecodeError);
}

TEST(MatchLogCodec, EveryTruncationOfATraceIsDetected) {
  for (const Encoded& e : sample_traces(40)) {
    int missing = 0;
    const TickTrace full =
        detail::decode_trace(e.trace.frame_number, e.cols, e.blob, kMatchSeed, any_string, missing);
    EXPECT_EQ(full.robots.size(), e.trace.robots.size());
    for (std::size_t n = 0; n < e.blob.size(); ++n) {
      // A copy of exactly n bytes, so that a read past its end is a read past an allocation.
      const std::string cut = e.blob.substr(0, n);
      EXPECT_THROW(detail::decode_trace(0, e.cols, cut, kMatchSeed, any_string, missing),
                   DecodeError)
          << "cut at " << n << " of " << e.blob.size();
    }
  }
}

TEST(MatchLogCodec, FlippedBytesAndGarbageNeverCrash) {
  std::mt19937_64 rng(1);
  int thrown = 0, decoded = 0;
  for (const Encoded& e : sample_traces(60)) {
    for (int round = 0; round < 50; ++round) {
      std::string b = e.blob;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<char>(rng());
      int missing = 0;
      try {
        detail::decode_trace(0, e.cols, b, kMatchSeed, any_string, missing);
        ++decoded;
      } catch (const DecodeError&) {
        ++thrown;
      }
    }
  }
  for (int round = 0; round < 3000; ++round) {
    std::string b(rng() % 600, '\0');
    for (auto& c : b) c = static_cast<char>(rng());
    int missing = 0;
    try {
      detail::decode_trace(0, {}, b, kMatchSeed, any_string, missing);
    } catch (const DecodeError&) {
      ++thrown;
    }
    detail::FrameColumns cols;
    try {
      detail::decode_frame(0, cols, b);
    } catch (const DecodeError&) {
      ++thrown;
    }
  }
  EXPECT_GT(thrown, 0);
  EXPECT_GE(decoded, 0);
}

TEST(MatchLogCodec, NoMoreRobotsThanATeamMayField) {
  Frame f;
  for (int id = 0; id < static_cast<int>(kMaxRobotsPerTeam); ++id) {
    RobotObservation r;
    r.id = id;
    r.seen = true;
    r.pose = {{0.01 * id, 0.0}, 0.0};
    f.yellow.push_back(r);
  }
  BitWriter w;
  detail::FrameColumns cols;
  detail::encode_frame(f, cols, w);
  EXPECT_EQ(detail::decode_frame(0, cols, w.bytes()).yellow.size(), kMaxRobotsPerTeam);
  // One more is refused by the writer, and the reader's count code has the same limit (a log
  // of 200 robots a frame would make every drawing and re-execution crawl).
  f.yellow.push_back(f.yellow.back());
  BitWriter more;
  detail::FrameColumns more_cols;
  EXPECT_THROW(detail::encode_frame(f, more_cols, more), std::length_error);
  EXPECT_EQ(detail::count::kFrameRobots.max, kMaxRobotsPerTeam);
  EXPECT_EQ(detail::count::kTraceRobots.max, kMaxRobotsPerTeam);
}

TEST(MatchLogCodec, FrameTruncationsAreDetected) {
  SyntheticMatch match({.seed = 4, .edge_cases = true});
  BitWriter w;
  for (int i = 0; i < 50; ++i) {
    const Frame f = match.next_frame();
    detail::FrameColumns cols;
    detail::encode_frame(f, cols, w);
    const std::string blob = w.bytes();
    expect_same_frame(f, detail::decode_frame(f.number, cols, blob));
    for (std::size_t n = 0; n < blob.size(); ++n)
      EXPECT_THROW(detail::decode_frame(0, cols, blob.substr(0, n)), DecodeError);
  }
}

}  // namespace
}  // namespace vsss::replay::test
