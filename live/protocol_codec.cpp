// The one translation unit that includes the generated protobuf headers (docs/architecture.md: a
// heavy dependency in one .cpp of its module).
#include "live/protocol_codec.h"

#include <fmt/core.h>
#include <google/protobuf/unknown_field_set.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "packet.pb.h"
#include "vssref_command.pb.h"
#include "vssref_placement.pb.h"

namespace vsss::live {

namespace {

namespace pb = google::protobuf;

template <typename T>
Decoded<T> refuse(Refusal r, std::string detail) {
  Decoded<T> d;
  d.refusal = r;
  d.detail = std::move(detail);
  return d;
}

// A field of a known number among the unknown fields means the sender wrote it with another
// wire type: these bytes are another message that happens to parse. Unknown numbers are
// tolerated, so that a newer sender adding fields still gets through.
std::optional<int> mistyped_field(const pb::Message& m, int highest_known) {
  const pb::UnknownFieldSet& unknown = m.GetReflection()->GetUnknownFields(m);
  for (int i = 0; i < unknown.field_count(); ++i)
    if (unknown.field(i).number() >= 1 && unknown.field(i).number() <= highest_known)
      return unknown.field(i).number();
  return std::nullopt;
}

// The number of a field whose varint is wider than its declared type (a robot_id of 2^32 + 1),
// searched through `bytes` as a `d` message and every message field inside it. Protobuf would
// silently keep the low 32 bits (an id of 1); such a datagram is garbage, not a robot.
std::optional<std::string> overwide_field(std::string_view bytes, const pb::Descriptor& d,
                                          int depth = 0) {
  pb::UnknownFieldSet raw;
  if (depth > 8 || !raw.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())))
    return std::nullopt;  // the typed parse judges what does not parse
  for (int i = 0; i < raw.field_count(); ++i) {
    const pb::UnknownField& f = raw.field(i);
    const pb::FieldDescriptor* fd = d.FindFieldByNumber(f.number());
    if (!fd) continue;
    if (f.type() == pb::UnknownField::TYPE_VARINT) {
      const std::uint64_t v = f.varint();
      const auto as_signed = static_cast<std::int64_t>(v);
      const bool fits = fd->type() == pb::FieldDescriptor::TYPE_UINT32 ? v <= UINT32_MAX
                        : fd->type() == pb::FieldDescriptor::TYPE_INT32 ||
                                fd->type() == pb::FieldDescriptor::TYPE_ENUM
                            ? as_signed >= INT32_MIN && as_signed <= INT32_MAX
                            : true;
      if (!fits) return fmt::format("{} = {}", fd->name(), v);
    } else if (f.type() == pb::UnknownField::TYPE_LENGTH_DELIMITED &&
               fd->type() == pb::FieldDescriptor::TYPE_MESSAGE) {
      if (auto n = overwide_field(f.length_delimited(), *fd->message_type(), depth + 1))
        return fd->name() + "." + *n;
    }
  }
  return std::nullopt;
}

// Parses `bytes` into `m`; an empty datagram is refused (it would parse as an all-default
// message).
template <typename T, typename M>
std::optional<Decoded<T>> parse(std::string_view bytes, M& m, int highest_known) {
  if (bytes.empty()) return refuse<T>(Refusal::NotProtobuf, "empty datagram");
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
      !m.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())))
    return refuse<T>(Refusal::NotProtobuf, fmt::format("{} bytes that do not parse as {}",
                                                       bytes.size(), m.GetTypeName()));
  if (auto n = mistyped_field(m, highest_known))
    return refuse<T>(Refusal::WrongMessage,
                     fmt::format("not a {}: field {} has another wire type", m.GetTypeName(), *n));
  // Unknown fields alone also parse as the all-default message: refused as the empty datagram
  // is (found by fuzz/referee_packet_fuzzer, docs/fuzzing.md). Senders never write a proto3
  // field at its default, so a real message sets at least one known field.
  std::vector<const pb::FieldDescriptor*> known;
  m.GetReflection()->ListFields(m, &known);
  if (known.empty())
    return refuse<T>(Refusal::WrongMessage,
                     fmt::format("not a {}: no field it knows is set", m.GetTypeName()));
  if (auto n = overwide_field(bytes, *m.GetDescriptor()))
    return refuse<T>(Refusal::AbsurdValue,
                     fmt::format("{}: {} is wider than its field", m.GetTypeName(), *n));
  return std::nullopt;
}

int robot_id(std::uint32_t wire) {
  // Absurd ids become -1, which packet_sanity refuses; no overflow on the way.
  return wire > 1'000'000u ? -1 : static_cast<int>(wire);
}

