#include "scenarios/scripted/lanes.h"

#include <algorithm>
#include <limits>

#include "common/geometry.h"
#include "scenarios/scripted/motion.h"

namespace susano::scenarios {

namespace {
// Turns [rad] of the way ahead tried for open space, the straightest first; a turn must open the
// lane by this much more [m] to be preferred; opponents this close [m] to the ball stand at it.
constexpr double kAheadTurns[] = {0.0, 0.4, -0.4, 0.8, -0.8, 1.2, -1.2};
constexpr double kAheadClearanceStep = 0.2;
constexpr double kAtBall = 0.15;
}  // namespace

double lane_clearance(const ObservedWorld& world, const Eigen::Vector2d& from,
                      const Eigen::Vector2d& to, double ignore_near_start) {
  double clearance = std::numeric_limits<double>::infinity();
  const Segment lane{from, to};
  for (const SeenRobot& opponent : world.opponents()) {
    if ((opponent.position - from).norm() < ignore_near_start) continue;
    clearance = std::min(clearance, lane.distance_to(opponent.position));
  }
  return clearance;
}

double own_lane_clearance(const ObservedWorld& world, const Eigen::Vector2d& from,
                          const Eigen::Vector2d& to, std::uint32_t except) {
  double clearance = std::numeric_limits<double>::infinity();
  const Segment lane{from, to};
  for (const SeenRobot& own : world.own_robots()) {
    if (own.id.id == except) continue;
    clearance = std::min(clearance, lane.distance_to(own.position));
  }
  return clearance;
}

Eigen::Vector2d open_space_ahead(const ObservedWorld& world, const Eigen::Vector2d& ball,
                                 double distance, double defense_margin) {
  const FieldGeometry& field = world.field();
  const double towards_goal = angle_of(world.opponent_goal() - ball);
  Eigen::Vector2d best = world.opponent_goal();
  double best_clearance = -std::numeric_limits<double>::infinity();
  for (const double turn : kAheadTurns) {
    Eigen::Vector2d spot = ball + unit_vector(towards_goal + turn) * distance;
    spot = field.field_area().clamp_inside(spot, field.max_robot_radius);
    spot = outside_defense_areas(field, spot, defense_margin);
    const double clearance = lane_clearance(world, ball, spot, kAtBall);
    if (clearance > best_clearance + kAheadClearanceStep) {
      best_clearance = clearance;
      best = spot;
    }
  }
  return best;
}

Eigen::Vector2d open_goal_corner(const ObservedWorld& world, double inset) {
  const Eigen::Vector2d goal = world.opponent_goal();
  const double half = world.field().goal_width / 2.0 - inset;
  const SeenRobot* keeper = nullptr;
  double nearest = std::numeric_limits<double>::infinity();
  for (const SeenRobot& opponent : world.opponents()) {
    const double d = (opponent.position - goal).norm();
    if (d < nearest) {
      nearest = d;
      keeper = &opponent;
    }
  }
  const double side = keeper != nullptr && keeper->position.y() > goal.y() ? -1.0 : 1.0;
  return {goal.x(), goal.y() + side * half};
}

}  // namespace susano::scenarios
