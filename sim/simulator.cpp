#include "sim/simulator.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

#include <box2d/b2_world.h>

#include "common/geometry.h"
#include "common/number_checks.h"
#include "sim/dribbler.h"
#include "sim/field_bodies.h"
#include "sim/kicker.h"
#include "sim/realism.h"
#include "sim/robot_body.h"
#include "sim/units.h"

namespace susano::sim {

namespace {

// Body angles grow without bound while robots turn; beyond this [rad] we wrap them back, so that
// float precision of the heading never degrades.
constexpr double kAngleWrapLimit = 64.0 * kPi;
// Largest angular speed [rad/s] a teleport may give.
constexpr double kMaxTeleportAngularSpeed = 100.0;
// How far from the ball teleport_safely puts robots (gap) [m], and the gap it keeps between
// the robots it moves and every other robot [m].
constexpr double kSafeTeleportGap = 0.01;
constexpr double kSafeRobotGap = 0.01;
// teleport_safely looks for a free spot round the ball in steps of this angle [rad], on rings
// one robot radius apart, up to this many rings.
constexpr double kSafeSpotAngleStep = kPi / 12.0;
constexpr int kSafeSpotRings = 4;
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
// The dribbler's pull limit varies per capture (realism dribbler_pull_noise) within these
// factors: never nothing, never more than twice the specs.
constexpr double kMinPullScale = 0.25;
constexpr double kMaxPullScale = 2.0;

std::string team_robot(RobotId id) {
  return std::string(to_string(id.team)) + " " + std::to_string(id.id);
}

SimError nonfinite(const std::string& field, double value) {
  return {"SUSANO_NONFINITE_VALUE", field + " must be a finite number, got " + number_text(value)};
}

// An error naming `prefix` when `position` [m] is outside the walls (the playing area).
SimResult outside_walls(const std::string& prefix, const Vec2& position, const FieldGeometry& g) {
  if (g.playing_area().contains(position)) return std::nullopt;
  return SimError{"SUSANO_OUTSIDE_FIELD", prefix + "position (" + number_text(position.x()) + ", " +
                                              number_text(position.y()) +
                                              ") is outside the field walls"};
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

Simulator::Simulator(const SimConfig& config, const RobotRealism& realism, std::uint64_t seed)
    : config_(config),
      realism_(realism),
      dribbler_model_(dribbler_model(realism)),
      kick_noise_(realism, seed),
      pull_random_(stream_seed(seed, RandomStream::kDribblerPull)) {
  if (auto problem = config_.validate()) throw std::invalid_argument("SimConfig: " + *problem);
  if (auto problem = realism_problem(realism_)) {
    throw std::invalid_argument("robot realism: " + *problem);
  }
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetAllowSleeping(false);
  create_field_bodies(*world_, config_.geometry);
  ball_ = std::make_unique<Ball>(*world_, config_);

  robots_.reserve(kRobotSlots);
  for (TeamColor team : kTeamColors) {
    for (std::uint32_t id = 0; id < kRobotIdsPerTeam; ++id) {
      const RobotId robot_id{team, id};
      const b2Vec2 parking(to_b2(kParkingDistance + slot(robot_id)), to_b2(kParkingDistance));
      b2Body* body = create_robot_body(*world_, config_.specs(team), slot(robot_id), parking, 0.0f);
      robots_.emplace_back(robot_id, config_.specs(team), config_.drive, realism_, body,
                           slot(robot_id));
      robots_.back().set_present(false);
    }
  }
  router_ = std::make_unique<ContactRouter>(config_.contacts, *ball_, config_.ball_radius, robots_,
                                            config_.geometry.goal_height,
                                            config_.geometry.wall_height, dribbler_model_);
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
  fire_kickers(robots_, *ball_, time_, config_.kicker, kick_noise_, events_);
  apply_dribblers(robots_, *ball_, config_.dribbler,
                  DribbleStep{config_.ball_mass, config_.ball_radius, dt}, dribbler_model_);
  ball_->before_step(dt, ball_floor());
  world_->Step(static_cast<float>(dt), config_.velocity_iterations, config_.position_iterations);
  time_ += dt;
  ++steps_;
  ball_->after_step();
  update_ball_relations();
  record_touches_and_contacts();
  record_robot_collisions();
  refresh_states();
}

BallFloor Simulator::ball_floor() const {
  // Only a ball in the air above a cover can come down on it; one lower than a robot's top
  // meets its side through Box2D (PreSolve enables the contact there).
  BallFloor floor;
  if (!ball_->airborne()) return floor;
  const Vec2 ball = ball_->position();
  const double z = ball_->z();
  for (const Robot& robot : robots_) {
    if (!robot.present()) continue;
    const RobotSpecs& specs = robot.specs();
    const Vec2 d = ball - robot.position();
    const double distance = d.norm();
    if (distance >= specs.radius || z < specs.height || specs.height <= floor.height) continue;
    floor.height = specs.height;
    floor.off = distance > 0.0 ? Vec2(d / distance) : robot.heading();
  }
  return floor;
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
    const bool was_in_dribbler = rel.in_dribbler;
    const Robot::HeadingTrig& trig = robot.heading_trig();
    const double c = trig.cos, s = trig.sin;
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
    if (rel.in_dribbler && !was_in_dribbler && realism_.dribbler_pull_noise > 0.0) {
      // A new capture: this time the roller grips the ball a little better or worse.
      const double scale = 1.0 + pull_random_.normal(realism_.dribbler_pull_noise);
      robot.set_pull_scale(std::clamp(scale, kMinPullScale, kMaxPullScale));
    }
  }
}

void Simulator::record_touches_and_contacts() {
  // A robot touched the ball in this step when Box2D solved a contact between them (a hard
  // impact may begin and end within the step) or when the ball rests within the contact
  // tolerance of its hull at the end of it (a held or slowly pushed ball).
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const Robot& robot = robots_[i];
    const auto index = static_cast<std::uint32_t>(i);
    const bool contact = router_->ball_touched(index);
    const bool touching = robot.present() && (contact || robot.ball_relation().touching);
    if (touching && !was_touching_[i]) {
      SimEvent event;
      event.type = SimEventType::kTouch;
      event.time = time_;
      event.robot = robot.id();
      event.position = contact ? router_->ball_touch_position(index) : ball_->position();
      events_.push_back(event);
    }
    was_touching_[i] = touching;
  }
  router_->clear_ball_touches();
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
      angle = normalize_angle(angle);
      body->SetTransform(body->GetPosition(), static_cast<float>(angle));
    }
    RobotState state;
    state.id = robot.id();
    state.position = robot.position();
    state.orientation = normalize_angle(angle);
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
        std::string(bad.first) + " must be a finite number, got " + number_text(bad.second));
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
                 "kick_angle must be between 0 and " + number_text(kMaxKickAngle) + " degrees");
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
  if (auto error = outside_walls(prefix, position, config_.geometry)) return error;
  if (z < 0.0) return SimError{"SUSANO_BAD_HEIGHT", prefix + "z must not be negative"};
  if (exceeds_limit(std::hypot(velocity.norm(), vz), kMaxTeleportSpeed)) {
    return SimError{"SUSANO_TOO_FAST",
                    prefix + "speed must be at most " + number_text(kMaxTeleportSpeed) + " m/s"};
  }
  ball_->teleport(position, z, velocity, vz, t.roll);
  if (t.teleport_safely) {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& robot = robots_[i];
      if (!robot.present()) continue;
      const double needed = robot.specs().radius + config_.ball_radius + kSafeTeleportGap;
      if ((robot.position() - position).norm() >= needed) continue;
      robot.body()->SetTransform(to_b2(clear_spot(i, position, needed)), robot.body()->GetAngle());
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
  if (auto error = outside_walls(prefix, position, config_.geometry)) return error;
  if (exceeds_limit(std::hypot(t.v_x, t.v_y), kMaxTeleportSpeed) ||
      exceeds_limit(std::abs(t.v_angular), kMaxTeleportAngularSpeed)) {
    return SimError{"SUSANO_TOO_FAST", prefix + "velocity is too large"};
  }
  if (!robot.present()) robot.set_present(true);
  b2Body* body = robot.body();
  body->SetTransform(to_b2(position), static_cast<float>(normalize_angle(orientation)));
  body->SetLinearVelocity(to_b2(Vec2(t.v_x, t.v_y)));
  body->SetAngularVelocity(static_cast<float>(t.v_angular));
  robot.reset_drive();
  update_ball_relations();
  refresh_states();
  return std::nullopt;
}

