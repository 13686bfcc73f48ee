// The seed's linear prediction of a robot (TDP eq. (13)): where a robot will be after t seconds
// if it keeps its present velocity and acceleration. Man-to-man markers aim at that point.
#pragma once

#include <cmath>

#include "ai/world_state.h"

namespace susano::ai {

/// A prediction horizon [s] as eq. (13) uses it: negative, NaN or infinite counts as 0 (no
/// extrapolation into the past, no infinite or NaN positions).
inline double prediction_horizon(double t) {
  return std::isfinite(t) && t > 0.0 ? t : 0.0;
}

/// TDP eq. (13): P' = P + V t + a t^2 / 2 [m], `t` [s] ahead. No speed limit is applied: a
/// noisy acceleration grows quadratically with t, so keep t short (a few tenths of a second).
inline Vec2 predict_position(const TrackedRobot& robot, double t) {
  const double h = prediction_horizon(t);
  return robot.position + robot.velocity * h + 0.5 * h * h * robot.acceleration;
}

/// The velocity that goes with eq. (13): V' = V + a t [m/s], `t` [s] ahead.
inline Vec2 predict_velocity(const TrackedRobot& robot, double t) {
  return robot.velocity + robot.acceleration * prediction_horizon(t);
}

/// `robot` as eq. (13) predicts it `t` [s] ahead: position and velocity moved on, acceleration,
/// heading and identity kept (the seed predicts positions only).
inline TrackedRobot predict_robot(const TrackedRobot& robot, double t) {
  TrackedRobot p = robot;
  p.position = predict_position(robot, t);
  p.velocity = predict_velocity(robot, t);
  return p;
}

}  // namespace susano::ai
