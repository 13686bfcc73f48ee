// Pass rating: the kick speed for the wanted arrival (straight) or the touchdown (chip), the
// ball's path, then the terms from cheap to expensive, stopping as soon as the product is 0.
#include "ai/evaluation/pass.h"

#include <algorithm>
#include <cmath>

#include "ai/evaluation/reach.h"

namespace susano::ai {

namespace {

/// Guards the division by receiver_late_tolerance [s].
constexpr double kMinTolerance = 1e-9;

/// The ball's way for a planned pass (its kind, points and kick speed).
PassPath path_of(const PassRating& pass, const BallModel& model, const PassParams& params) {
  if (pass.kind == PassKind::kStraight) {
    return PassPath::straight(model, pass.from, pass.to, pass.kick_speed, params.kick_delay);
  }
  return PassPath::chip(model, pass.from, pass.to, pass.kick_speed, params.chip_angle,
                        params.robot_height, params.kick_delay);
}

/// The product of the terms rated so far, or 0 below min_rating.
double product(const PassRating& r, const PassParams& params) {
  const double p = r.position_factor * r.receiver_factor * r.safety_factor * r.shot_factor;
  return p >= params.min_rating && p > 0.0 ? p : 0.0;
}

}  // namespace

std::string_view to_string(PassKind kind) {
  return kind == PassKind::kChip ? "chip" : "straight";
}

PassRating plan_pass(const WorldState& world, const BallModel& model, const Vec2& from,
                     const Vec2& to, const TrackedRobot* receiver, PassKind kind,
                     const PassParams& params) {
  PassRating r;
  r.kind = kind;
  r.from = from;
  r.to = to;
  if (receiver) r.receiver = receiver->id;
  r.distance = (to - from).norm();
  const FieldGeometry& field = world.field;
  const bool placed = field.in_field(to, -params.field_margin) &&
                      !field.in_defense_area(-1, to, params.defense_area_margin) &&
                      !field.in_defense_area(1, to, params.defense_area_margin) &&
                      r.distance >= params.min_pass_distance;
  r.position_factor = placed ? 1.0 : 0.0;
  if (!placed) return r;

  // The kick and the ball's way.
  if (kind == PassKind::kStraight) {
    r.kick_speed =
        std::min(model.kick_speed_for(r.distance, params.receive_speed), params.max_kick_speed);
  } else {
    r.kick_speed =
        model.chip_speed_for(r.distance * params.chip_touchdown_fraction, params.chip_angle);
    if (!(r.kick_speed <= params.max_chip_speed)) return r;
  }
  const PassPath path = path_of(r, model, params);
  r.ball_time = path.time_at(r.distance);
  r.arrival_speed = path.speed_at(r.distance);
  r.feasible = std::isfinite(r.ball_time) && r.arrival_speed >= params.min_receive_speed &&
               path.height_at(r.distance) <= params.max_receive_height;
  if (!r.feasible) return r;

  // The receiver: is it there in time?
  r.receiver_factor = 1.0;
  if (receiver) {
    r.receiver_time =
        arrival_time(receiver->position, receiver->velocity, to, params.receiver_limits);
    const double late = params.receiver_min_slack - (r.ball_time - r.receiver_time);
    r.receiver_factor =
        std::clamp(1.0 - late / std::max(params.receiver_late_tolerance, kMinTolerance), 0.0, 1.0);
  }
  // The terms still to come are at most 1: the product so far bounds the rating.
  r.safety_factor = 1.0;
  r.shot_factor = 1.0;
  r.rating = product(r, params);
  return r;
}

void add_risk_term(PassRating& pass, const WorldState& world, const BallModel& model,
                   const PassParams& params) {
  if (pass.risk_rated || pass.rating <= 0.0) return;
  const double within = world.field.max_robot_radius + world.field.ball_radius;
  pass.risk = pass_risk(path_of(pass, model, params), world.theirs, within, params.risk);
  pass.safety_factor = 1.0 - pass.risk.risk;
  pass.risk_rated = true;
  pass.rating = product(pass, params);
}

void add_shot_term(PassRating& pass, const Shot& shot, const PassParams& params) {
  if (pass.shot_rated || pass.rating <= 0.0) return;
  pass.shot = shot;
  pass.shot_factor = params.shot_floor + (1.0 - params.shot_floor) * shot.rating;
  pass.shot_rated = true;
  pass.rating = product(pass, params);
}

PassRating rate_pass(const WorldState& world, const BallModel& model, const Vec2& from,
                     const Vec2& to, const TrackedRobot* receiver, PassKind kind,
                     const PassParams& params) {
  PassRating r = plan_pass(world, model, from, to, receiver, kind, params);
  add_risk_term(r, world, model, params);
  if (r.rating > 0.0) {
    add_shot_term(r, evaluate_shot(world, model, to, r.receiver, params.shot), params);
  }
  return r;
}

}  // namespace susano::ai
