// `passer`: keeps the ball moving with passes between its field robots and shoots when the goal
// is open. The robot at the ball passes to the team mate with the clearest lane (kicked so that
// the ball arrives at a receivable speed, by the ball model of the geometry packet); the receiver
// steps onto the ball's path with its dribbler on; the others spread out to offer lanes.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "scenarios/scripted/scripted_team.h"

namespace susano::scenarios {

struct PasserParams {
  ScriptedTeamParams team;
  double receive_speed = 1.2;   // [m/s] the pass arrives this fast
  double min_pass = 1.0;        // [m] shortest pass
  double max_pass = 4.5;        // [m] longest pass
  double pass_clearance = 0.3;  // [m] no opponent this close to a passing lane
  double shoot_range = 3.5;     // [m] from the opponent goal centre: shoot from closer than this
  double shot_clearance = 0.2;  // [m] no opponent but the keeper this close to the shot lane
  double shot_speed = 5.0;      // [m/s] (plus the robot's own speed)
  double max_pass_speed = 5.0;  // [m/s] passes are never kicked harder
  double decision_time = 1.0;   // [s] a chosen receiver is kept this long unless its lane closes
  double receive_dribbler_rpm = 3000;  // [rpm] the receiver's dribbler (absorbs the ball)
  double support_distance = 1.8;       // [m] supporting robots stand up to this far ahead
  double restart_patience = 2.0;       // [s] at a restart, wait this long for an open receiver
  double advance_distance = 1.5;       // [m] with nobody open, the ball is kicked this far ahead
  double advance_arrival = 0.5;        // [m/s] ... to arrive there this fast
};

class PasserController : public ScriptedTeam {
 public:
  explicit PasserController(TeamColor team, PasserParams params = {});

  std::string name() const override { return "passer"; }

 protected:
  void plan(std::span<const SeenRobot* const> field_robots) override;
  RobotCommand play_robot(const SeenRobot& robot) override;
  RobotCommand take_restart(const SeenRobot& taker) override;
  RobotCommand support_restart(const SeenRobot& robot, const Eigen::Vector2d& waiting) override;

 private:
  static constexpr std::uint32_t kNobody = kMaxRobotId + 1;

  /// The holder's command: a shot, a pass to the chosen receiver, or a kick ahead.
  /// With `may_wait`, a holder without a receiver waits rather than kicks ahead.
  RobotCommand play_ball(const SeenRobot& holder, bool may_wait);
  /// The best receiver for a pass from the ball, or kNobody.
  std::uint32_t choose_receiver(const SeenRobot& holder) const;
  RobotCommand receive(const SeenRobot& robot) const;
  /// With nobody to pass to: a soft kick into the open space ahead.
  RobotCommand advance(const SeenRobot& holder) const;
  /// A supporting robot's spot: ahead of the ball, in its own lane across the field.
  Eigen::Vector2d support_spot(const SeenRobot& robot) const;
  const SeenRobot* own_robot(std::uint32_t id) const;

  PasserParams params_;
  std::uint32_t holder_ = kNobody;    // the robot at the ball this tick
  std::uint32_t receiver_ = kNobody;  // the chosen receiver of the next or running pass
  double receiver_chosen_at_ = 0.0;   // [s]
  bool pass_running_ = false;         // the ball is on its way to receiver_
  double pass_started_at_ = 0.0;      // [s]
  bool in_restart_ = false;           // the last tick was one of our restarts
  double restart_since_ = 0.0;        // [s] when it began
};

}  // namespace susano::scenarios
