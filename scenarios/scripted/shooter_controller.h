// `shooter`: the field robot nearest the ball takes it and shoots at the open goal corner once it
// is within range, and pushes the ball ahead towards the goal before; the others wait for
// rebounds in front of the opponent's defense area.
#pragma once

#include <array>
#include <string>

#include "scenarios/scripted/scripted_team.h"

namespace susano::scenarios {

struct ShooterParams {
  ScriptedTeamParams team;
  double shoot_range = 4.5;    // [m] from the opponent goal centre: shoot from closer than this
  double shot_speed = 5.0;     // [m/s] kick speed of a shot (plus the robot's own speed)
  double advance_speed = 2.0;  // [m/s] kick speed when pushing the ball ahead out of range
  double aim_inset = 0.12;     // [m] aim this far inside the post
  double rebound_depth = 1.6;  // [m] waiting robots stand this far from the opponent goal line
  // A penalty is taken closer, whatever shoot_range says: the kicker taps the ball towards the
  // goal until it lies within this distance [m] of the goal centre (outside the defense area,
  // where it may not touch it), then shoots at this speed [m/s], under the rules' 6.5 m/s.
  double penalty_range = 1.7;
  double penalty_shot_speed = 5.5;
  double penalty_alignment = 0.08;      // [rad] heading error allowed for the penalty shot
  double penalty_tap_beyond = 0.3;      // [m] a tap sends the ball this far into that range,
  double penalty_tap_arrival = 0.5;     // [m/s] arriving there this fast
  double penalty_catch_up_speed = 0.5;  // [m/s] the kicker closes in on the ball this fast
};

class ShooterController : public ScriptedTeam {
 public:
  explicit ShooterController(TeamColor team, ShooterParams params = {});

  std::string name() const override { return "shooter"; }

 protected:
  void plan(std::span<const SeenRobot* const> field_robots) override;
  RobotCommand play_robot(const SeenRobot& robot) override;
  RobotCommand take_restart(const SeenRobot& taker) override;

 private:
  RobotCommand attack(const SeenRobot& robot) const;
  RobotCommand take_penalty(const SeenRobot& robot) const;

  ShooterParams params_;
  static constexpr std::uint32_t kNobody = kMaxRobotId + 1;
  std::uint32_t striker_ = kNobody;
  std::array<int, kMaxRobotId + 1> slot_{};  // waiting position index per robot id
  int waiting_ = 0;                          // robots waiting this tick
};

}  // namespace susano::scenarios
