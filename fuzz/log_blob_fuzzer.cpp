// Fuzz target: a match log row's columns and blob through the reader's decoders
// (replay/log_codec.h), as MatchLogReader decodes a frames or ticks row: decode_frame and
// decode_trace (with the strings table lookup and the match seed), after the ticks row's key
// check (team_from_code, team_frame_id). SQLite itself is not fuzzed here: its rows arrive as the
// plain values below. The input is
//
//   byte 0             even: a frames row, odd: a ticks row
//   frames row         number (8 bytes), time_s, ball_x, ball_y, ball_vx, ball_vy (8 each),
//                      a flags byte (ball_seen, ball_has_velocity, any_null), then the blob
//   ticks row          key, frame, team code (8 each), time_s (8), flags byte (time_null, slot
//                      presence), world_ns, coach_ns, total_ns (8 each), 3 x (robot_id, role)
//                      (8 each), match seed (8), then the blob
//
// (little-endian; a short input reads zeros). Damage is a DecodeError, the reader's documented
// path; anything else escaping is a finding. What a decoded row must do: encode again (the
// writer's encode_frame / encode_trace) and decode from those bytes to a value that encodes to
// the very same bytes.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <string_view>

#include "fuzz/fuzz_check.h"
#include "replay/log_codec.h"

namespace {

namespace detail = vsss::replay::detail;

// The input's fixed-size fields, front to back; zeros once it runs out.
class Fields {
 public:
  explicit Fields(std::string_view bytes) : bytes_(bytes) {}
  std::uint64_t u64() {
    std::array<char, 8> b{};
    const std::size_t n = std::min<std::size_t>(8, bytes_.size());
    std::memcpy(b.data(), bytes_.data(), n);
    bytes_.remove_prefix(n);
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<std::uint8_t>(b[i]);
    return v;
  }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64() { return std::bit_cast<double>(u64()); }
  std::uint8_t byte() {
    if (bytes_.empty()) return 0;
    const auto b = static_cast<std::uint8_t>(bytes_.front());
    bytes_.remove_prefix(1);
    return b;
  }
  std::string_view rest() const { return bytes_; }

 private:
  std::string_view bytes_;
};

void frames_row(Fields& in) {
  const std::int64_t number = in.i64();
  detail::FrameColumns cols;
  cols.time_s = in.f64();
  cols.ball_x = in.f64();
  cols.ball_y = in.f64();
  cols.ball_vx = in.f64();
  cols.ball_vy = in.f64();
  const std::uint8_t flags = in.byte();
  cols.ball_seen = flags & 1;
  cols.ball_has_velocity = flags & 2;
  cols.any_null = flags & 4;
  vsss::Frame frame;
  try {
    frame = detail::decode_frame(number, cols, in.rest());
  } catch (const detail::DecodeError&) {
    return;
  }
  detail::BitWriter blob;
  detail::FrameColumns written;
  detail::encode_frame(frame, written, blob);
  const std::string bytes = blob.bytes();
  const vsss::Frame again = detail::decode_frame(number, written, bytes);
  detail::encode_frame(again, written, blob);
  vsss::fuzz::require(blob.bytes() == bytes, "a decoded frame encodes to one fixed blob");
}

// The writer's strings table, for encoding again: ids from 1 in order of first use.
class Strings {
 public:
  std::uint64_t intern(const std::string& s) {
    const auto [it, added] = ids_.emplace(s, ids_.size() + 1);
    if (added) texts_[it->second] = s;
    return it->second;
  }
  const std::string* lookup(std::uint64_t id) const {
    const auto it = texts_.find(id);
    return it == texts_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::string, std::uint64_t> ids_;
  std::map<std::uint64_t, std::string> texts_;
};

void ticks_row(Fields& in) {
  const std::int64_t key = in.i64();
  const std::int64_t frame = in.i64();
  const auto team = detail::team_from_code(in.i64());
  detail::TickColumns cols;
  cols.time_s = in.f64();
  const std::uint8_t flags = in.byte();
  cols.time_null = flags & 1;
  cols.world_ns = in.i64();
  cols.coach_ns = in.i64();
  cols.total_ns = in.i64();
  for (int i = 0; i < detail::kRobotColumnSlots; ++i) {
    cols.slots[i].present = flags & (2 << i);
    cols.slots[i].robot_id = in.i64();
    cols.slots[i].role = in.i64();
  }
  const std::uint64_t match_seed = in.u64();
  // The reader's key check (match_log_reader.cpp, read_tick_columns): a row whose key is not its
  // frame and team is damage before its blob is looked at.
  if (!team || *team == vsss::TeamColor::None || detail::team_frame_id(frame, *team) != key) return;
  // A strings table as a real log holds (RRT purposes, the leaves that call RRT; the first is
  // what log_seeds.py's logs have as id 1); other ids are missing ones.
  Strings table;
  for (const char* s :
       {"PositionAtOptimalPlace", "PredictiveRRTToBall", "RRTToBallAimingEnemyGoal", ""})
    table.intern(s);
  const detail::StringLookup lookup = [&](std::uint64_t id) { return table.lookup(id); };
  int missing = 0;
  vsss::TickTrace trace;
  try {
    trace = detail::decode_trace(frame, cols, in.rest(), match_seed, lookup, missing);
  } catch (const detail::DecodeError&) {
    return;
  }
  Strings written_table;
  const detail::StringInterner intern = [&](const std::string& s) {
    return written_table.intern(s);
  };
  const detail::StringLookup written_lookup = [&](std::uint64_t id) {
    return written_table.lookup(id);
  };
  detail::BitWriter blob;
  detail::TickColumns written;
  detail::encode_trace(trace, match_seed, intern, written, blob);
  const std::string bytes = blob.bytes();
  int missing_again = 0;
  const vsss::TickTrace again =
      detail::decode_trace(frame, written, bytes, match_seed, written_lookup, missing_again);
  vsss::fuzz::require(missing_again == 0, "a trace encoded again refers to no missing string");
  detail::encode_trace(again, match_seed, intern, written, blob);
  vsss::fuzz::require(blob.bytes() == bytes, "a decoded trace encodes to one fixed blob");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Fields in(std::string_view(reinterpret_cast<const char*>(data), size));
  if (in.byte() % 2 == 0)
    frames_row(in);
  else
    ticks_row(in);
  return 0;
}
