// The binary encodings of the match log's blobs (docs/log-format.md, "Blob encoding"): a frame's
// robots and a team tick's trace, as bit streams (replay/bit_stream.h). A damaged blob throws
// DecodeError.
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
#include "replay/bit_stream.h"
#include "replay/log_schema.h"

namespace vsss::replay::detail {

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
}  // namespace limit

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

// The seed the core gives RRT call `call_index` of robot `robot_id` on `frame` (architecture.md,
// contract 1: a splitmix64 chain over match seed, frame, robot, call). A recorded seed equal to
// it is stored as one bit. Frozen here as part of the log format: if the core ever derives its
// seeds differently, its seeds are simply stored in full.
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
