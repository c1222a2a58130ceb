// The binary encodings of the match log's blobs (docs/log-format.md, "Blob encoding"): a frame's
// robots and a team tick's trace, as bit streams of exp-Golomb integers and exactly reversible
// double codes. Writers append to a BitWriter; readers decode with a BitReader that checks every
// read and count against what is left, so a damaged blob throws DecodeError and never reads past
// its end.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "replay/log_schema.h"

namespace vsss::replay::detail {

class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Vec2 values a blob refers back to instead of repeating them (a path starts where its call
// starts, a target is often a path point): this many most recent literals are searchable.
inline constexpr std::size_t kVec2Window = 32;

// The typical binary exponent of each kind of double (IEEE biased: 1023 is [1, 2)). A double
// near it codes in fewer bits; any double codes exactly whatever its magnitude.
namespace exponent {
inline constexpr int kPosition = 1021;  // [0.25, 0.5) m
inline constexpr int kHeading = 1023;   // [1, 2) rad
inline constexpr int kSpeed = 1021;     // [0.25, 0.5) m/s
inline constexpr int kAngularSpeed = 1024;
inline constexpr int kWheel = 1027;  // [16, 32) rad/s
inline constexpr int kCost = 1023;
}  // namespace exponent

// Format limits, far beyond any real tick: a reader treats larger counts as damage (and so never
// allocates for them), a writer refuses them (std::length_error).
namespace limit {
inline constexpr std::size_t kRobots = 255;  // per team, in a frame or a tick
inline constexpr std::size_t kSwitches = 255;
inline constexpr std::size_t kCosts = 255;
inline constexpr std::size_t kNodes = 65536;  // per robot and tick
inline constexpr std::size_t kHalted = 65536;
inline constexpr std::size_t kRrtCalls = 4096;
inline constexpr std::size_t kPathPoints = 1 << 20;
inline constexpr std::size_t kTextBytes = 1 << 20;
}  // namespace limit

class BitWriter {
 public:
  void clear();
  // The bytes written so far, the last one padded with zero bits.
  const std::string& bytes();

  void bits(std::uint64_t v, int n);                  // n <= 64 bits, least significant first
  void eg(std::uint64_t v, int k);                    // exp-Golomb of order k
  void count(std::size_t n, int k, std::size_t max);  // eg(), refusing n > max
  void se(std::int64_t v, int k);                     // zigzag, then exp-Golomb
  void f64(double v, int typical_exponent);
  void text(std::string_view s);
  void vec2(Vec2 v, int typical_exponent = exponent::kPosition);

 private:
  std::string buf_;
  std::uint64_t acc_ = 0;
  int acc_bits_ = 0;
  bool flushed_ = false;
  std::vector<Vec2> history_;
};

class BitReader {
 public:
  explicit BitReader(std::string_view data)
      : data_(reinterpret_cast<const unsigned char*>(data.data())), size_bits_(data.size() * 8) {}

  std::size_t remaining_bits() const { return size_bits_ - pos_; }
  std::uint64_t bits(int n);
  std::uint64_t eg(int k);
  std::int64_t se(int k);
  double f64(int typical_exponent);
  std::string text();
  Vec2 vec2(int typical_exponent = exponent::kPosition);
  // A count of at most `max` items each taking at least `min_bits`: a larger count, or one
  // larger than what is left, is damage; refusing it keeps garbage from allocating gigabytes.
  std::size_t count(int k, std::size_t min_bits, std::size_t max);
  std::int64_t se_in(int k, std::int64_t lo, std::int64_t hi, const char* what);
  std::uint64_t eg_max(int k, std::uint64_t hi, const char* what);
  // Only the zero bits padding the last byte may be left.
  void expect_end();

 private:
  std::uint64_t peek(int n) const;

  const unsigned char* data_;
  std::size_t size_bits_;
  std::size_t pos_ = 0;
  std::vector<Vec2> history_;
};

// The plain columns of a frames row.
struct FrameColumns {
  double time_s = 0.0;
  bool ball_seen = false;
  double ball_x = 0.0, ball_y = 0.0;
  bool ball_has_velocity = false;
  double ball_vx = 0.0, ball_vy = 0.0;
  bool any_null = false;  // a REAL column read back NULL (NaN was written)
};

void encode_frame(const Frame& f, FrameColumns& cols, BitWriter& robots_blob);
Frame decode_frame(std::int64_t number, const FrameColumns& cols, std::string_view robots_blob);

// The plain columns of a ticks row.
struct TickColumns {
  struct Slot {
    bool present = false;  // robotN is not NULL
    std::int64_t robot_id = 0;
    std::int64_t role = 0;
  };
  double time_s = 0.0;
  bool time_null = false;
  std::int64_t world_ns = 0, coach_ns = 0, total_ns = 0;
  std::array<Slot, kRobotColumnSlots> slots;
};

// The seed the core gives RRT call `call_index` of robot `robot_id` on `frame`
// (docs/architecture.md, contract 1: a splitmix64 chain over match seed, frame, robot, call). A
// recorded seed equal to it is stored as one bit. Frozen here as part of the log format: if the
// core ever derives its seeds differently, its seeds are simply stored in full.
std::uint64_t standard_rrt_seed(std::uint64_t match_seed, std::int64_t frame, int robot_id,
                                int call_index);

// Gives the id of a string in the log's strings table, adding it when new.
using StringInterner = std::function<std::uint64_t(const std::string&)>;
// Gives the text of a string id, or nullptr when the strings table does not have it.
using StringLookup = std::function<const std::string*(std::uint64_t)>;

void encode_trace(const TickTrace& t, std::uint64_t match_seed, const StringInterner& intern,
                  TickColumns& cols, BitWriter& blob);
// `missing_strings` counts string ids the lookup did not know (their text becomes "?").
TickTrace decode_trace(std::int64_t frame, const TickColumns& cols, std::string_view blob,
                       std::uint64_t match_seed, const StringLookup& lookup, int& missing_strings);

}  // namespace vsss::replay::detail
