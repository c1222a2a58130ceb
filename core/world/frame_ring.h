// Rings of per-frame entries (the commands sent in the last frames, the delay estimate's
// detections and runs): an entry lives in the slot of its frame number and says which frame it
// holds, so a stale one is told from a current one.
#pragma once
#include <cstddef>
#include <cstdint>

namespace vsss {

// The slot of `frame` in a ring of `size` entries; frame numbers below zero (a prediction's
// first steps before frame 0) wrap like the others.
inline std::size_t frame_slot(std::int64_t frame, std::size_t size) {
  const auto n = static_cast<std::int64_t>(size);
  return static_cast<std::size_t>(((frame % n) + n) % n);
}

}  // namespace vsss
