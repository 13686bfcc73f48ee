// How open a line of play is for a scripted team: the opponents' distance to a passing or shooting
// lane, and the goal corner farthest from the opponent keeper.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "scenarios/observed_world.h"

namespace susano::scenarios {

/// The smallest distance [m] from any opponent centre to the segment `from`-`to`, ignoring
/// opponents within `ignore_near_start` [m] of `from` (those that stand at the ball already);
/// infinity when there is none.
double lane_clearance(const ObservedWorld& world, const Eigen::Vector2d& from,
                      const Eigen::Vector2d& to, double ignore_near_start = 0.0);

/// As lane_clearance, for the own robots but `except` (the robot at the ball): a team mate in the
/// way blocks a shot as well as an opponent does.
double own_lane_clearance(const ObservedWorld& world, const Eigen::Vector2d& from,
                          const Eigen::Vector2d& to, std::uint32_t except);

/// Where to kick the ball ahead into space: `distance` [m] from `ball` towards the opponent goal,
/// turned by up to 1.2 rad where that opens the lane from the opponents by 0.2 m more (the
/// straightest such lane), inside the field and `defense_margin` [m] out of the defense areas.
Eigen::Vector2d open_space_ahead(const ObservedWorld& world, const Eigen::Vector2d& ball,
                                 double distance, double defense_margin);

/// Where to shoot at the opponent goal: `inset` [m] inside the post farther from the opponent
/// robot nearest the goal centre (its keeper, most of the time).
Eigen::Vector2d open_goal_corner(const ObservedWorld& world, double inset);

}  // namespace susano::scenarios
