#include "sim/simulator.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

#include <box2d/b2_world.h>

#include "common/geometry.h"
#include "sim/dribbler.h"
#include "sim/field_bodies.h"
#include "sim/kicker.h"
#include "sim/robot_body.h"
#include "sim/units.h"

namespace susano::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Body angles grow without bound while robots turn; beyond this [rad] we wrap them back, so that
// float precision of the heading never degrades.
constexpr double kAngleWrapLimit = 64.0 * kPi;
// Largest speed [m/s] a teleport may give: far above anything an SSL robot or kick produces, far
// below Box2D's translation limit (40 m/s at our scale and 5 ms).
constexpr double kMaxTeleportSpeed = 20.0;
// Largest angular speed [rad/s] a teleport may give.
constexpr double kMaxTeleportAngularSpeed = 100.0;
// Chip angles must stay below vertical [degree].
constexpr double kMaxKickAngle = 89.0;
// How far from the ball teleport_safely puts robots (gap) [m].
constexpr double kSafeTeleportGap = 0.01;
// Where absent robots wait: far outside any field, disabled [m].
constexpr double kParkingDistance = 100.0;
// A robot carries its ball-facing hull while the ball's centre is closer than this [m], and
// drops it beyond the second distance. Ball and robot close in at most about 10 m/s, 5 cm per
// step, and Box2D finds the new fixture's contacts one step later: at 0.3 m between centres the
// hull is there at least two steps before the surfaces (0.11 m apart at contact) can touch.
constexpr double kHullAttachDistance = 0.3;
constexpr double kHullDetachDistance = 0.4;
// Distance standing for "no ball anywhere near" [m].
constexpr double kNoBall = 1e9;

std::string team_robot(RobotId id) {
  return std::string(to_string(id.team)) + " " + std::to_string(id.id);
}

SimError nonfinite(const std::string& field, double value) {
  return {"SUSANO_NONFINITE_VALUE",
          field + " must be a finite number, got " + std::to_string(value)};
}

using NamedValue = std::pair<const char*, double>;

// The first non-finite value among `values`, with its field's name.
std::optional<NamedValue> first_nonfinite(std::initializer_list<NamedValue> values) {
  for (const NamedValue& v : values) {
    if (!std::isfinite(v.second)) return v;
  }
  return std::nullopt;
}

// First non-finite value among `values`, as an error naming its field after `prefix`.
SimResult check_finite(std::initializer_list<NamedValue> values, const std::string& prefix) {
  if (auto bad = first_nonfinite(values)) return nonfinite(prefix + bad->first, bad->second);
  return std::nullopt;
}

void hash_bytes(std::uint64_t& hash, const void* data, std::size_t size) {
  constexpr std::uint64_t kFnvPrime = 1099511628211ull;
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= kFnvPrime;
  }
}

template <typename T>
void hash_value(std::uint64_t& hash, T value) {
  hash_bytes(hash, &value, sizeof(value));
}

}  // namespace

Simulator::Simulator(const SimConfig& config) : config_(config) {
  if (auto problem = config_.validate()) throw std::invalid_argument("SimConfig: " + *problem);
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetAllowSleeping(false);
  create_field_bodies(*world_, config_.geometry);
  ball_ = std::make_unique<Ball>(*world_, config_);

  robots_.reserve(2 * kSlotsPerTeam);
  for (TeamColor team : kTeamColors) {
    for (std::uint32_t id = 0; id < kSlotsPerTeam; ++id) {
      const RobotId robot_id{team, id};
      const b2Vec2 parking(to_b2(kParkingDistance + slot(robot_id)), to_b2(kParkingDistance));
      b2Body* body = create_robot_body(*world_, config_.specs(team), slot(robot_id), parking, 0.0f);
      robots_.emplace_back(robot_id, config_.specs(team), config_.drive, body, slot(robot_id));
      robots_.back().set_present(false);
    }
  }
  router_ = std::make_unique<ContactRouter>(config_.contacts, *ball_, robots_,
                                            config_.geometry.goal_height);
  world_->SetContactListener(router_.get());

  robot_states_.reserve(robots_.size());
  events_.reserve(256);
  was_touching_.assign(robots_.size(), false);
  update_ball_relations();
  refresh_states();
}

Simulator::~Simulator() {
  if (world_) world_->SetContactListener(nullptr);
}