RobotObservation from_pb(const fira_message::Robot& r) {
  RobotObservation o;
  o.id = robot_id(r.robot_id());
  o.seen = true;
  o.pose = {{r.x(), r.y()}, r.orientation()};
  o.has_velocity = true;
  o.velocity_mps = {r.vx(), r.vy()};
  o.angular_velocity_radps = r.vorientation();
  return o;
}

void to_pb(const RobotObservation& o, fira_message::Robot* r) {
  r->set_robot_id(static_cast<std::uint32_t>(o.id));
  r->set_x(o.pose.position_m.x);
  r->set_y(o.pose.position_m.y);
  r->set_orientation(o.pose.heading_rad);
  r->set_vx(o.velocity_mps.x);
  r->set_vy(o.velocity_mps.y);
  r->set_vorientation(o.angular_velocity_radps);
}

VSSRef::Color to_pb(TeamColor c) {
  return c == TeamColor::Yellow ? VSSRef::YELLOW
                                : (c == TeamColor::Blue ? VSSRef::BLUE : VSSRef::NONE);
}

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

const char* to_string(Refusal r) {
  switch (r) {
    case Refusal::NotProtobuf: return "not_protobuf";
    case Refusal::WrongMessage: return "wrong_message";
    case Refusal::AbsurdValue: return "absurd_value";
  }
  return "?";
}

Decoded<VisionPacket> decode_environment(std::string_view bytes, const FieldGeometry& field) {
  fira_message::sim_to_ref::Environment env;
  if (auto refused = parse<VisionPacket>(bytes, env, 5)) return *refused;
  if (!env.has_frame())
    return refuse<VisionPacket>(Refusal::WrongMessage, "Environment without a frame");
  const fira_message::Frame& f = env.frame();
  if (auto n = mistyped_field(f, 3))
    return refuse<VisionPacket>(Refusal::WrongMessage,
                                fmt::format("not a Frame: field {} has another wire type", *n));
  VisionPacket p;
  p.step_ms = env.step();
  // A camera that lost the ball (a robot over it) sends the frame without one.
  if (f.has_ball()) {
    p.frame.ball.seen = true;
    p.frame.ball.position_m = {f.ball().x(), f.ball().y()};
    p.frame.ball.has_velocity = true;
    p.frame.ball.velocity_mps = {f.ball().vx(), f.ball().vy()};
  }
  for (const auto& r : f.robots_yellow()) p.frame.yellow.push_back(from_pb(r));
  for (const auto& r : f.robots_blue()) p.frame.blue.push_back(from_pb(r));
  if (env.has_field()) {
    const fira_message::Field& g = env.field();
    p.field = FiraField{g.width(),         g.length(),        g.goal_width(),    g.goal_depth(),
                        g.center_radius(), g.penalty_width(), g.penalty_depth(), g.penalty_point()};
  }
  p.goals_blue = env.goals_blue();
  p.goals_yellow = env.goals_yellow();
  if (auto why = absurd_vision(p)) return refuse<VisionPacket>(Refusal::AbsurdValue, *why);
  Decoded<VisionPacket> d;
  d.dropped = drop_absurd_detections(p, field);
  d.value = std::move(p);
  return d;
}

std::string encode_environment(const VisionPacket& p) {
  fira_message::sim_to_ref::Environment env;
  env.set_step(p.step_ms);
  fira_message::Frame* f = env.mutable_frame();
  if (p.frame.ball.seen) {
    fira_message::Ball* b = f->mutable_ball();
    b->set_x(p.frame.ball.position_m.x);
    b->set_y(p.frame.ball.position_m.y);
    b->set_vx(p.frame.ball.velocity_mps.x);
    b->set_vy(p.frame.ball.velocity_mps.y);
  }
  // FIRASim lists the robots it has; an unseen robot is simply absent.
  for (const RobotObservation& r : p.frame.yellow)
    if (r.seen) to_pb(r, f->add_robots_yellow());
  for (const RobotObservation& r : p.frame.blue)
    if (r.seen) to_pb(r, f->add_robots_blue());
  if (p.field) {
    fira_message::Field* g = env.mutable_field();
    g->set_width(p.field->width_m);
    g->set_length(p.field->length_m);
    g->set_goal_width(p.field->goal_width_m);
    g->set_goal_depth(p.field->goal_depth_m);
    g->set_center_radius(p.field->center_radius_m);
    g->set_penalty_width(p.field->penalty_width_m);
    g->set_penalty_depth(p.field->penalty_depth_m);
    g->set_penalty_point(p.field->penalty_point_m);
  }
  env.set_goals_blue(p.goals_blue);
  env.set_goals_yellow(p.goals_yellow);
  return env.SerializeAsString();
}

