// `marker`: each field robot marks one opponent field robot, standing goal side of where that
// robot will be a moment later; the robot nearest a ball it can reach first goes for it.
#pragma once

#include <array>
#include <string>

#include "scenarios/scripted/scripted_team.h"

namespace susano::scenarios {

struct MarkerParams {
  ScriptedTeamParams team;
  double distance = 0.35;  // [m] from the marked robot's centre, towards our goal
  double lookahead = 0.2;  // [s] mark where the opponent will be after this long (linear)
  /// [m] a marker goes for the ball when it is this much nearer to it than any opponent
  double ball_margin = 0.2;
  /// [m] two markers swap their opponents when that shortens their ways by more than this
  double swap_gain = 0.5;
};

class MarkerController : public ScriptedTeam {
 public:
  explicit MarkerController(TeamColor team, MarkerParams params = {});

  std::string name() const override { return "marker"; }

 protected:
  void plan(std::span<const SeenRobot* const> field_robots) override;
  RobotCommand play_robot(const SeenRobot& robot) override;

 private:
  MarkerParams params_;
  static constexpr std::uint32_t kNobody = kMaxRobotId + 1;
  std::array<std::uint32_t, kMaxRobotId + 1> marked_{};  // own id -> opponent id or kNobody
  std::uint32_t ball_winner_ = kNobody;                  // own id that goes for the ball
};

}  // namespace susano::scenarios
