// `runner`: the field robots run at full speed between random waypoints in the field (a seeded
// sequence per robot, the same in every run); they play the ball only at their own restarts.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "scenarios/scripted/scripted_team.h"

namespace susano::scenarios {

struct RunnerParams {
  ScriptedTeamParams team = [] {
    ScriptedTeamParams p;
    p.motion.max_speed = 3.0;  // [m/s] full speed of the default robot specs
    p.motion.braking = 3.0;    // [m/s^2]
    return p;
  }();
  double seed = 1;          // the waypoints' random sequence (an integer)
  double margin = 0.3;      // [m] waypoints stay this far inside the field lines
  double arrival = 0.25;    // [m] a waypoint this close counts as reached
  double max_leg_time = 4;  // [s] a waypoint not reached in this time is replaced
};

class RunnerController : public ScriptedTeam {
 public:
  explicit RunnerController(TeamColor team, RunnerParams params = {});

  std::string name() const override { return "runner"; }

 protected:
  RobotCommand play_robot(const SeenRobot& robot) override;

 private:
  /// The next waypoint of robot `id` in its random sequence.
  Eigen::Vector2d next_waypoint(std::uint32_t id);

  RunnerParams params_;
  std::array<std::uint64_t, kMaxRobotId + 1> random_state_{};  // splitmix64 per robot
  std::array<Eigen::Vector2d, kMaxRobotId + 1> waypoint_{};
  std::array<double, kMaxRobotId + 1> leg_start_{};  // [s] when the waypoint was chosen
  std::array<bool, kMaxRobotId + 1> has_waypoint_{};
};

}  // namespace susano::scenarios
