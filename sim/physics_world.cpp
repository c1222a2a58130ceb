// The only file that includes Box2D (2.4.1). Box2D's slop constants are compiled in for
// metre-sized objects, so the world is simulated in decimetres (a robot would otherwise rest
// 15 mm from a wall); every value crosses this file's interface in SI units.
#include "sim/physics_world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "sim/wheel_drive.h"

namespace vsss::sim {
namespace {

constexpr double kUnitsPerMetre = 10.0;  // Box2D length unit: the decimetre

float to_units(double metres) {
  return static_cast<float>(metres * kUnitsPerMetre);
}
b2Vec2 to_units(Vec2 metres) {
  return {to_units(metres.x), to_units(metres.y)};
}
double to_metres(float units) {
  return static_cast<double>(units) / kUnitsPerMetre;
}
Vec2 to_metres(b2Vec2 units) {
  return {to_metres(units.x), to_metres(units.y)};
}

// Fixture user data: which material a contact involves.
enum Material : std::uintptr_t { kWall = 1, kRobot = 2, kBall = 3, kWheel = 4 };
// Collision categories: everything is the default but the wheels and the ball that meets them.
constexpr std::uint16_t kWheelCategory = 0x0002, kBallCategory = 0x0004;

Material material_of(b2Fixture* fixture) {  // Box2D 2.4 has no const GetUserData
  return static_cast<Material>(fixture->GetUserData().pointer);
}

// Box2D mixes restitution as the maximum of the two fixtures, which cannot give a lively ball
// against walls and dead robots against walls at once: the pair decides instead.
class PairMaterials : public b2ContactListener {
 public:
  explicit PairMaterials(const PhysicsSettings& settings) : s_(settings) {}

  void BeginContact(b2Contact* contact) override {
    Material a = material_of(contact->GetFixtureA());
    Material b = material_of(contact->GetFixtureB());
    // A wheel is the robot, but for the ball's friction: rubber, not the body's plastic.
    const bool wheel = a == kWheel || b == kWheel;
    if (a == kWheel) a = kRobot;
    if (b == kWheel) b = kRobot;
    if (a > b) std::swap(a, b);
    double restitution = s_.robot_robot_restitution;
    double friction = s_.robot_robot_friction;
    if (a == kWall && b == kRobot) {
      restitution = s_.robot_wall_restitution;
      friction = s_.robot_wall_friction;
    } else if (a == kWall && b == kBall) {
      restitution = s_.ball_wall_restitution;
      friction = s_.ball_wall_friction;
    } else if (a == kRobot && b == kBall) {
      restitution = s_.ball_robot_restitution;
      friction = wheel ? s_.ball_wheel_friction : s_.ball_robot_friction;
    }
    contact->SetRestitution(static_cast<float>(restitution));
    contact->SetFriction(static_cast<float>(friction));
    contact->SetRestitutionThreshold(to_units(s_.restitution_threshold_mps));
  }

