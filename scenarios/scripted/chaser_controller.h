// `chaser`: every field robot goes for the ball and kicks it towards the opponent goal; the
// keeper guards its goal. It obeys the referee (halt, stop distance and speed, kickoff and free
// kick positions) so that matches between chasers flow, but plays no tactics at all.
#pragma once

#include <string>

#include "common/controller.h"
#include "scenarios/observed_world.h"
#include "scenarios/scripted/motion.h"

namespace susano::scenarios {

struct ChaserParams {
  double kick_speed = 5.0;            // [m/s] straight kick towards the goal
  double approach_distance = 0.05;    // [m] gap behind the ball before the final approach
  double alignment_tolerance = 0.08;  // [rad] heading error allowed for the final approach
  double lateral_tolerance = 0.03;    // [m] offset from the kick line allowed for the approach
  double stop_distance = 0.8;         // [m] from the ball during STOP (rules: 0.5 from the hull)
  double route_margin = 0.1;          // [m] robots walk round the ball this much inside that
  double stop_speed = 1.2;            // [m/s] during STOP (rules: 1.5)
  double defense_margin = 0.15;       // [m] field robots keep this far out of defense areas
  // Ball placement by the team: carried on the dribbler, gently (the grip holds about 3 m/s^2).
  double placement_speed = 0.8;            // [m/s]
  double placement_braking = 1.5;          // [m/s^2]
  double placement_dribbler_rpm = 5000;    // [rpm]
  double placement_grab_tolerance = 0.03;  // [m] beyond touching that still counts as on the front
  double placement_done_distance = 0.05;   // [m] ball to target (rules: 0.15)
  double placement_clearance = 0.15;       // [m] the placer backs off this far from the ball
  double tick_interval = 0.015;            // [s] between controller ticks (3 x 5 ms)
  MotionLimits motion;
};

class ChaserController : public Controller {
 public:
  explicit ChaserController(TeamColor team, ChaserParams params = {});

  std::string name() const override { return "chaser"; }
  void tick(const Observation& observation, TeamCommand& command) override;

 private:
  RobotCommand kick_ball_towards(const SeenRobot& robot, const Eigen::Vector2d& ball,
                                 const Eigen::Vector2d& aim) const;
  RobotCommand keeper(const SeenRobot& robot) const;
  /// The gentle motion limits of ball placement (placement_speed, placement_braking).
  MotionLimits placement_motion() const;
  RobotCommand place_ball(const SeenRobot& robot, const Eigen::Vector2d& ball,
                          const Eigen::Vector2d& target) const;
  RobotCommand pull_ball(const SeenRobot& robot, const Eigen::Vector2d& ball,
                         const Eigen::Vector2d& target) const;
  Eigen::Vector2d clear_of_placement(const SeenRobot& robot, Eigen::Vector2d target) const;
  Eigen::Vector2d waiting_spot(const Eigen::Vector2d& ball, const Eigen::Vector2d& own_goal,
                               int index) const;
  RobotCommand hold_position(const SeenRobot& robot, Eigen::Vector2d target, double speed) const;

  ObservedWorld world_;
  ChaserParams params_;
};

}  // namespace susano::scenarios