void Simulator::step() {
  const double dt = config_.dt;
  for (Robot& robot : robots_) robot.apply_drive(time_, dt);
  fire_kickers(robots_, *ball_, time_, config_.kicker, events_);
  apply_dribblers(robots_, *ball_, config_.dribbler,
                  DribbleStep{config_.ball_mass, config_.ball_radius, dt});
  ball_->before_step(dt);
  world_->Step(static_cast<float>(dt), config_.velocity_iterations, config_.position_iterations);
  time_ += dt;
  ++steps_;
  ball_->after_step();
  update_ball_relations();
  record_touches_and_contacts();
  record_robot_collisions();
  refresh_states();
}

void Simulator::update_ball_relations() {
  const Vec2 ball = ball_->position();
  const double z = ball_->z();
  const double rb = config_.ball_radius;
  for (Robot& robot : robots_) {
    BallRelation& rel = robot.ball_relation();
    if (!robot.present()) {
      rel = BallRelation{};
      robot.update_ball_hull(kNoBall, kHullAttachDistance, kHullDetachDistance);
      continue;
    }
    const RobotSpecs& specs = robot.specs();
    const double theta = robot.orientation();
    const double c = std::cos(theta), s = std::sin(theta);
    const Vec2 d = ball - robot.position();
    rel.local = {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
    robot.update_ball_hull(rel.local.norm(), kHullAttachDistance, kHullDetachDistance);
    const double front = specs.center_to_dribbler;
    const double half_width = specs.dribbler_width() / 2.0;
    const double abs_y = std::abs(rel.local.y());
    // Distance from the ball centre to the hull: the flat front, its corners, or the arc.
    double hull_distance;
    bool facing_front = false;
    if (rel.local.x() > 0.0 && abs_y * front < rel.local.x() * half_width) {
      // Within the angle of the front: the flat face or one of its corners.
      if (rel.local.x() >= front && abs_y <= half_width) {
        hull_distance = rel.local.x() - front;
        facing_front = true;
      } else {
        hull_distance = (rel.local - Vec2(front, std::copysign(half_width, rel.local.y()))).norm();
      }
    } else {
      hull_distance = rel.local.norm() - specs.radius;
    }
    rel.gap = hull_distance - rb;
    const bool low = z <= specs.height;
    const bool on_ground = z <= 2.0 * rb;
    rel.touching = low && rel.gap <= config_.kicker.contact_tolerance;
    rel.front_contact = facing_front && on_ground && rel.gap <= config_.kicker.contact_tolerance;
    rel.in_dribbler = facing_front && on_ground && rel.gap <= config_.dribbler.capture_gap;
  }
}

void Simulator::record_touches_and_contacts() {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const Robot& robot = robots_[i];
    const bool touching = robot.present() && robot.ball_relation().touching;
    if (touching && !was_touching_[i]) {
      SimEvent event;
      event.type = SimEventType::kTouch;
      event.time = time_;
      event.robot = robot.id();
      event.position = ball_->position();
      events_.push_back(event);
    }
    was_touching_[i] = touching;
  }
}

void Simulator::record_robot_collisions() {
  for (const RobotContactBegin& contact : router_->robot_contacts()) {
    SimEvent event;
    event.type = SimEventType::kRobotCollision;
    event.time = time_;
    event.robot = robots_[contact.robot_a].id();
    event.other = robots_[contact.robot_b].id();
    event.position = contact.point;
    event.robot_speed = contact.speed_a;
    event.other_speed = contact.speed_b;
    event.speed = contact.speed_a + contact.speed_b;
    events_.push_back(event);
  }
  router_->clear_robot_contacts();
}

void Simulator::refresh_states() {
  robot_states_.clear();
  for (Robot& robot : robots_) {
    if (!robot.present()) continue;
    b2Body* body = robot.body();
    double angle = body->GetAngle();
    if (std::abs(angle) > kAngleWrapLimit) {
      angle = std::remainder(angle, 2.0 * kPi);
      body->SetTransform(body->GetPosition(), static_cast<float>(angle));
    }
    RobotState state;
    state.id = robot.id();
    state.position = robot.position();
    state.orientation = std::remainder(angle, 2.0 * kPi);
    state.velocity = robot.velocity();
    state.angular_velocity = robot.angular_velocity();
    state.dribbler_ball_contact = robot.ball_relation().front_contact;
    state.touching_ball = robot.ball_relation().touching;
    robot_states_.push_back(state);
  }
}

std::optional<RobotState> Simulator::robot(RobotId id) const {
  for (const RobotState& state : robot_states_) {
    if (state.id == id) return state;
  }
  return std::nullopt;
}

