// Private to analysis/: cuts a per-frame value (a role, a leaf, a possession) into intervals of
// consecutive frames with the same value. A missing frame ends an interval without starting the
// next one from it, so intervals never bridge a gap in the log.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

namespace vsss::analysis {

template <class Key>
struct TrackedInterval {
  Key key{};
  std::int64_t first_frame = 0, last_frame = 0;
  double start_s = 0.0, end_s = 0.0;
  bool started_by_change = false;  // the previous frame had another value
  bool ended_by_change = false;    // the next frame has another value
};

template <class Key>
class IntervalTracker {
 public:
  explicit IntervalTracker(double frame_period_s) : period_s_(frame_period_s) {}

  // Frames in increasing order; a closed interval is appended to `out`.
  void add(std::int64_t frame, double time_s, const Key& key,
           std::vector<TrackedInterval<Key>>& out) {
    bool contiguous = false;
    if (open_) {
      contiguous = frame == open_->last_frame + 1;
      if (contiguous && open_->key == key) {
        open_->last_frame = frame;
        last_time_s_ = time_s;
        return;
      }
      open_->ended_by_change = contiguous;
      open_->end_s = contiguous ? time_s : last_time_s_ + period_s_;
      out.push_back(*open_);
    }
    open_ = TrackedInterval<Key>{key, frame, frame, time_s, time_s, contiguous, false};
    last_time_s_ = time_s;
  }

  void finish(std::vector<TrackedInterval<Key>>& out) {
    if (!open_) return;
    open_->end_s = last_time_s_ + period_s_;
    out.push_back(*open_);
    open_.reset();
  }

 private:
  double period_s_;
  std::optional<TrackedInterval<Key>> open_;
  double last_time_s_ = 0.0;
};

}  // namespace vsss::analysis