 private:
  const PhysicsSettings& s_;
};

// The inside of the walls with both goal pockets, wound clockwise: a chain's edges collide only
// on their right-hand side, so clockwise keeps everything inside (counter-clockwise lets bodies
// out). Metres.
std::vector<Vec2> wall_outline_clockwise(const FieldGeometry& f) {
  const double x = f.half_length_m(), y = f.half_width_m(), c = f.corner_triangle_m;
  const double g = f.goal_width_m / 2.0, d = f.goal_depth_m;
  // From the top-left triangle's end, clockwise: top wall, top-right triangle, right goal pocket,
  // bottom-right triangle, bottom wall, bottom-left triangle, left goal pocket, top-left triangle.
  const std::array<Vec2, 16> corners = {{{-x + c, y},
                                         {x - c, y},
                                         {x, y - c},
                                         {x, g},
                                         {x + d, g},
                                         {x + d, -g},
                                         {x, -g},
                                         {x, -y + c},
                                         {x - c, -y},
                                         {-x + c, -y},
                                         {-x, -y + c},
                                         {-x, -g},
                                         {-x - d, -g},
                                         {-x - d, g},
                                         {-x, g},
                                         {-x, y - c}}};
  // Without corner triangles two corners coincide; Box2D rejects repeated vertices.
  std::vector<Vec2> outline;
  for (const Vec2& p : corners) {
    if (outline.empty() || distance(outline.back(), p) > 1e-9) outline.push_back(p);
  }
  if (outline.size() > 1 && distance(outline.front(), outline.back()) <= 1e-9) outline.pop_back();
  return outline;
}

// Moves each vertex of a clockwise loop outwards so that the chain's skin (Box2D gives edges a
// polygon radius) starts on the real wall instead of 1 mm inside it.
std::vector<b2Vec2> offset_outwards(const std::vector<Vec2>& loop_m, double offset_units) {
  const std::size_t n = loop_m.size();
  std::vector<Vec2> outward(n);  // outward normal of the edge from vertex i to i + 1
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 dir = (loop_m[(i + 1) % n] - loop_m[i]).normalized();
    outward[i] = dir.perpendicular();  // left of a clockwise edge is outside
  }
  std::vector<b2Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 n1 = outward[(i + n - 1) % n], n2 = outward[i];
    // The vertex moves along the bisector, far enough that both edges move by `offset`.
    const Vec2 shift = (n1 + n2) * (offset_units / kUnitsPerMetre / (1.0 + n1.dot(n2)));
    out[i] = to_units(loop_m[i] + shift);
  }
  return out;
}

