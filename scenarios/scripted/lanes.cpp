#include "scenarios/scripted/lanes.h"

#include <algorithm>
#include <limits>

#include "common/geometry.h"

namespace susano::scenarios {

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
