// Per-robot scripts of scenario files: a team without a controller whose robots each follow a
// list of actions (hold, waypoints at times, a path, chase the ball, mark a robot, kick or chip
// towards a point, dribble to a point, receive a pass). Scripts see only the Observation and
// ignore the referee: they do exactly what the file says.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "common/controller.h"
#include "scenarios/observed_world.h"
#include "scenarios/scripted/motion.h"
#include "scenarios/scripted/skills.h"

namespace susano::scenarios {

/// Stay at `position` (default: where the robot is when the action starts), facing
/// `orientation` [rad] (default: its heading then) or the ball. Never done.
struct HoldAction {
  std::optional<Eigen::Vector2d> position;  // [m]
  std::optional<double> orientation;        // [rad]
  bool face_ball = false;
};
/// Be at each position by its time [s], then hold the last. Done at the last one.
struct WaypointsAction {
  std::vector<std::pair<Eigen::Vector2d, double>> waypoints;  // [m], [s]
};
/// Drive through the points in order at `speed` [m/s] (default: top speed). Done at the last.
struct PathAction {
  std::vector<Eigen::Vector2d> points;  // [m]
  std::optional<double> speed;          // [m/s]
  bool loop = false;                    // start again at the first point (never done)
};
/// Take the ball onto the dribbler. Done once it is held.
struct ChaseBallAction {
  double dribbler_rpm = 5000;  // [rpm]
};
/// Stand `distance` [m] from `robot`, on the line to our goal (or to the ball). Never done.
struct MarkAction {
  RobotId robot;
  double distance = 0.4;  // [m]
  bool block_ball = false;
};
/// Kick the ball towards `target` [m]: at `speed`, or arriving with `arrival_speed`, or as a chip
/// at `chip_angle` [degree] that first lands at the target. Done once the ball has left.
struct KickAction {
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  std::optional<double> speed;          // [m/s] 3D
  std::optional<double> arrival_speed;  // [m/s]
  double chip_angle = 0.0;              // [degree]; 0: straight
};
/// Take the ball and carry it to `target` [m] at most at `speed` [m/s]. Done when it is there.
struct DribbleAction {
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  double speed = 1.0;          // [m/s]
  double dribbler_rpm = 5000;  // [rpm]
};
/// Step onto the ball's path and stop it with the dribbler. Done once it is held.
struct ReceiveAction {
  double dribbler_rpm = 3000;  // [rpm]
};

using ActionKind = std::variant<HoldAction, WaypointsAction, PathAction, ChaseBallAction,
                                MarkAction, KickAction, DribbleAction, ReceiveAction>;
/// The action's name as scenario files write it ("hold", "kick", ...).
std::string action_name(const ActionKind& kind);

struct ScriptAction {
  std::optional<double> at;  // [s] start time; nullopt: when the action before is done
  ActionKind kind;
};

struct RobotScript {
  std::uint32_t id = 0;
  std::vector<ScriptAction> actions;
};

struct ScriptParams {
  MotionLimits motion = [] {
    MotionLimits m;
    m.max_speed = 3.0;  // [m/s] the default robot specs' top speed
    m.braking = 3.0;    // [m/s^2]
    return m;
  }();
  KickApproach approach;  // may enter defense areas (a script may be a keeper)
  DribbleLimits dribble;
  double arrival_distance = 0.05;  // [m] a waypoint or path point this close counts as reached
  double tick_interval = 0.015;    // [s] between controller ticks (3 x 5 ms)
  /// [m/s] a ball faster than this and clear of the robot has been kicked
  double kicked_speed = 0.5;
};

class ScriptController : public Controller {
 public:
  ScriptController(TeamColor team, std::vector<RobotScript> scripts, ScriptParams params = {});

  std::string name() const override { return "script"; }
  void tick(const Observation& observation, TeamCommand& command) override;

 private:
  /// Where a robot is in its script.
  struct Progress {
    std::optional<std::size_t> action;  // the running action (nullopt: not started)
    double started = 0.0;               // [s] when it started
    bool done = false;
    Eigen::Vector2d hold_position = Eigen::Vector2d::Zero();
    double hold_heading = 0.0;
    std::size_t path_index = 0;
    bool touched_ball = false;  // kick: the robot has been at the ball
    GlobalVelocity last_velocity;
  };

  void advance(const SeenRobot& robot, const RobotScript& script, Progress& progress);
  void start(const SeenRobot& robot, Progress& progress, std::size_t action);
  RobotCommand act(const SeenRobot& robot, const ScriptAction& action, Progress& progress);
  const SeenRobot* find_robot(const RobotId& id) const;

  ObservedWorld world_;
  std::vector<RobotScript> scripts_;
  ScriptParams params_;
  std::array<Progress, kMaxRobotId + 1> progress_{};
};

}  // namespace susano::scenarios