std::uint64_t fnv1a(std::uint64_t hash, float value) {
  const auto bits = std::bit_cast<std::uint32_t>(value);
  for (int byte = 0; byte < 4; ++byte) {
    hash ^= (bits >> (8 * byte)) & 0xffu;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace

struct PhysicsWorld::Impl {
  Impl(const FieldGeometry& f, const PhysicsSettings& s)
      : field(f), settings(s), world(b2Vec2(0.0f, 0.0f)), materials(settings), drive(s.robot) {}

  FieldGeometry field;
  PhysicsSettings settings;
  b2World world;
  PairMaterials materials;
  b2Body* walls = nullptr;
  std::vector<b2Body*> robots;  // blue 0..n-1, then yellow 0..n-1: the stepping and hash order
  std::vector<WheelCommand> commands;  // as last set
  // The commands on their way to the motors: command_delay_frames of them per robot, a ring
  // whose slot `delay_slot` holds the oldest.
  std::vector<WheelCommand> delay_line;
  std::size_t delay_slot = 0;
  std::vector<WheelCommand> due_commands;  // this frame's, kept to reuse the allocation
  b2Body* ball = nullptr;
  std::int64_t frames = 0;
  WheelDrive drive;
  std::vector<double> tipped_s;  // per robot, DriveState::tipped_s

  // The ball's hop after a wall bounce: when it lands (seconds from now, negative when it is on
  // the floor) and the wall's normal, pointing into the field.
  double ball_lands_in_s = -1.0;
  Vec2 ball_hop_normal;
  double ball_hop_in_mps = 0.0;  // the normal speed it hit the wall with

  std::size_t index(TeamColor team, int id) const {
    const int n = settings.robots_per_team;
    if (id < 0 || id >= n || (team != TeamColor::Blue && team != TeamColor::Yellow)) {
      throw std::out_of_range("PhysicsWorld: no robot " + std::to_string(id) + " of team " +
                              std::to_string(static_cast<int>(team)));
    }
    return static_cast<std::size_t>((team == TeamColor::Blue ? 0 : n) + id);
  }

  void build() {
    world.SetAllowSleeping(false);  // a sleeping robot would ignore a new command
    world.SetContinuousPhysics(true);
    world.SetWarmStarting(true);
    world.SetSubStepping(false);
    world.SetContactListener(&materials);

    {  // Walls: one static chain loop.
      b2BodyDef def;
      walls = world.CreateBody(&def);
      const std::vector<b2Vec2> loop =
          offset_outwards(wall_outline_clockwise(field), b2_polygonRadius);
      b2ChainShape chain;
      chain.CreateLoop(loop.data(), static_cast<int>(loop.size()));
      b2FixtureDef fix;
      fix.shape = &chain;
      fix.friction = static_cast<float>(settings.robot_wall_friction);
      fix.restitutionThreshold = to_units(settings.restitution_threshold_mps);
      fix.userData.pointer = kWall;
      walls->CreateFixture(&fix);
    }

    const RobotModel& r = settings.robot;
    const int n = settings.robots_per_team;
    for (int i = 0; i < 2 * n; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.allowSleep = false;
      b2Body* body = world.CreateBody(&def);
      b2PolygonShape box;
      // Box2D adds its polygon radius around the box: shrink by it so contacts happen at the
      // robot's real faces.
      const float half = to_units(r.size_m / 2.0) - b2_polygonRadius;
      box.SetAsBox(half, half);
      b2FixtureDef fix;
      fix.shape = &box;
      fix.density = 1.0f;  // replaced by the exact mass below
      fix.friction = static_cast<float>(settings.robot_robot_friction);
      fix.restitution = static_cast<float>(settings.robot_robot_restitution);
      fix.restitutionThreshold = to_units(settings.restitution_threshold_mps);
      fix.userData.pointer = kRobot;
      body->CreateFixture(&fix);
      if (r.wheels_stick_out_m > 0.0) {
        // The wheels' outer faces, past the body's sides: FIRASim's ball meets them first. They
        // touch the ball only: against walls and robots the body decides, within 5 mm, and
        // three fixtures a robot in every robot-robot pair would cost 40 % of the physics' time.
        const float wheel_half_length = to_units(r.wheel_radius_m) - b2_polygonRadius;
        const float wheel_half_width = to_units(r.wheels_stick_out_m / 2.0) - b2_polygonRadius;
        const float centre_y = to_units((r.size_m + r.wheels_stick_out_m) / 2.0);
        for (float side : {1.0f, -1.0f}) {
          b2PolygonShape wheel;
          wheel.SetAsBox(wheel_half_length, wheel_half_width, b2Vec2(0.0f, side * centre_y), 0.0f);
          fix.shape = &wheel;
          fix.userData.pointer = kWheel;
          fix.filter.categoryBits = kWheelCategory;
          fix.filter.maskBits = kBallCategory;
          body->CreateFixture(&fix);
        }
      }
      b2MassData mass;
      mass.mass = static_cast<float>(r.mass_kg);
      mass.center.SetZero();
      mass.I = static_cast<float>(drive.inertia_kgm2() * kUnitsPerMetre * kUnitsPerMetre);
      body->SetMassData(&mass);
      robots.push_back(body);
    }
    commands.assign(robots.size(), WheelCommand{});
    tipped_s.assign(robots.size(), 0.0);
    delay_line.assign(robots.size() * static_cast<std::size_t>(settings.command_delay_frames),
                      WheelCommand{});

    {  // The ball: a bullet, so neither a wall nor a robot lets it tunnel through.
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.bullet = true;
      def.allowSleep = false;
      ball = world.CreateBody(&def);
      b2CircleShape circle;
      circle.m_radius = to_units(settings.ball_radius_m);
      b2FixtureDef fix;
      fix.shape = &circle;
      fix.density = 1.0f;
      fix.friction = static_cast<float>(settings.ball_wall_friction);
      fix.restitution = static_cast<float>(settings.ball_wall_restitution);
      fix.restitutionThreshold = to_units(settings.restitution_threshold_mps);
      fix.userData.pointer = kBall;
      fix.filter.categoryBits = kBallCategory;
      ball->CreateFixture(&fix);
      b2MassData mass;
      mass.mass = static_cast<float>(settings.ball_mass_kg);
      mass.center.SetZero();
      const double radius_units = settings.ball_radius_m * kUnitsPerMetre;
      mass.I = static_cast<float>(settings.ball_spin_inertia_factor * settings.ball_mass_kg *
                                  radius_units * radius_units);
      ball->SetMassData(&mass);
    }
  }

  // The differential drive of one robot for one substep, applied as a velocity change.
  void drive_robot(std::size_t i, WheelCommand cmd, double dt_s) {
    b2Body* body = robots[i];
    const double angle = body->GetAngle();
    const double c = std::cos(angle), s = std::sin(angle);
    const Vec2 v = to_metres(body->GetLinearVelocity());
    const DriveState next = drive.step(
        {v.x * c + v.y * s, static_cast<double>(body->GetAngularVelocity()), tipped_s[i]}, cmd,
        dt_s);
    // The wheels' sideways grip takes out the lateral velocity, all of it unless it is more than
    // the grip can stop in a substep; an impulse at the centre does that exactly since both
    // wheels sit on the axle through it.
    const double lateral_mps = -v.x * s + v.y * c;
    const double lateral_left_mps =
        std::abs(lateral_mps) <= settings.robot.sideways_grip_mps2 * dt_s
            ? 0.0
            : lateral_mps - std::copysign(settings.robot.sideways_grip_mps2 * dt_s, lateral_mps);
    if (settings.robot.drive == DriveModel::kStiffnessAndLoss) {  // legacy, bit for bit
      body->SetLinearVelocity(to_units(Vec2{next.forward_mps * c, next.forward_mps * s}));
    } else {
      // Box2D moves the body along this velocity while it turns it by w dt: along the heading
      // halfway through the substep, the robot follows its arc instead of drifting outwards.
      const Vec2 ahead = Vec2::from_polar(1.0, angle + next.turn_radps * dt_s / 2.0);
      body->SetLinearVelocity(to_units(ahead * next.forward_mps + Vec2{-s, c} * lateral_left_mps));
    }
    body->SetAngularVelocity(static_cast<float>(next.turn_radps));
    tipped_s[i] = next.tipped_s;
  }

  // The command that drives robot `i` in this frame, `command_delay_frames` frames old; the one
  // just set takes its place in the line. Call once per robot per frame, then advance_delay().
  WheelCommand command_due(std::size_t i) {
    const auto d = static_cast<std::size_t>(settings.command_delay_frames);
    if (d == 0) return commands[i];
    WheelCommand& slot = delay_line[i * d + delay_slot];
    const WheelCommand due = slot;
    slot = commands[i];
    return due;
  }
  void advance_delay() {
    const auto d = static_cast<std::size_t>(settings.command_delay_frames);
    if (d > 0) delay_slot = (delay_slot + 1) % d;
  }

  // Rolling resistance as a constant deceleration, never reversing the ball; below the stop
  // speed it stops.
  void roll_ball(double dt_s) {
    const b2Vec2 v = ball->GetLinearVelocity();
    const double speed_mps = to_metres(v.Length());
    const double loss_mps = settings.ball_rolling_decel_mps2 * dt_s;
    const float keep = speed_mps <= loss_mps + settings.ball_stop_speed_mps
                           ? 0.0f
                           : static_cast<float>((speed_mps - loss_mps) / speed_mps);
    ball->SetLinearVelocity(keep * v);
    // Spin about the vertical axis is negligible on a real golf ball; in 2D it would only soak up
    // contact friction.
    ball->SetAngularVelocity(0.0f);
  }

  bool ball_lands_differently() const {
    return settings.ball_wall_rolling_restitution != settings.ball_wall_restitution ||
           settings.ball_wall_landing_tangential_keep != 1.0;
  }

  // After a Box2D step that began with the ball at `before` (units): a wall bounce starts a hop,
  // and a hop that is over lands (its rolling spin fights the rebound).
  void hop_ball(b2Vec2 before, double dt_s) {
    for (b2ContactEdge* edge = ball->GetContactList(); edge != nullptr; edge = edge->next) {
      b2Contact* contact = edge->contact;
      if (!contact->IsTouching() || edge->other != walls) continue;
      b2WorldManifold manifold;
      contact->GetWorldManifold(&manifold);
      // Box2D's normal points from fixture A to fixture B; into the field is away from the wall.
      const bool ball_is_a = material_of(contact->GetFixtureA()) == kBall;
      const b2Vec2 normal = ball_is_a ? -manifold.normal : manifold.normal;
      const Vec2 into_field{normal.x, normal.y};  // a unit vector: no unit conversion
      const double in_mps = -to_metres(before).dot(into_field);
      const double out_mps = to_metres(ball->GetLinearVelocity()).dot(into_field);
      if (in_mps <= settings.restitution_threshold_mps || out_mps <= 0.0) continue;
      if (ball_lands_in_s >= 0.0) land_ball();  // a second wall before landing (a corner)
      ball_hop_normal = into_field;
      ball_lands_in_s = settings.ball_wall_hop_s_per_mps *
                        std::max(0.0, in_mps - settings.ball_wall_hop_above_mps);
      ball_hop_in_mps = in_mps;
    }
    if (ball_lands_in_s < 0.0) return;
    ball_lands_in_s -= dt_s;
    if (ball_lands_in_s < 0.0) land_ball();
  }

  void land_ball() {
    ball_lands_in_s = -1.0;
    const Vec2 v = to_metres(ball->GetLinearVelocity());
    const double normal_mps = v.dot(ball_hop_normal);
    if (normal_mps <= 0.0) return;  // something else sent it back since
    const Vec2 along = v - ball_hop_normal * normal_mps;
    const double rolling_normal_mps =
        std::min(normal_mps, settings.ball_wall_rolling_restitution * ball_hop_in_mps);
    ball->SetLinearVelocity(to_units(along * settings.ball_wall_landing_tangential_keep +
                                     ball_hop_normal * rolling_normal_mps));
  }

  // Box2D's angle grows without bound, and a float angle of thousands of radians rounds each step
  // by about a milliradian: robots that spin a lot are brought back to (-pi, pi].
  void wrap_angles() {
    for (b2Body* body : robots) {
      const float a = body->GetAngle();
      if (std::abs(a) > std::numbers::pi_v<float>) {
        body->SetTransform(body->GetPosition(),
                           static_cast<float>(wrap_angle_rad(static_cast<double>(a))));
      }
    }
  }

  BodyState state_of(const b2Body* body) const {
    BodyState st;
    st.pose.position_m = to_metres(body->GetPosition());
    st.pose.heading_rad = wrap_angle_rad(static_cast<double>(body->GetAngle()));
    st.velocity_mps = to_metres(body->GetLinearVelocity());
    st.angular_velocity_radps = body->GetAngularVelocity();
    return st;
  }

  void teleport(b2Body* body, Vec2 position_m, double angle_rad, Vec2 velocity_mps) {
    body->SetTransform(to_units(position_m), static_cast<float>(wrap_angle_rad(angle_rad)));
    body->SetLinearVelocity(to_units(velocity_mps));
    body->SetAngularVelocity(0.0f);
  }
};

PhysicsWorld::PhysicsWorld(const FieldGeometry& field, const PhysicsSettings& settings)
    : impl_(std::make_unique<Impl>(field, settings)) {
  if (settings.substeps < 1 || settings.robots_per_team < 0 || !(settings.frame_dt_s > 0.0) ||
      settings.command_delay_frames < 0) {
    throw std::invalid_argument(
        "PhysicsSettings: substeps >= 1, robots_per_team >= 0, dt > 0, command delay >= 0");
  }
  impl_->build();
  set_kickoff_positions(true);
}

PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

void PhysicsWorld::place_robot(TeamColor team, int id, Pose pose) {
  const std::size_t i = impl_->index(team, id);
  impl_->teleport(impl_->robots[i], pose.position_m, pose.heading_rad, {});
  impl_->tipped_s[i] = 0.0;  // placed on its wheels
}

void PhysicsWorld::place_ball(Vec2 position_m, Vec2 velocity_mps) {
  impl_->teleport(impl_->ball, position_m, 0.0, velocity_mps);
  impl_->ball_lands_in_s = -1.0;  // placed rolling
}

void PhysicsWorld::set_command(TeamColor team, int id, WheelCommand cmd) {
  if (!std::isfinite(cmd.left_radps)) cmd.left_radps = 0.0;
  if (!std::isfinite(cmd.right_radps)) cmd.right_radps = 0.0;
  impl_->commands[impl_->index(team, id)] = cmd;
}

WheelCommand PhysicsWorld::command(TeamColor team, int id) const {
  return impl_->commands[impl_->index(team, id)];
}

void PhysicsWorld::step() {
  Impl& w = *impl_;
  const double dt_s = w.settings.substep_dt_s();
  std::vector<WheelCommand>& due = w.due_commands;
  due.resize(w.robots.size());
  for (std::size_t i = 0; i < w.robots.size(); ++i) due[i] = w.command_due(i);
  w.advance_delay();
  const bool hops = w.ball_lands_differently();
  for (int sub = 0; sub < w.settings.substeps; ++sub) {
    for (std::size_t i = 0; i < w.robots.size(); ++i) w.drive_robot(i, due[i], dt_s);
    w.roll_ball(dt_s);
    const b2Vec2 ball_before = w.ball->GetLinearVelocity();
    w.world.Step(static_cast<float>(dt_s), w.settings.velocity_iterations,
                 w.settings.position_iterations);
    if (hops) w.hop_ball(ball_before, dt_s);
  }
  w.wrap_angles();
  ++w.frames;
}

BodyState PhysicsWorld::robot(TeamColor team, int id) const {
  return impl_->state_of(impl_->robots[impl_->index(team, id)]);
}

BodyState PhysicsWorld::ball() const {
  return impl_->state_of(impl_->ball);
}

Frame PhysicsWorld::observe(std::int64_t frame_number, double time_s) const {
  Frame frame;
  frame.number = frame_number;
  frame.time_s = time_s;
  const BodyState b = ball();
  frame.ball.seen = true;
  frame.ball.position_m = b.pose.position_m;
  frame.ball.has_velocity = true;
  frame.ball.velocity_mps = b.velocity_mps;
  for (TeamColor team : {TeamColor::Blue, TeamColor::Yellow}) {
    auto& list = frame.team(team);
    for (int id = 0; id < impl_->settings.robots_per_team; ++id) {
      const BodyState r = robot(team, id);
      RobotObservation obs;
      obs.id = id;
      obs.seen = true;
      obs.pose = r.pose;
      obs.has_velocity = true;
      obs.velocity_mps = r.velocity_mps;
      obs.angular_velocity_radps = r.angular_velocity_radps;
      list.push_back(obs);
    }
  }
  return frame;
}

std::uint64_t PhysicsWorld::state_hash() const {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  auto add = [&hash](const b2Body* body) {
    const b2Vec2 p = body->GetPosition(), v = body->GetLinearVelocity();
    for (float value : {p.x, p.y, body->GetAngle(), v.x, v.y, body->GetAngularVelocity()}) {
      hash = fnv1a(hash, value);
    }
  };
  for (const b2Body* body : impl_->robots) add(body);
  add(impl_->ball);
  return hash;
}

int PhysicsWorld::ball_in_goal() const {
  const Vec2 p = to_metres(impl_->ball->GetPosition());
  const FieldGeometry& f = impl_->field;
  const double line_x = f.half_length_m() + impl_->settings.ball_radius_m;
  if (std::abs(p.y) >= f.goal_width_m / 2.0) return 0;
  if (p.x > line_x) return 1;
  if (p.x < -line_x) return -1;
  return 0;
}

void PhysicsWorld::set_kickoff_positions(bool blue_on_left) {
  // FIRASim's three slots along y = 0; any further robot (the 5 vs 5 field) stands beside the
  // middle one, alternately above and below it.
  constexpr std::array<double, 3> kSlotsX = {0.25, 0.50, 0.70};
  for (TeamColor team : {TeamColor::Blue, TeamColor::Yellow}) {
    const bool left = (team == TeamColor::Blue) == blue_on_left;
    const double side = left ? -1.0 : 1.0;
    for (int id = 0; id < impl_->settings.robots_per_team; ++id) {
      Vec2 p{kSlotsX[1], 0.0};
      if (id < 3) {
        p.x = kSlotsX[static_cast<std::size_t>(id)];
      } else {
        const int k = id - 2;  // 1, 2, 3, ...
        p.y = (k % 2 == 1 ? 1.0 : -1.0) * 0.25 * ((k + 1) / 2);
      }
      place_robot(team, id, Pose{{side * p.x, p.y}, left ? 0.0 : std::numbers::pi});
    }
  }
  place_ball({0.0, 0.0});
}

const FieldGeometry& PhysicsWorld::field() const {
  return impl_->field;
}
const PhysicsSettings& PhysicsWorld::settings() const {
  return impl_->settings;
}
std::int64_t PhysicsWorld::frames_stepped() const {
  return impl_->frames;
}

}  // namespace vsss::sim