Vec2 Simulator::clear_spot(std::size_t index, const Vec2& ball, double needed) const {
  // Straight away from the ball if that spot is free, else the nearest free one by angle, ring
  // after ring: never into another robot or a wall.
  const Robot& robot = robots_[index];
  const double radius = robot.specs().radius;
  const FieldGeometry& g = config_.geometry;
  const auto fits = [&](const Vec2& p) {
    if (std::abs(p.x()) > g.carpet_half_length() - radius ||
        std::abs(p.y()) > g.carpet_half_width() - radius) {
      return false;
    }
    for (std::size_t j = 0; j < robots_.size(); ++j) {
      const Robot& other = robots_[j];
      if (j == index || !other.present()) continue;
      if ((other.position() - p).norm() < radius + other.specs().radius + kSafeRobotGap) {
        return false;
      }
    }
    return true;
  };
  const Vec2 away = robot.position() - ball;
  const double away_angle = away.norm() > 0.0 ? std::atan2(away.y(), away.x()) : 0.0;
  const int steps = static_cast<int>(std::lround(kPi / kSafeSpotAngleStep));
  for (int ring = 0; ring < kSafeSpotRings; ++ring) {
    const double distance = needed + ring * radius;
    for (int k = 0; k <= steps; ++k) {
      for (const int sign : {1, -1}) {
        const double a = away_angle + sign * k * kSafeSpotAngleStep;
        const Vec2 p = ball + distance * Vec2(std::cos(a), std::sin(a));
        if (fits(p)) return p;
        if (k == 0 || k == steps) break;  // the same spot either way
      }
    }
  }
  return ball + needed * Vec2(std::cos(away_angle), std::sin(away_angle));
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
