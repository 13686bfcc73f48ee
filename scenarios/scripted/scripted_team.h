// What every scripted opponent shares: it obeys the referee (HALT, STOP speed and distance,
// kickoff, free kick and penalty positions, ball placement) and keeps a keeper on its goal line.
// A scripted team says only what its field robots do in running play and how it takes a restart.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/controller.h"
#include "scenarios/observed_world.h"
#include "scenarios/scripted/motion.h"
#include "scenarios/scripted/skills.h"

namespace susano::scenarios {

struct ScriptedTeamParams {
  double kick_speed = 5.0;            // [m/s] straight kick towards the goal (restarts, clears)
  double approach_distance = 0.05;    // [m] gap behind the ball before the final approach
  double max_lateral_speed = 0.15;    // [m/s] across the kick line, for the final approach
  double own_speed_gain = 1.5;        // [1] a kick is softened by this times the robot's speed
  double strike_speed = 0.8;          // [m/s] through a ball at rest, at most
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
  // After our kickoff or free kick the kicker keeps off the ball until another robot touched it
  // (rules 8.2, double touch): it stands this far [m] from the ball, and a robot whose hull is
  // this close [m] to the ball (vision noise included) counts as touching it.
  double kicker_keep_off = 0.35;
  double touch_margin = 0.02;
  MotionLimits motion;
};

class ScriptedTeam : public Controller {
 public:
  /// Updates the picture of the world, then commands every robot: the keeper by keeper(), the
  /// field robots by the referee's situation, and in running play by play_robot().
  void tick(const Observation& observation, TeamCommand& command) final;

 protected:
  ScriptedTeam(TeamColor team, ScriptedTeamParams params);

  /// Called once per tick of running play before play_robot(), with the field robots (all own
  /// robots but the keeper, ordered by id): room for assignments that span robots.
  virtual void plan(std::span<const SeenRobot* const> field_robots) { (void)field_robots; }
  /// One field robot's command in running play.
  virtual RobotCommand play_robot(const SeenRobot& robot) = 0;
  /// The taker's command at our kickoff, free kick or penalty (default: kick towards the goal).
  virtual RobotCommand take_restart(const SeenRobot& taker);
  /// Where a robot that does not take our free kick waits for it (default: `waiting`, a spot
  /// round the ball on our side).
  virtual RobotCommand support_restart(const SeenRobot& robot, const Eigen::Vector2d& waiting);
  /// False for the kicker of our last kickoff or free kick until another robot touched the ball
  /// (rules 8.2): such a robot is not given to plan() or play_robot() but kept off the ball.
  bool may_touch_ball(std::uint32_t id) const { return id != kicker_; }
  /// Where a field robot waits for the opponent's free kick (default: `waiting`, a spot round
  /// the ball on our side, at the STOP distance).
  virtual RobotCommand defend_restart(const SeenRobot& robot, const Eigen::Vector2d& waiting);
  /// The strategy name to annotate ("chaser", "wall", ...).
  virtual std::string strategy() const { return name(); }

  const ObservedWorld& world() const { return world_; }
  const ScriptedTeamParams& team_params() const { return params_; }

  /// Gets behind the ball on the line to `aim` and drives through it with the kicker armed at
  /// `speed` [m/s] (3D) and `angle` [degree] above the ground (0: straight, 45: a chip).
  RobotCommand kick_ball_towards(const SeenRobot& robot, const Eigen::Vector2d& ball,
                                 const Eigen::Vector2d& aim, double speed,
                                 double angle = 0.0) const;
  /// The team's kick line-up (tolerances, motion, defense-area margin) for kick_ball_towards().
  KickApproach kick_approach() const;
  /// Goes to `target` facing `heading` [rad] in running play, outside both defense areas.
  RobotCommand go_to(const SeenRobot& robot, Eigen::Vector2d target, double heading) const;
  /// Goes to `target` [m] at most at `speed` [m/s] facing the ball, inside the field and, out of
  /// running play, round the ball at the STOP distance.
  RobotCommand hold_position(const SeenRobot& robot, Eigen::Vector2d target, double speed) const;
  /// The keeper: on its goal line between the posts, level with the ball; it clears a slow ball in
  /// its defense area.
  RobotCommand keeper(const SeenRobot& robot) const;

 private:
  void decide(TeamCommand& command);
  void track_kicker(const SeenRobot* taker);
  /// Where to head for on the way to `target` so as to walk round the nearest robot in the way.
  Eigen::Vector2d avoid_robots(const SeenRobot& robot, const Eigen::Vector2d& target) const;
  RobotCommand keep_off_ball(const SeenRobot& robot) const;
  RobotCommand place_ball(const SeenRobot& robot, const Eigen::Vector2d& ball,
                          const Eigen::Vector2d& target) const;
  RobotCommand pull_ball(const SeenRobot& robot, const Eigen::Vector2d& ball,
                         const Eigen::Vector2d& target) const;
  Eigen::Vector2d clear_of_placement(const SeenRobot& robot, Eigen::Vector2d target) const;
  Eigen::Vector2d waiting_spot(const Eigen::Vector2d& ball, const Eigen::Vector2d& own_goal,
                               int index) const;

  ObservedWorld world_;
  ScriptedTeamParams params_;
  std::vector<const SeenRobot*> field_robots_;                  // scratch, reused every tick
  std::array<GlobalVelocity, kMaxRobotId + 1> last_command_{};  // per robot id, last tick
  /// Where go_to sent each robot this tick, for the annotations (mutable: go_to is a query).
  mutable std::array<std::optional<Eigen::Vector2d>, kMaxRobotId + 1> targets_{};
  static constexpr std::uint32_t kNoRobot = kMaxRobotId + 1;
  GameSituation previous_situation_ = GameSituation::kHalt;
  std::uint32_t restart_taker_ = kNoRobot;  // who took our kickoff or free kick last tick
  std::uint32_t kicker_ = kNoRobot;         // who must not touch the ball again yet
  std::uint32_t taker_ = kNoRobot;          // who takes our restarts (nearest the ball)
  Eigen::Vector2d last_ball_velocity_ = Eigen::Vector2d::Zero();  // [m/s] at the last tick
};

/// A velocity command for robot `id`.
RobotCommand velocity_command(std::uint32_t id, const GlobalVelocity& v);

}  // namespace susano::scenarios
