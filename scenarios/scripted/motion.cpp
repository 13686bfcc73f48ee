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

Eigen::Vector2d inside_field(const FieldGeometry& field, Eigen::Vector2d target, double margin) {
  target.x() = std::clamp(target.x(), -field.half_length() + margin, field.half_length() - margin);
  target.y() = std::clamp(target.y(), -field.half_width() + margin, field.half_width() - margin);
  return target;
}

}  // namespace susano::scenarios
