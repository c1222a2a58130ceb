// The video: as many frames as the range and the rate ask, of the field's size, readable back.
#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "reports/match_video.h"
#include "simulated_log.h"

namespace vsss::reports {
namespace {

TEST(MatchVideo, FrameCountFollowsRangeAndRate) {
  EXPECT_EQ(video_frame_count(0.0, 1.0, 60.0), 60);
  EXPECT_EQ(video_frame_count(2.0, 3.0, 30.0), 30);
  EXPECT_EQ(video_frame_count(0.0, 0.5, 25.0), 13);  // 12.5 frames: the last one starts inside
  EXPECT_EQ(video_frame_count(1.0, 1.0, 60.0), 0);
}

TEST(MatchVideo, HasTheExpectedFramesOfTheFieldsSize) {
  const std::string path = (testing::test_dir() / "clip.avi").string();
  VideoOptions o;
  o.from_s = 2.0;
  o.to_s = 3.5;
  o.fps = 30.0;
  o.field.width_px = 480;
  o.field.height_px = 420;
  const SteadyClock clock;
  const VideoSummary s = write_match_video(testing::simulated_log(), path, o, clock);
  EXPECT_EQ(s.frames_written, 45);
  cv::VideoCapture in(path, cv::CAP_OPENCV_MJPEG);
  ASSERT_TRUE(in.isOpened());
  EXPECT_EQ(static_cast<int>(in.get(cv::CAP_PROP_FRAME_COUNT)), 45);
  int read = 0;
  cv::Mat f;
  while (in.read(f)) {
    EXPECT_EQ(f.cols, 480);
    EXPECT_EQ(f.rows, 420);
    ++read;
  }
  EXPECT_EQ(read, 45);
}

TEST(MatchVideo, ToTheEndOfTheLog) {
  const auto& log = testing::simulated_log();
  const std::string path = (testing::test_dir() / "tail.avi").string();
  VideoOptions o;
  o.from_s = testing::kMatchS - 1.0;
  o.fps = 10.0;
  const SteadyClock clock;
  EXPECT_EQ(write_match_video(log, path, o, clock).frames_written, 10);
  o.from_s = testing::kMatchS + 5.0;
  EXPECT_THROW(write_match_video(log, path, o, clock), std::invalid_argument);
}

}  // namespace
}  // namespace vsss::reports
