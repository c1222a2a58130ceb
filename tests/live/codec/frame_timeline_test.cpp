#include "live/frame_timeline.h"

#include <gtest/gtest.h>

namespace vsss::live {
namespace {

TEST(live_frame_timeline, StepsGiveFrameTimesAndExposeStalePackets) {
  FrameTimeline t;
  EXPECT_EQ(t.accept(1600, 5.0), 0.0);  // the first frame is time 0, whatever its step
  EXPECT_EQ(t.judge(1600), FrameTimeline::Verdict::Stale);  // the same frame again
  EXPECT_EQ(t.judge(1584), FrameTimeline::Verdict::Stale);  // an older one, reordered
  EXPECT_EQ(t.judge(1616), FrameTimeline::Verdict::Accept);
  EXPECT_DOUBLE_EQ(t.accept(1616, 5.1), 0.016);
  EXPECT_DOUBLE_EQ(t.accept(1664, 5.2), 0.064);  // a lost frame leaves a gap in time too
}

TEST(live_frame_timeline, ARestartedSimulatorStartsANewEpochAndTimeStillIncreases) {
  FrameTimeline t;
  t.accept(60000, 0.0);
  const double before = t.accept(60016, 0.0);
  EXPECT_EQ(t.judge(16), FrameTimeline::Verdict::Accept);
  const double after = t.accept(16, 0.0);
  EXPECT_GT(after, before);
  EXPECT_DOUBLE_EQ(t.accept(32, 0.0), after + 0.016);
}

TEST(live_frame_timeline, WithoutStepsArrivalGivesTheTime) {
  FrameTimeline t;
  EXPECT_EQ(t.accept(0, 3.0), 0.0);
  EXPECT_EQ(t.judge(0), FrameTimeline::Verdict::Accept);
  EXPECT_DOUBLE_EQ(t.accept(0, 3.5), 3.5);
  EXPECT_GT(t.accept(0, 1.0), 3.5);  // never backwards
}

}  // namespace
}  // namespace vsss::live
