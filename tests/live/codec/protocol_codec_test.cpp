// The FIRASim and VSSReferee codecs against hand-made wire bytes (the field numbers of
// docs/protocols.md), every kind of garbage refused with its reason, and an absurd detection
// dropped from a frame that passes otherwise.
#include "live/protocol_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "tests/live/codec/wire_bytes.h"

namespace vsss::live {
namespace {

using test::WireBytes;

// fira_message.Robot: robot_id=1, x=2, y=3, orientation=4, vx=5, vy=6, vorientation=7.
WireBytes robot(int id, double x, double y, double orientation, double vx = 0.0, double vy = 0.0,
                double w = 0.0) {
  WireBytes r;
  r.varint(1, static_cast<std::uint64_t>(id));
  r.fixed64(2, x).fixed64(3, y).fixed64(4, orientation).fixed64(5, vx).fixed64(6, vy).fixed64(7, w);
  return r;
}

// An Environment: step=1, frame=2 {ball=1 {x=1, y=2, z=3, vx=4, vy=5, vz=6}, robots_yellow=2,
// robots_blue=3}, field=3 {width=1, length=2, goal_width=3, ...}, goals_blue=4, goals_yellow=5.
WireBytes frame_bytes(double ball_x) {
  WireBytes ball;
  ball.fixed64(1, ball_x).fixed64(2, -0.125).fixed64(3, 0.0).fixed64(4, 1.5).fixed64(5, -0.5);
  WireBytes frame;
  frame.message(1, ball);
  frame.message(2, robot(0, -0.25, 0.0, 0.5, 0.1, 0.2, 3.0));
  frame.message(2, robot(2, -0.7, 0.3, -1.0));
  frame.message(3, robot(1, 0.5, -0.2, 3.0));
  return frame;
}

WireBytes environment(double ball_x = 0.25) {
  WireBytes field;
  field.fixed64(1, 1.3).fixed64(2, 1.5).fixed64(3, 0.4).fixed64(4, 0.1).fixed64(5, 0.2);
  field.fixed64(6, 0.7).fixed64(7, 0.15).fixed64(8, 0.375);
  WireBytes env;
  env.varint(1, 4816).message(2, frame_bytes(ball_x)).message(3, field).varint(4, 2).varint(5, 1);
  return env;
}

const FieldGeometry kField;

RobotObservation test_robot(int id) {
  RobotObservation r;
  r.id = id;
  r.seen = true;
  r.pose = {{0.01 * id, 0.0}, 0.0};
  return r;
}

TEST(live_codec, AValueWiderThanItsFieldIsGarbageNotTruncated) {
  // robot_id is a uint32: protobuf keeps the low 32 bits of 2^32 + 1, which would be robot 1.
  WireBytes wide;
  wide.varint(1, (std::uint64_t{1} << 32) + 1).fixed64(2, 0.1).fixed64(3, 0.0).fixed64(4, 0.0);
  WireBytes frame;
  frame.message(2, wide);
  WireBytes env;
  env.varint(1, 4816).message(2, frame);
  const auto d = decode_environment(env.str(), kField);
  EXPECT_FALSE(d.value);
  EXPECT_EQ(d.refusal, Refusal::AbsurdValue);
  EXPECT_NE(d.detail.find("frame.robots_yellow.robot_id = 4294967297"), std::string::npos)
      << d.detail;
  WireBytes late;
  late.varint(1, std::uint64_t{1} << 40).message(2, frame_bytes(0.25));
  const auto s = decode_environment(late.str(), kField);
  EXPECT_FALSE(s.value);
  EXPECT_NE(s.detail.find("step = 1099511627776"), std::string::npos) << s.detail;
  // The largest value that fits is no garbage (a later check may still find it absurd).
  WireBytes fits;
  fits.varint(1, 4294967295u).message(2, frame_bytes(0.25));
  EXPECT_TRUE(decode_environment(fits.str(), kField).value);
}

TEST(live_codec, DecodesAnEnvironmentByFieldNumber) {
  const auto d = decode_environment(environment().str(), kField);
  ASSERT_TRUE(d.value) << d.detail;
  const VisionPacket& p = *d.value;
  EXPECT_EQ(p.step_ms, 4816u);
  EXPECT_TRUE(p.frame.ball.seen);
  EXPECT_EQ(p.frame.ball.position_m, (Vec2{0.25, -0.125}));
  EXPECT_TRUE(p.frame.ball.has_velocity);
  EXPECT_EQ(p.frame.ball.velocity_mps, (Vec2{1.5, -0.5}));
  ASSERT_EQ(p.frame.yellow.size(), 2u);
  EXPECT_EQ(p.frame.yellow[0].id, 0);
  EXPECT_EQ(p.frame.yellow[0].pose.position_m, (Vec2{-0.25, 0.0}));
  EXPECT_EQ(p.frame.yellow[0].pose.heading_rad, 0.5);
  EXPECT_EQ(p.frame.yellow[0].velocity_mps, (Vec2{0.1, 0.2}));
  EXPECT_EQ(p.frame.yellow[0].angular_velocity_radps, 3.0);
  EXPECT_TRUE(p.frame.yellow[0].seen);
  EXPECT_EQ(p.frame.yellow[1].id, 2);
  ASSERT_EQ(p.frame.blue.size(), 1u);
  EXPECT_EQ(p.frame.blue[0].id, 1);
  EXPECT_EQ(p.frame.blue[0].pose.heading_rad, 3.0);
  ASSERT_TRUE(p.field);
  EXPECT_EQ(p.field->width_m, 1.3);
  EXPECT_EQ(p.field->length_m, 1.5);
  EXPECT_EQ(p.field->penalty_point_m, 0.375);
  EXPECT_EQ(p.goals_blue, 2u);
  EXPECT_EQ(p.goals_yellow, 1u);
}

TEST(live_codec, EnvironmentRoundTrip) {
  const VisionPacket p = *decode_environment(environment().str(), kField).value;
  // The hand-made bytes hold zeros that proto3 leaves out, so compare after a decode.
  const auto again = decode_environment(encode_environment(p), kField);
  ASSERT_TRUE(again.value);
  EXPECT_EQ(*again.value, p);
}

TEST(live_codec, CommandPacketHasTheWireFieldNumbers) {
  // Packet: cmd=1 {robot_commands=1 {id=1, yellowteam=2, wheel_left=6, wheel_right=7}}.
  WireBytes c0, c1, commands, packet;
  c0.varint(1, 0).varint(2, 1).fixed64(6, 12.5).fixed64(7, -3.25);
  c1.varint(1, 2).varint(2, 1).fixed64(6, -0.5).fixed64(7, 30.0);
  commands.message(1, c0).message(1, c1);
  packet.message(1, commands);
  // Proto3 leaves zero values out: robot 0's id is not on the wire.
  WireBytes c0_wire;
  c0_wire.varint(2, 1).fixed64(6, 12.5).fixed64(7, -3.25);
  WireBytes expected_commands, expected;
  expected_commands.message(1, c0_wire).message(1, c1);
  expected.message(1, expected_commands);
  const CommandPacket p{TeamColor::Yellow, {{0, 12.5, -3.25}, {2, -0.5, 30.0}}};
  EXPECT_EQ(encode_command_packet(p), expected.str());
  const auto d = decode_command_packet(packet.str());
  ASSERT_TRUE(d.value) << d.detail;
  EXPECT_EQ(*d.value, p);
  // Blue: yellowteam false, so absent.
  const auto blue =
      decode_command_packet(encode_command_packet({TeamColor::Blue, {{1, 1.0, 2.0}}}));
  ASSERT_TRUE(blue.value);
  EXPECT_EQ(blue.value->team, TeamColor::Blue);
}

TEST(live_codec, DecodesARefereeCommandByFieldNumber) {
  // VSSRef_Command: foul=1, teamcolor=2, foulQuadrant=3, timestamp=4, gameHalf=5.
  WireBytes m;
  m.varint(1, 3).varint(2, 1).varint(3, 4).fixed64(4, 123.5).varint(5, 2);
  const auto d = decode_referee_command(m.str());
  ASSERT_TRUE(d.value) << d.detail;
  EXPECT_EQ(d.value->foul, Foul::FreeBall);
  EXPECT_EQ(d.value->team, TeamColor::Yellow);
  EXPECT_EQ(d.value->quadrant, Quadrant::Q4);
  EXPECT_EQ(d.value->timestamp_s, 123.5);
  EXPECT_EQ(d.value->half, Half::Second);
  EXPECT_EQ(encode_referee_command(*d.value), m.str());
  WireBytes game_on;
  game_on.varint(1, 6).varint(2, 2).fixed64(4, 1.0).varint(5, 1);
  const auto g = decode_referee_command(game_on.str());
  ASSERT_TRUE(g.value);
  EXPECT_EQ(g.value->foul, Foul::GameOn);
  EXPECT_EQ(g.value->team, TeamColor::None);
  EXPECT_EQ(g.value->quadrant, Quadrant::None);
}

TEST(live_codec, PlacementInDegreesWithTheWireFieldNumbers) {
  // VSSRef_Placement: world=1 {teamColor=1, robots=2 {robot_id=1, x=2, y=3, orientation=4}}.
  const PlacementPacket p{TeamColor::Yellow,
                          {{0, {{0.7, 0.0}, std::numbers::pi / 2}}, {1, {{0.1, -0.25}, 0.0}}}};
  WireBytes r0, r1, world, expected;
  r0.fixed64(2, 0.7).fixed64(4, 90.0);  // zero id and y are left out
  r1.varint(1, 1).fixed64(2, 0.1).fixed64(3, -0.25);
  world.varint(1, 1).message(2, r0).message(2, r1);
  expected.message(1, world);
  EXPECT_EQ(encode_placement(p), expected.str());
  const auto d = decode_placement(expected.str());
  ASSERT_TRUE(d.value) << d.detail;
  EXPECT_EQ(d.value->team, TeamColor::Yellow);
  ASSERT_EQ(d.value->robots.size(), 2u);
  EXPECT_NEAR(d.value->robots[0].pose.heading_rad, std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(d.value->robots[1].pose.position_m, (Vec2{0.1, -0.25}));
}

TEST(live_codec, EmptyAndRandomBytesAreNotProtobuf) {
  const auto empty = decode_environment("", kField);
  EXPECT_FALSE(empty.value);
  EXPECT_EQ(empty.refusal, Refusal::NotProtobuf);
  EXPECT_FALSE(decode_referee_command("").value);
  std::mt19937 rng(7);
  int refused = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string bytes(1 + rng() % 200, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    const auto d = decode_environment(bytes, kField);
    if (!d.value) {
      ++refused;
      EXPECT_FALSE(d.detail.empty());
    }
  }
  // Random bytes parse as an Environment with a frame and a ball only by a fluke.
  EXPECT_EQ(refused, 2000);
}

TEST(live_codec, UnknownFieldsAloneAreRefusedLikeAnEmptyDatagram) {
  // Found by fuzz/referee_packet_fuzzer: bytes of an unknown field only parsed as the all-default
  // command (FREE_KICK for blue), which the codec's own encoder writes as the empty datagram the
  // decoder refuses.
  WireBytes unknown;
  unknown.varint(9, 99).fixed64(12, 1.0);
  const auto d = decode_referee_command(unknown.str());
  EXPECT_FALSE(d.value);
  EXPECT_EQ(d.refusal, Refusal::WrongMessage) << d.detail;
  EXPECT_FALSE(decode_placement(unknown.str()).value);
  EXPECT_FALSE(decode_command_packet(unknown.str()).value);
  EXPECT_FALSE(decode_environment(unknown.str(), kField).value);
  // Beside a known field, an unknown one is a newer sender's addition: accepted.
  unknown.varint(1, 6);
  const auto game_on = decode_referee_command(unknown.str());
  ASSERT_TRUE(game_on.value) << game_on.detail;
  EXPECT_EQ(game_on.value->foul, Foul::GameOn);
}

TEST(live_codec, EveryTruncationInsideTheFrameIsRefused) {
  const std::string bytes = environment().str();
  // Every prefix that ends before the frame's last byte.
  const std::size_t frame_end =
      WireBytes().varint(1, 4816).message(2, frame_bytes(0.25)).str().size();
  ASSERT_LT(frame_end, bytes.size());
  for (std::size_t n = 0; n < frame_end; ++n) {
    const auto d = decode_environment(bytes.substr(0, n), kField);
    EXPECT_FALSE(d.value) << "prefix of " << n << " bytes accepted";
  }
}

TEST(live_codec, WrongMessagesAreRefused) {
  const std::string packet = encode_command_packet({TeamColor::Yellow, {{0, 1.0, 1.0}}});
  const auto as_env = decode_environment(packet, kField);
  EXPECT_FALSE(as_env.value);
  EXPECT_EQ(as_env.refusal, Refusal::WrongMessage) << as_env.detail;
  RefereeCommand c;
  c.foul = Foul::Stop;
  c.team = TeamColor::Blue;
  c.timestamp_s = 3.0;
  const auto ref_as_env = decode_environment(encode_referee_command(c), kField);
  EXPECT_FALSE(ref_as_env.value);
  const auto env_as_ref = decode_referee_command(environment().str());
  EXPECT_FALSE(env_as_ref.value);
  EXPECT_EQ(env_as_ref.refusal, Refusal::WrongMessage) << env_as_ref.detail;
  // An Environment without a frame carries no vision.
  const auto no_frame = decode_environment(WireBytes().varint(1, 16).str(), kField);
  EXPECT_FALSE(no_frame.value);
  EXPECT_EQ(no_frame.refusal, Refusal::WrongMessage);
}

TEST(live_codec, AFrameWithoutABallIsAFrame) {
  // A camera that lost the ball (a robot over it) sends the frame without one: the robots pass.
  WireBytes frame;
  frame.message(2, robot(0, -0.25, 0.0, 0.5)).message(3, robot(1, 0.5, -0.2, 3.0));
  const auto d = decode_environment(WireBytes().varint(1, 16).message(2, frame).str(), kField);
  ASSERT_TRUE(d.value) << d.detail;
  EXPECT_FALSE(d.value->frame.ball.seen);
  EXPECT_EQ(d.value->frame.yellow.size(), 1u);
  EXPECT_EQ(d.value->frame.blue.size(), 1u);
  EXPECT_TRUE(d.dropped.empty());
  // And back: an unseen ball is not written, so it stays unseen.
  const auto again = decode_environment(encode_environment(*d.value), kField);
  ASSERT_TRUE(again.value);
  EXPECT_EQ(*again.value, *d.value);
}

TEST(live_codec, AnAbsurdDetectionIsDroppedAndTheRestOfTheFramePasses) {
  const VisionPacket clean = *decode_environment(environment().str(), kField).value;
  // The ball at NaN: the ball is not seen, the three robots pass untouched.
  const auto nan = decode_environment(environment(std::nan("")).str(), kField);
  ASSERT_TRUE(nan.value) << nan.detail;
  EXPECT_FALSE(nan.value->frame.ball.seen);
  EXPECT_EQ(nan.value->frame.yellow, clean.frame.yellow);
  EXPECT_EQ(nan.value->frame.blue, clean.frame.blue);
  ASSERT_EQ(nan.dropped.size(), 1u);
  EXPECT_TRUE(nan.dropped[0].ball);
  EXPECT_EQ(nan.dropped[0].key(), "ball.not_finite");
  // 40 m away: far outside.
  const auto far = decode_environment(environment(40.0).str(), kField);
  ASSERT_TRUE(far.value);
  EXPECT_FALSE(far.value->frame.ball.seen);
  ASSERT_EQ(far.dropped.size(), 1u);
  EXPECT_EQ(far.dropped[0].key(), "ball.far_outside");
  // In the goal, or just behind a wall, is plausible (vision noise, a ball in the goal).
  const auto in_goal = decode_environment(environment(0.83).str(), kField);
  ASSERT_TRUE(in_goal.value);
  EXPECT_TRUE(in_goal.value->frame.ball.seen);
  EXPECT_TRUE(in_goal.dropped.empty());

  // One robot 12 m off the field, one with an infinite orientation, one too fast: each is
  // taken off its team's list with its reason, and nothing else changes.
  VisionPacket p = clean;
  p.frame.yellow[1].pose.position_m = {12.0, 0.0};
  p.frame.blue[0].pose.heading_rad = std::numeric_limits<double>::infinity();
  auto d = decode_environment(encode_environment(p), kField);
  ASSERT_TRUE(d.value) << d.detail;
  EXPECT_EQ(d.value->frame.ball, clean.frame.ball);
  ASSERT_EQ(d.value->frame.yellow.size(), 1u);
  EXPECT_EQ(d.value->frame.yellow[0], clean.frame.yellow[0]);
  EXPECT_TRUE(d.value->frame.blue.empty());
  ASSERT_EQ(d.dropped.size(), 2u);
  EXPECT_EQ(d.dropped[0].key(), "robot.far_outside");
  EXPECT_EQ(d.dropped[0].team, TeamColor::Yellow);
  EXPECT_EQ(d.dropped[0].robot_id, 2);
  EXPECT_EQ(d.dropped[1].key(), "robot.not_finite");
  EXPECT_EQ(d.dropped[1].team, TeamColor::Blue);
  p = clean;
  p.frame.blue[0].velocity_mps = {300.0, 0.0};
  d = decode_environment(encode_environment(p), kField);
  ASSERT_TRUE(d.value);
  EXPECT_TRUE(d.value->frame.blue.empty());
  ASSERT_EQ(d.dropped.size(), 1u);
  EXPECT_EQ(d.dropped[0].key(), "robot.too_fast");
  // Two detections of one robot: neither can be trusted.
  p = clean;
  p.frame.yellow[1].id = p.frame.yellow[0].id;
  d = decode_environment(encode_environment(p), kField);
  ASSERT_TRUE(d.value);
  EXPECT_TRUE(d.value->frame.yellow.empty());
  EXPECT_EQ(d.value->frame.blue, clean.frame.blue);
  ASSERT_EQ(d.dropped.size(), 2u);
  EXPECT_EQ(d.dropped[0].key(), "robot.listed_twice");
  // An id no robot has.
  WireBytes frame;
  frame.message(2, robot(40, 0.1, 0.1, 0.0)).message(2, robot(1, 0.2, 0.1, 0.0));
  d = decode_environment(WireBytes().varint(1, 16).message(2, frame).str(), kField);
  ASSERT_TRUE(d.value);
  ASSERT_EQ(d.value->frame.yellow.size(), 1u);
  EXPECT_EQ(d.value->frame.yellow[0].id, 1);
  ASSERT_EQ(d.dropped.size(), 1u);
  EXPECT_EQ(d.dropped[0].key(), "robot.bad_id");
}

TEST(live_codec, AbsurdValuesAreRefused) {
  // What no single detection explains refuses the packet: more robots than a team has, a field
  // of impossible size.
  VisionPacket p = *decode_environment(environment().str(), kField).value;
  for (int id = 3; id < 20; ++id) p.frame.yellow.push_back(test_robot(id));
  const auto crowd = decode_environment(encode_environment(p), kField);
  EXPECT_FALSE(crowd.value);
  EXPECT_EQ(crowd.refusal, Refusal::AbsurdValue) << crowd.detail;
  p = *decode_environment(environment().str(), kField).value;
  p.field->width_m = std::nan("");
  const auto field = decode_environment(encode_environment(p), kField);
  EXPECT_FALSE(field.value);
  EXPECT_EQ(field.refusal, Refusal::AbsurdValue) << field.detail;

  WireBytes foul42;
  foul42.varint(1, 42).fixed64(4, 1.0);
  const auto bad_foul = decode_referee_command(foul42.str());
  EXPECT_FALSE(bad_foul.value);
  EXPECT_EQ(bad_foul.refusal, Refusal::AbsurdValue);
  WireBytes nan_time;
  nan_time.varint(1, 6).fixed64(4, std::nan(""));
  EXPECT_FALSE(decode_referee_command(nan_time.str()).value);
  EXPECT_FALSE(
      decode_command_packet(encode_command_packet({TeamColor::Blue, {{0, std::nan(""), 0.0}}}))
          .value);
}

}  // namespace
}  // namespace vsss::live
