// The ball possession finder, TDP section 2.2: the equations as small functions, then the
// per-tick filter that chains them.
#include "ai/possession.h"

#include <algorithm>
#include <cmath>

#include "common/ids.h"

namespace susano::ai {

namespace {

/// TDP eq. (6): E_team = max(E_robot); 0 for a team without robots.
double best_rating(std::span<const RobotPossessionEvaluation> evaluations) {
  double best = 0.0;
  for (const RobotPossessionEvaluation& e : evaluations) best = std::max(best, e.e_robot);
  return best;
}

void evaluate_team(const std::vector<TrackedRobot>& robots, const Vec2& ball,
                   const PossessionParams& params, std::vector<RobotPossessionEvaluation>& out) {
  out.clear();
  for (const TrackedRobot& robot : robots) out.push_back(evaluate_robot(robot, ball, params));
}

}  // namespace

std::string_view to_string(Possession possession) {
  switch (possession) {
    case Possession::kFriend:
      return "friend";
    case Possession::kOpponent:
      return "opponent";
    case Possession::kAmbiguous:
      return "ambiguous";
  }
  return "ambiguous";
}

PolarVelocity polar_velocity(const Vec2& velocity) {
  // TDP eq. (1): v_n = v_rn at angle v_theta_n. The polar axis of the seed's frame (origin at
  // our goal centre) is the team frame's +x, so the angle is the velocity's team-frame direction.
  return {velocity.norm(), angle_of(velocity)};
}

double filter_speed(double previous_filtered, double speed, double alpha) {
  return alpha * speed + (1.0 - alpha) * previous_filtered;  // TDP eq. (2)
}

double distance_evaluation(double distance, double distance_limit) {
  // TDP eq. (3)
  if (!(distance < distance_limit)) return 0.0;
  return 1.0 - distance / distance_limit;
}

double angle_evaluation(double angle, double angle_limit) {
  // TDP eq. (4)
  const double a = std::abs(angle);
  if (!(a <= angle_limit) || angle_limit <= 0.0) return 0.0;
  return 1.0 - a / angle_limit;
}

RobotPossessionEvaluation evaluate_robot(const TrackedRobot& robot, const Vec2& ball,
                                         const PossessionParams& params) {
  RobotPossessionEvaluation e;
  e.id = robot.id;
  e.ours = robot.ours;
  const Vec2 to_ball = ball - robot.position;
  e.distance = to_ball.norm();                                            // r_ball
  e.angle = angle_difference(angle_of(to_ball), robot.orientation);       // theta_ball
  e.e_distance = distance_evaluation(e.distance, params.distance_limit);  // TDP eq. (3)
  e.e_angle = angle_evaluation(e.angle, params.angle_limit);              // TDP eq. (4)
  e.e_robot = e.e_distance * e.e_angle;                                   // TDP eq. (5)
  return e;
}

Possession compare_teams(double e_friend, double e_opponent, double evaluation_threshold) {
  // TDP eq. (7)
  if (e_friend > e_opponent + evaluation_threshold) return Possession::kFriend;
  if (e_opponent > e_friend + evaluation_threshold) return Possession::kOpponent;
  return Possession::kAmbiguous;
}

bool kick_detected(double filtered_speed, double previous_filtered_speed, double stop_speed) {
  return filtered_speed > stop_speed && previous_filtered_speed <= stop_speed;  // TDP eq. (8)
}

PossessionFinder::PossessionFinder(PossessionParams params) : params_(params) {
  friends_.reserve(kRobotIdsPerTeam);
  opponents_.reserve(kRobotIdsPerTeam);
}

void PossessionFinder::reset() {
  report_ = PossessionReport{};
  started_ = false;
  last_time_ = 0.0;
  friends_.clear();
  opponents_.clear();
}

Possession PossessionFinder::update(const WorldState& world) {
  const Possession previous = report_.estimate;
  PossessionReport r;
  r.estimate = previous;
  r.filtered_speed = report_.filtered_speed;
  r.previous_filtered_speed = report_.filtered_speed;
  r.ball_visible = world.ball.visible;
  if (!world.ball.visible) {
    // Nothing to measure: keep the estimate and the filter.
    report_ = r;
    return previous;
  }

  // TDP eq. (1)-(2). A non-finite velocity (a tracker glitch) counts as a resting ball rather
  // than poisoning the filter for good.
  r.velocity = polar_velocity(world.ball.velocity);
  if (!std::isfinite(r.velocity.speed)) r.velocity = {};
  const double v_prev = started_ ? report_.filtered_speed : r.velocity.speed;
  r.previous_filtered_speed = v_prev;
  double alpha = params_.alpha;
  if (params_.time_constant > 0.0) {
    // Per time (Susano, docs/ai.md section 3): the same weight per second at any update rate.
    const double dt = started_ ? world.time - last_time_ : 0.0;
    alpha = dt > 0.0 ? 1.0 - std::exp(-dt / params_.time_constant) : 0.0;
  }
  r.filtered_speed = filter_speed(v_prev, r.velocity.speed, alpha);
  started_ = true;
  last_time_ = world.time;

  // TDP eq. (3)-(6), for annotations on every update.
  const Vec2& ball = world.ball.position;
  evaluate_team(world.ours, ball, params_, friends_);
  evaluate_team(world.theirs, ball, params_, opponents_);
  r.e_friend = best_rating(friends_);
  r.e_opponent = best_rating(opponents_);

  r.kick = kick_detected(r.filtered_speed, v_prev, params_.stop_speed);  // TDP eq. (8)
  r.ball_out = world.field.ball_out(ball);  // the referee's rule, FieldGeometry::ball_out
  if (r.ball_out) {
    // The retention of eq. (8) ends when the ball leaves the field; an out ball is nobody's.
    r.estimate = Possession::kAmbiguous;
  } else if (r.filtered_speed <= params_.stop_speed) {
    r.evaluated = true;
    r.estimate = compare_teams(r.e_friend, r.e_opponent, params_.evaluation_threshold);  // eq. (7)
  } else {
    // TDP eq. (8): a kick (or any fast ball) keeps the previous estimate.
    r.holding = true;
  }
  report_ = r;
  return r.estimate;
}

}  // namespace susano::ai