SimResult Simulator::command(TeamColor team, const RobotCommand& command) {
  // Messages are built only when there is an error: commands arrive many times a second.
  const auto error = [&](const char* code, const std::string& what) {
    return SimError{code, "command for " + std::string(to_string(team)) + " robot " +
                              std::to_string(command.id) + ": " + what};
  };
  const auto nonfinite_error = [&](const NamedValue& bad) {
    return error(
        "SUSANO_NONFINITE_VALUE",
        std::string(bad.first) + " must be a finite number, got " + std::to_string(bad.second));
  };
  if (command.id > kMaxRobotId) {
    return error("SUSANO_BAD_ROBOT_ID", "id must be at most " + std::to_string(kMaxRobotId));
  }
  const std::optional<NamedValue> bad_move = std::visit(
      [](const auto& move) -> std::optional<NamedValue> {
        using T = std::decay_t<decltype(move)>;
        if constexpr (std::is_same_v<T, LocalVelocity>) {
          return first_nonfinite({{"local_velocity.forward", move.forward},
                                  {"local_velocity.left", move.left},
                                  {"local_velocity.angular", move.angular}});
        } else if constexpr (std::is_same_v<T, GlobalVelocity>) {
          return first_nonfinite({{"global_velocity.x", move.x},
                                  {"global_velocity.y", move.y},
                                  {"global_velocity.angular", move.angular}});
        } else if constexpr (std::is_same_v<T, WheelVelocity>) {
          return first_nonfinite({{"wheel_velocity.front_right", move.front_right},
                                  {"wheel_velocity.back_right", move.back_right},
                                  {"wheel_velocity.back_left", move.back_left},
                                  {"wheel_velocity.front_left", move.front_left}});
        } else {
          return std::nullopt;
        }
      },
      command.move);
  if (bad_move) return nonfinite_error(*bad_move);
  if (auto bad = first_nonfinite({{"kick_speed", command.kick_speed},
                                  {"kick_angle", command.kick_angle},
                                  {"dribbler_speed", command.dribbler_speed}})) {
    return nonfinite_error(*bad);
  }
  if (command.kick_speed < 0.0) return error("SUSANO_BAD_KICK", "kick_speed must not be negative");
  if (command.kick_angle < 0.0 || command.kick_angle > kMaxKickAngle) {
    return error("SUSANO_BAD_KICK",
                 "kick_angle must be between 0 and " + std::to_string(kMaxKickAngle) + " degrees");
  }
  if (command.dribbler_speed < 0.0) {
    return error("SUSANO_BAD_DRIBBLER", "dribbler_speed must not be negative");
  }
  Robot& robot = robots_[slot({team, command.id})];
  if (!robot.present()) return error("SUSANO_ROBOT_ABSENT", "the robot is not on the field");
  robot.set_command(command, time_);
  return std::nullopt;
}

SimResult Simulator::teleport_ball(const BallTeleport& t) {
  const std::string prefix = "teleport ball: ";
  for (const auto& [name, value] :
       {std::pair{"x", t.x}, std::pair{"y", t.y}, std::pair{"z", t.z}, std::pair{"vx", t.vx},
        std::pair{"vy", t.vy}, std::pair{"vz", t.vz}}) {
    if (value && !std::isfinite(*value)) return nonfinite(prefix + name, *value);
  }
  const BallState current = ball_->state();
  const Vec2 position(t.x.value_or(current.position.x()), t.y.value_or(current.position.y()));
  const Vec2 velocity(t.vx.value_or(current.velocity.x()), t.vy.value_or(current.velocity.y()));
  const double z = t.z.value_or(current.z);
  const double vz = t.vz.value_or(current.vz);
  const FieldGeometry& g = config_.geometry;
  if (std::abs(position.x()) > g.carpet_half_length() ||
      std::abs(position.y()) > g.carpet_half_width()) {
    return SimError{"SUSANO_OUTSIDE_FIELD", prefix + "position (" + std::to_string(position.x()) +
                                                ", " + std::to_string(position.y()) +
                                                ") is outside the field walls"};
  }
  if (z < 0.0) return SimError{"SUSANO_BAD_HEIGHT", prefix + "z must not be negative"};
  if (std::hypot(velocity.norm(), vz) > kMaxTeleportSpeed) {
    return SimError{"SUSANO_TOO_FAST",
                    prefix + "speed must be at most " + std::to_string(kMaxTeleportSpeed) + " m/s"};
  }
  ball_->teleport(position, z, velocity, vz, t.roll);
  if (t.teleport_safely) {
    const double rb = config_.ball_radius;
    for (Robot& robot : robots_) {
      if (!robot.present()) continue;
      const Vec2 away = robot.position() - position;
      const double needed = robot.specs().radius + rb + kSafeTeleportGap;
      const double distance = away.norm();
      if (distance >= needed) continue;
      const Vec2 direction = distance > 0.0 ? Vec2(away / distance) : Vec2(1.0, 0.0);
      robot.body()->SetTransform(to_b2(Vec2(position + needed * direction)),
                                 robot.body()->GetAngle());
    }
  }
  update_ball_relations();
  std::fill(was_touching_.begin(), was_touching_.end(), false);
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    was_touching_[i] = robots_[i].present() && robots_[i].ball_relation().touching;
  }
  refresh_states();
  return std::nullopt;
}

