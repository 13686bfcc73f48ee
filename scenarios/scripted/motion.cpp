#include "scenarios/scripted/motion.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"

namespace susano::scenarios {

GlobalVelocity move_to(const SeenRobot& robot, const Eigen::Vector2d& target, double heading,
                       const MotionLimits& limits) {
  const Eigen::Vector2d to_target = target - robot.position;
  const double distance = to_target.norm();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  if (distance > limits.arrival_distance) {
    // The fastest speed from which the robot still stops at the target.
    const double speed = std::min(limits.max_speed, std::sqrt(2.0 * limits.braking * distance));
    velocity = to_target / distance * speed;
  }
  const double error = normalize_angle(heading - robot.orientation);
  const double angular =
      std::clamp(limits.heading_gain * error, -limits.max_angular, limits.max_angular);
  return {velocity.x(), velocity.y(), angular};
}

Eigen::Vector2d outside_defense_areas(const FieldGeometry& field, Eigen::Vector2d target,
                                      double margin) {
  for (int sign : {-1, 1}) {
    if (!field.in_defense_area(sign, target, margin)) continue;
    // Step out of the area on the field side.
    target.x() = sign * (field.half_length() - field.defense_area_depth - margin);
  }
  return target;
}

Eigen::Vector2d away_from(const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                          double distance) {
  const Eigen::Vector2d offset = target - ball;
  const double d = offset.norm();
  if (d >= distance) return target;
  const Eigen::Vector2d direction = d > 1e-9 ? Eigen::Vector2d(offset / d) : Eigen::Vector2d(1, 0);
  return ball + direction * distance;
}

Eigen::Vector2d route_around(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                             const Eigen::Vector2d& obstacle, double radius) {
  // Waypoints sit a little outside the circle and this far round it [rad], so that the robot
  // walks round the obstacle in a few steps.
  constexpr double kClearance = 1.15;
  constexpr double kStepAngle = 0.6;
  const Eigen::Vector2d offset = from - obstacle;
  const double distance = offset.norm();
  if (distance < radius) {
    const Eigen::Vector2d out =
        distance > 1e-9 ? Eigen::Vector2d(offset / distance) : Eigen::Vector2d(1.0, 0.0);
    return obstacle + out * radius * kClearance;
  }
  if (point_segment_distance(obstacle, Segment{from, to}) >= radius) return to;
  const double turn = normalize_angle(angle_of(to - obstacle) - angle_of(offset));
  const double step = std::copysign(std::min(kStepAngle, std::abs(turn)), turn);
  return obstacle + unit_vector(angle_of(offset) + step) * radius * kClearance;
}

Eigen::Vector2d route_around_in_field(const FieldGeometry& field, const Eigen::Vector2d& from,
                                      const Eigen::Vector2d& to, const Eigen::Vector2d& obstacle,
                                      double radius) {
  // Turns of this size [rad], up to half a turn, find a way along the wall.
  constexpr double kTurn = 0.4;
  constexpr int kTurns = 8;
  const auto on_carpet = [&](const Eigen::Vector2d& p) {
    return field.playing_area().contains(p, -field.max_robot_radius);
  };
  const Eigen::Vector2d waypoint = route_around(from, to, obstacle, radius);
  if (on_carpet(waypoint)) return waypoint;
  const Eigen::Vector2d offset = waypoint - obstacle;
  // Turn towards the side of the target first.
  const double towards =
      normalize_angle(angle_of(to - obstacle) - angle_of(offset)) >= 0.0 ? 1.0 : -1.0;
  for (int k = 1; k <= kTurns; ++k) {
    for (const double sign : {towards, -towards}) {
      const Eigen::Vector2d p = obstacle + rotate(offset, sign * kTurn * k);
      if (on_carpet(p)) return p;
    }
  }
  return waypoint;
}

}  // namespace susano::scenarios