std::string encode_command_packet(const CommandPacket& p) {
  fira_message::sim_to_ref::Packet packet;
  auto* commands = packet.mutable_cmd();
  for (const RobotWheels& w : p.robots) {
    auto* c = commands->add_robot_commands();
    c->set_id(static_cast<std::uint32_t>(w.id));
    c->set_yellowteam(p.team == TeamColor::Yellow);
    c->set_wheel_left(w.left_radps);
    c->set_wheel_right(w.right_radps);
  }
  return packet.SerializeAsString();
}

Decoded<CommandPacket> decode_command_packet(std::string_view bytes) {
  fira_message::sim_to_ref::Packet packet;
  if (auto refused = parse<CommandPacket>(bytes, packet, 2)) return *refused;
  if (!packet.has_cmd()) return refuse<CommandPacket>(Refusal::WrongMessage, "Packet without cmd");
  CommandPacket p;
  for (int i = 0; i < packet.cmd().robot_commands_size(); ++i) {
    const auto& c = packet.cmd().robot_commands(i);
    const TeamColor team = c.yellowteam() ? TeamColor::Yellow : TeamColor::Blue;
    if (i == 0) p.team = team;
    if (team != p.team)
      return refuse<CommandPacket>(Refusal::AbsurdValue, "commands for both teams");
    if (!std::isfinite(c.wheel_left()) || !std::isfinite(c.wheel_right()))
      return refuse<CommandPacket>(Refusal::AbsurdValue, "wheel speed not finite");
    p.robots.push_back({robot_id(c.id()), c.wheel_left(), c.wheel_right()});
  }
  Decoded<CommandPacket> d;
  d.value = std::move(p);
  return d;
}

Decoded<RefereeCommand> decode_referee_command(std::string_view bytes) {
  VSSRef::ref_to_team::VSSRef_Command m;
  if (auto refused = parse<RefereeCommand>(bytes, m, 5)) return *refused;
  RefereeCommand c;
  // The core's enums have the wire's numeric values (core/referee/referee_command.h).
  c.foul = static_cast<Foul>(m.foul());
  c.team = static_cast<TeamColor>(m.teamcolor());
  c.quadrant = static_cast<Quadrant>(m.foulquadrant());
  c.timestamp_s = m.timestamp();
  c.half = static_cast<Half>(m.gamehalf());
  if (auto why = absurd_referee(c)) return refuse<RefereeCommand>(Refusal::AbsurdValue, *why);
  Decoded<RefereeCommand> d;
  d.value = c;
  return d;
}

std::string encode_referee_command(const RefereeCommand& c) {
  VSSRef::ref_to_team::VSSRef_Command m;
  m.set_foul(static_cast<VSSRef::Foul>(c.foul));
  m.set_teamcolor(to_pb(c.team));
  m.set_foulquadrant(static_cast<VSSRef::Quadrant>(c.quadrant));
  m.set_timestamp(c.timestamp_s);
  m.set_gamehalf(static_cast<VSSRef::Half>(c.half));
  return m.SerializeAsString();
}

std::string encode_placement(const PlacementPacket& p) {
  VSSRef::team_to_ref::VSSRef_Placement m;
  VSSRef::Frame* world = m.mutable_world();
  world->set_teamcolor(to_pb(p.team));
  for (const PlacedRobot& r : p.robots) {
    VSSRef::Robot* robot = world->add_robots();
    robot->set_robot_id(static_cast<std::uint32_t>(r.id));
    robot->set_x(r.pose.position_m.x);
    robot->set_y(r.pose.position_m.y);
    robot->set_orientation(r.pose.heading_rad * kDegPerRad);
  }
  return m.SerializeAsString();
}

Decoded<PlacementPacket> decode_placement(std::string_view bytes) {
  VSSRef::team_to_ref::VSSRef_Placement m;
  if (auto refused = parse<PlacementPacket>(bytes, m, 1)) return *refused;
  if (!m.has_world())
    return refuse<PlacementPacket>(Refusal::WrongMessage, "Placement without world");
  PlacementPacket p;
  const int color = m.world().teamcolor();
  if (color < 0 || color > 1) return refuse<PlacementPacket>(Refusal::AbsurdValue, "team colour");
  p.team = static_cast<TeamColor>(color);
  for (const VSSRef::Robot& r : m.world().robots()) {
    if (!std::isfinite(r.x()) || !std::isfinite(r.y()) || !std::isfinite(r.orientation()))
      return refuse<PlacementPacket>(Refusal::AbsurdValue, "placement not finite");
    p.robots.push_back({robot_id(r.robot_id()), {{r.x(), r.y()}, r.orientation() / kDegPerRad}});
  }
  Decoded<PlacementPacket> d;
  d.value = std::move(p);
  return d;
}

}  // namespace vsss::live