SimResult Simulator::teleport_robot(const RobotTeleport& t) {
  const std::string prefix = "teleport robot " + team_robot(t.id) + ": ";
  if (t.id.id > kMaxRobotId) {
    return SimError{"SUSANO_BAD_ROBOT_ID",
                    prefix + "id must be at most " + std::to_string(kMaxRobotId)};
  }
  for (const auto& [name, value] :
       {std::pair{"x", t.x}, std::pair{"y", t.y}, std::pair{"orientation", t.orientation}}) {
    if (value && !std::isfinite(*value)) return nonfinite(prefix + name, *value);
  }
  if (auto bad =
          check_finite({{"v_x", t.v_x}, {"v_y", t.v_y}, {"v_angular", t.v_angular}}, prefix)) {
    return bad;
  }
  Robot& robot = robots_[slot(t.id)];
  const bool present = t.present.value_or(robot.present());
  if (!present) {
    robot.set_present(false);
    robot.body()->SetTransform(
        b2Vec2(to_b2(kParkingDistance + slot(t.id)), to_b2(kParkingDistance)), 0.0f);
    refresh_states();
    return std::nullopt;
  }
  const Vec2 old_position = robot.present() ? robot.position() : Vec2::Zero();
  const Vec2 position(t.x.value_or(old_position.x()), t.y.value_or(old_position.y()));
  const double orientation = t.orientation.value_or(robot.present() ? robot.orientation() : 0.0);
  const FieldGeometry& g = config_.geometry;
  if (std::abs(position.x()) > g.carpet_half_length() ||
      std::abs(position.y()) > g.carpet_half_width()) {
    return SimError{"SUSANO_OUTSIDE_FIELD", prefix + "position (" + std::to_string(position.x()) +
                                                ", " + std::to_string(position.y()) +
                                                ") is outside the field walls"};
  }
  if (std::hypot(t.v_x, t.v_y) > kMaxTeleportSpeed ||
      std::abs(t.v_angular) > kMaxTeleportAngularSpeed) {
    return SimError{"SUSANO_TOO_FAST", prefix + "velocity is too large"};
  }
  if (!robot.present()) robot.set_present(true);
  b2Body* body = robot.body();
  body->SetTransform(to_b2(position), static_cast<float>(std::remainder(orientation, 2.0 * kPi)));
  body->SetLinearVelocity(to_b2(Vec2(t.v_x, t.v_y)));
  body->SetAngularVelocity(static_cast<float>(t.v_angular));
  update_ball_relations();
  refresh_states();
  return std::nullopt;
}

std::uint64_t Simulator::state_hash() const {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a offset basis
  hash_value(hash, steps_);
  const b2Body* ball = ball_->body();
  hash_value(hash, ball->GetPosition().x);
  hash_value(hash, ball->GetPosition().y);
  hash_value(hash, ball->GetLinearVelocity().x);
  hash_value(hash, ball->GetLinearVelocity().y);
  hash_value(hash, ball_->z());
  hash_value(hash, ball_->vz());
  hash_value(hash, static_cast<int>(ball_->phase()));
  for (const Robot& robot : robots_) {
    if (!robot.present()) continue;
    const b2Body* body = robot.body();
    hash_value(hash, Simulator::slot(robot.id()));
    hash_value(hash, body->GetPosition().x);
    hash_value(hash, body->GetPosition().y);
    hash_value(hash, body->GetAngle());
    hash_value(hash, body->GetLinearVelocity().x);
    hash_value(hash, body->GetLinearVelocity().y);
    hash_value(hash, body->GetAngularVelocity());
  }
  return hash;
}

}  // namespace susano::sim
