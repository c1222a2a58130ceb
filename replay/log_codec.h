// The binary encodings of the match log's blobs (docs/log-format.md, "Blob encoding"): a frame's
// robots and a team tick's trace, as bit streams (replay/bit_stream.h).
//
// Each blob is described once, in log_codec.cpp, by functions that name its fields in blob order,
// each with its code:
//
//   template <class Stream>
//   void rrt_call_fields(Stream& s, RrtCall& c, std::uint64_t standard_seed) {
//     s.string_id(c.purpose);
//     ...
//     s.se(c.iterations, order::kRrtIterations, "iterations");
//     s.flag(c.solved);
//     ...
//     for (Vec2& p : s.list(c.path_m, count::kPathPoints)) s.vec2(p);
//   }
//
// The same function writes and reads: `Stream` is an Encoder, whose calls write the field, or a
// Decoder, whose calls read it into the field and check it. So the order of the fields, their
// codes and their limits are written once, and the writer and the reader cannot drift apart. The
// codes are the named constants below. The calls, in the notation of docs/log-format.md, and what
// the Decoder checks (`what` names the field in its DecodeError):
//
//   flag(b)                        u(1)
//   code(e, EnumCode)              u(bits); at most max
//   se(v, k, what), eg(v, k, what) se(k), eg(k); within the range of v's type
//   delta(id, previous, k, what)   se(k) of id - previous - 1, then previous = id; id as se()
//   below(v, base, k, what)        se(k) of base - v; v as se()
//   f64(v, T), raw(v)              f64(T); u(64) of the IEEE bits
//   vec2(v), text(s)               vec2, text
//   string_id(s)                   eg(order::kStringId) of s's id in the strings table
//   usually(v, expected)           u(1) v == expected; if not, u(64) v
//   list(items, CountCode)         count(order); within the limits and what is left. Returns
//                                  `items` (sized by the Decoder), for the caller to give each
//
// The only places that look at the direction (`Stream::kReading`) are where the blob meets the
// row's plain columns: encode_* fill the columns before the blob, and the description takes
// values from them only when reading.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "replay/bit_stream.h"
#include "replay/log_schema.h"

namespace vsss::replay::detail {

// The typical binary exponent of each kind of double, for f64() (IEEE biased: 1023 is [1, 2)). A
// double near it codes in fewer bits; any double codes exactly whatever its magnitude.
namespace exponent {
inline constexpr int kPosition = 1021;  // [0.25, 0.5) m; every vec2 too
inline constexpr int kHeading = 1023;   // [1, 2) rad
inline constexpr int kSpeed = 1021;     // [0.25, 0.5) m/s
inline constexpr int kAngularSpeed = 1024;
inline constexpr int kWheel = 1027;  // [16, 32) rad/s
inline constexpr int kCost = 1023;
}  // namespace exponent

// The exp-Golomb order of each integer field, for se() and eg(): order k codes a value below 2^k
// in k + 1 bits, and each doubling beyond costs two more, so k is about log2 of a typical value.
namespace order {
inline constexpr int kRobotId = 0;
inline constexpr int kNodeIdStep = 0;        // ticked and halted nodes: ids mostly count up by one
inline constexpr int kNodeDuration = 10;     // ns: about a microsecond
inline constexpr int kRrtIterations = 8;     // max_iterations and iterations: a few hundred
inline constexpr int kRrtTreeVertices = 8;   // about the iterations
inline constexpr int kRrtEdgeShortfall = 0;  // vertices - edges: 2 for RRTConnect's two trees
inline constexpr int kRrtDuration = 14;      // ns: tens of microseconds
inline constexpr int kTreeDuration = 14;     // ns, a robot's whole tree tick
inline constexpr int kControlDuration = 10;  // ns
inline constexpr int kStringId = 0;          // an id in the strings table
}  // namespace order

// A count of items, for list(): the order of its exp-Golomb code, the fewest bits one item takes,
// and the format's limit, far beyond any real tick. A reader treats a count beyond the limit, or
// beyond what the bits left could hold, as damage (and so never allocates for it); a writer
// refuses it (std::length_error).
struct CountCode {
  int order;
  std::size_t min_item_bits;
  std::size_t max;
};

namespace count {
// Robot observations of one team: id and five flags.
inline constexpr CountCode kFrameRobots{.order = 1, .min_item_bits = 6, .max = kMaxRobotsPerTeam};
// Role switches: robot, from, to, reason length and cost count.
inline constexpr CountCode kSwitches{.order = 0, .min_item_bits = 11, .max = 255};
inline constexpr CountCode kCosts{.order = 1, .min_item_bits = 7, .max = 255};
// A tick's robots: flags, two commands, counts, target, durations.
inline constexpr CountCode kTraceRobots{.order = 1, .min_item_bits = 24, .max = kMaxRobotsPerTeam};
// Ticked nodes of one robot: id step, status and duration.
inline constexpr CountCode kNodes{.order = 3, .min_item_bits = 14, .max = 65536};
inline constexpr CountCode kHalted{.order = 0, .min_item_bits = 1, .max = 65536};
// RRT calls of one robot: purpose, four vector tags, seed flag, counts and more.
inline constexpr CountCode kRrtCalls{.order = 0, .min_item_bits = 24, .max = 4096};
// Points of one path: a vector tag each.
inline constexpr CountCode kPathPoints{.order = 2, .min_item_bits = 2, .max = 1 << 20};
}  // namespace count

// An enumeration as a fixed-width unsigned field, for code(): its width in bits, the largest
// value a reader accepts, and what the reader says of a larger one.
struct EnumCode {
  int bits;
  std::uint64_t max;
  const char* damage;
};

inline constexpr EnumCode kRoleCode{.bits = 2, .max = kRoleCount - 1, .damage = "bad role"};
inline constexpr EnumCode kStatusCode{
    .bits = 2, .max = static_cast<std::uint64_t>(bt::Status::Running), .damage = "bad node status"};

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
