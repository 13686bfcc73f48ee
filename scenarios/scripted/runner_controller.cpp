#include "scenarios/scripted/runner_controller.h"

#include <cmath>

#include "common/geometry.h"

namespace susano::scenarios {

namespace {

// splitmix64 (Steele, Lea, Flood 2014): a tiny generator with the same output everywhere.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A uniform number in [0, 1) from the top 53 bits.
double uniform(std::uint64_t& state) {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(splitmix64(state) >> 11) * kTwoToMinus53;
}

}  // namespace

RunnerController::RunnerController(TeamColor team, RunnerParams params)
    : ScriptedTeam(team, params.team), params_(params) {
  const auto seed = static_cast<std::uint64_t>(std::llround(std::abs(params_.seed)));
  for (std::uint32_t id = 0; id <= kMaxRobotId; ++id) {
    // Distinct streams per team and robot.
    random_state_[id] = seed * 1000003ull + static_cast<std::uint64_t>(team) * 101ull + id;
  }
}

Eigen::Vector2d RunnerController::next_waypoint(std::uint32_t id) {
  const FieldGeometry& field = world().field();
  const double half_x = field.half_length() - params_.margin;
  const double half_y = field.half_width() - params_.margin;
  // Draw until the point lies outside both defense areas (a few draws at most).
  constexpr int kTries = 16;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int k = 0; k < kTries; ++k) {
    p = {(2.0 * uniform(random_state_[id]) - 1.0) * half_x,
         (2.0 * uniform(random_state_[id]) - 1.0) * half_y};
    if (!field.in_defense_area(1, p, team_params().defense_margin) &&
        !field.in_defense_area(-1, p, team_params().defense_margin)) {
      break;
    }
  }
  return p;
}

RobotCommand RunnerController::play_robot(const SeenRobot& robot) {
  const std::uint32_t id = robot.id.id;
  const bool reached =
      has_waypoint_[id] && (robot.position - waypoint_[id]).norm() < params_.arrival;
  const bool too_long = has_waypoint_[id] && world().time() - leg_start_[id] > params_.max_leg_time;
  if (!has_waypoint_[id] || reached || too_long) {
    waypoint_[id] = next_waypoint(id);
    leg_start_[id] = world().time();
    has_waypoint_[id] = true;
  }
  return go_to(robot, waypoint_[id], angle_of(waypoint_[id] - robot.position));
}

}  // namespace susano::scenarios
