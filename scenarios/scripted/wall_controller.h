// `wall`: the field robots stand shoulder to shoulder on a line across the way from the ball to
// their goal; the robot nearest a ball that comes close clears it towards the opponent half.
#pragma once

#include <array>
#include <string>

#include "scenarios/scripted/scripted_team.h"

namespace susano::scenarios {

struct WallParams {
  ScriptedTeamParams team;
  double distance = 1.6;         // [m] from the goal centre to the middle of the wall
  double spacing = 0.22;         // [m] between the centres of neighbouring robots
  double engage_distance = 0.5;  // [m] a ball this close to a wall robot is cleared by it
};

class WallController : public ScriptedTeam {
 public:
  explicit WallController(TeamColor team, WallParams params = {});

  std::string name() const override { return "wall"; }

 protected:
  void plan(std::span<const SeenRobot* const> field_robots) override;
  RobotCommand play_robot(const SeenRobot& robot) override;
  RobotCommand defend_restart(const SeenRobot& robot, const Eigen::Vector2d& waiting) override;

 private:
  /// Puts the wall's spots `distance` [m] from our goal centre towards the ball, for `robots` in
  /// their order across the wall (kept in order_); returns how many robots it placed.
  std::size_t place_wall(std::span<const SeenRobot* const> robots, double distance);

  WallParams params_;
  std::array<Eigen::Vector2d, kMaxRobotId + 1> spot_{};  // per robot id, this tick
  std::uint32_t clearer_ = kMaxRobotId + 1;              // id of the robot that clears, if any
  std::array<const SeenRobot*, kMaxRobotId + 1> order_{};  // the wall's robots across it
  std::array<const SeenRobot*, kMaxRobotId + 1> restart_robots_{};  // scratch at restarts
};

}  // namespace susano::scenarios
