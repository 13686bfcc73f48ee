#include "scenarios/scripts/robot_script.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"

namespace susano::scenarios {

namespace {

// A kick needs the robot this close [m] beyond touching before the ball counts as kicked...
constexpr double kAtBall = 0.03;
// ... and the ball this far [m] beyond the front afterwards.
constexpr double kClearOfRobot = 0.05;
// A ball that leaves the robot at this fraction of the kick speed was kicked, not pushed.
constexpr double kKickedFraction = 0.5;
// A straight kick with no speed given goes at this speed [m/s].
constexpr double kDefaultKickSpeed = 4.0;
// A dribbled ball this close [m] to the target has arrived.
constexpr double kDribbleArrival = 0.05;

struct NameOf {
  std::string operator()(const HoldAction&) const { return "hold"; }
  std::string operator()(const WaypointsAction&) const { return "waypoints"; }
  std::string operator()(const PathAction&) const { return "path"; }
  std::string operator()(const ChaseBallAction&) const { return "chase_ball"; }
  std::string operator()(const MarkAction&) const { return "mark"; }
  std::string operator()(const KickAction&) const { return "kick"; }
  std::string operator()(const DribbleAction&) const { return "dribble"; }
  std::string operator()(const ReceiveAction&) const { return "receive"; }
};

GlobalVelocity velocity_of(const RobotCommand& c) {
  if (const auto* v = std::get_if<GlobalVelocity>(&c.move)) return *v;
  return {};
}

}  // namespace

std::string action_name(const ActionKind& kind) {
  return std::visit(NameOf{}, kind);
}

ScriptController::ScriptController(TeamColor team, std::vector<RobotScript> scripts,
                                   ScriptParams params)
    : world_(team), scripts_(std::move(scripts)), params_(params) {
  params_.approach.motion = params_.motion;
  params_.approach.defense_margin.reset();
}

const SeenRobot* ScriptController::find_robot(const RobotId& id) const {
  const auto& robots = id.team == world_.own_color() ? world_.own_robots() : world_.opponents();
  for (const SeenRobot& r : robots) {
    if (r.id.id == id.id) return &r;
  }
  return nullptr;
}

void ScriptController::start(const SeenRobot& robot, Progress& progress, std::size_t action) {
  progress.action = action;
  progress.started = world_.time();
  progress.done = false;
  progress.hold_position = robot.position;
  progress.hold_heading = robot.orientation;
  progress.path_index = 0;
  progress.touched_ball = false;
}

void ScriptController::advance(const SeenRobot& robot, const RobotScript& script,
                               Progress& progress) {
  const double now = world_.time();
  // Start every action whose time has come, or that follows a finished one.
  while (true) {
    const std::size_t next = progress.action ? *progress.action + 1 : 0;
    if (next >= script.actions.size()) return;
    const ScriptAction& a = script.actions[next];
    const bool due = a.at ? now >= *a.at : (!progress.action || progress.done);
    if (!due) return;
    start(robot, progress, next);
  }
}

RobotCommand ScriptController::act(const SeenRobot& robot, const ScriptAction& action,
                                   Progress& progress) {
  const double now = world_.time();
  const std::optional<SeenBall>& ball = world_.ball();
  RobotCommand c;
  c.id = robot.id.id;
  const auto hold = [&](const Eigen::Vector2d& target, double heading) {
    c.move = move_to(robot, target, heading, params_.motion);
  };

  if (const auto* h = std::get_if<HoldAction>(&action.kind)) {
    const Eigen::Vector2d target = h->position.value_or(progress.hold_position);
    double heading = h->orientation.value_or(progress.hold_heading);
    if (h->face_ball && ball) heading = angle_of(ball->position - robot.position);
    hold(target, heading);
  } else if (const auto* w = std::get_if<WaypointsAction>(&action.kind)) {
    // The first waypoint not yet due; the speed that gets the robot there on time.
    std::size_t k = 0;
    while (k + 1 < w->waypoints.size() && now >= w->waypoints[k].second) ++k;
    const auto& [target, time] = w->waypoints[k];
    const double distance = (target - robot.position).norm();
    MotionLimits m = params_.motion;
    const double left = time - now;
    if (left > params_.tick_interval) m.max_speed = std::min(m.max_speed, distance / left);
    c.move = move_to(robot, target, robot.orientation, m);
    progress.done =
        k + 1 == w->waypoints.size() && now >= time && distance < params_.arrival_distance;
  } else if (const auto* p = std::get_if<PathAction>(&action.kind)) {
    std::size_t& k = progress.path_index;
    if (k < p->points.size() && (p->points[k] - robot.position).norm() < params_.arrival_distance) {
      ++k;
      if (k == p->points.size() && p->loop) k = 0;
    }
    const bool last = k >= p->points.size();
    const Eigen::Vector2d target = last ? p->points.back() : p->points[k];
    MotionLimits m = params_.motion;
    if (p->speed) m.max_speed = *p->speed;
    const Eigen::Vector2d way = target - robot.position;
    c.move = move_to(robot, target,
                     way.norm() > params_.arrival_distance ? angle_of(way) : robot.orientation, m);
    progress.done = last;
  } else if (const auto* chase = std::get_if<ChaseBallAction>(&action.kind)) {
    if (ball) {
      DribbleLimits d = params_.dribble;
      d.dribbler_rpm = chase->dribbler_rpm;
      c = take_ball(robot, ball->position, params_.motion, d);
      progress.done = holds_ball(robot, ball->position, d, world_.dribbler_contact(robot.id.id));
    }
  } else if (const auto* mark = std::get_if<MarkAction>(&action.kind)) {
    const SeenRobot* marked = find_robot(mark->robot);
    if (marked != nullptr) {
      const Eigen::Vector2d towards = mark->block_ball && ball ? ball->position : world_.own_goal();
      const Eigen::Vector2d line = towards - marked->position;
      const Eigen::Vector2d spot =
          marked->position +
          (line.norm() > 1e-6 ? Eigen::Vector2d(line.normalized()) : line) * mark->distance;
      hold(spot, angle_of(marked->position - robot.position));
    } else {
      hold(progress.hold_position, progress.hold_heading);
    }
  } else if (const auto* kick = std::get_if<KickAction>(&action.kind)) {
    if (ball && !progress.done) {
      const double distance = (kick->target - ball->position).norm();
      double speed = kDefaultKickSpeed;
      if (kick->speed) {
        speed = *kick->speed;
      } else if (kick->chip_angle > 0.0) {
        speed = world_.ball_model().chip_speed_for(distance, to_radians(kick->chip_angle));
      } else if (kick->arrival_speed) {
        speed = world_.ball_model().kick_speed_for(distance, *kick->arrival_speed);
      }
      const double to_ball = (ball->position - robot.position).norm();
      if (to_ball < kBallOnFront + kAtBall) progress.touched_ball = true;
      c = kick_ball_towards(world_.field(), robot, ball->position, kick->target, speed,
                            kick->chip_angle, params_.approach);
      // Kicked, not pushed: the ball leaves at a good part of the kick's speed.
      const double leaving = std::max(params_.kicked_speed, kKickedFraction * speed);
      progress.done = progress.touched_ball && to_ball > kBallOnFront + kClearOfRobot &&
                      ball->velocity.norm() > leaving;
    }
    if (progress.done) hold(robot.position, robot.orientation);
  } else if (const auto* dribble = std::get_if<DribbleAction>(&action.kind)) {
    if (ball) {
      DribbleLimits d = params_.dribble;
      d.speed = dribble->speed;
      d.dribbler_rpm = dribble->dribbler_rpm;
      if (!holds_ball(robot, ball->position, d, world_.dribbler_contact(robot.id.id))) {
        c = take_ball(robot, ball->position, params_.motion, d);
      } else {
        c = carry_ball(robot, dribble->target, progress.last_velocity, params_.tick_interval, d);
      }
      if ((ball->position - dribble->target).norm() < kDribbleArrival) progress.done = true;
      if (progress.done) {
        // There: stop as gently as the grip allows, the ball still on the dribbler.
        c = carry_ball(robot, robot.position + unit_vector(robot.orientation) * kBallOnFront,
                       progress.last_velocity, params_.tick_interval, d);
      }
    }
  } else if (const auto* receive = std::get_if<ReceiveAction>(&action.kind)) {
    if (ball) {
      c = receive_ball(robot, *ball, params_.motion, receive->dribbler_rpm);
      DribbleLimits d = params_.dribble;
      if (holds_ball(robot, ball->position, d, world_.dribbler_contact(robot.id.id))) {
        progress.done = true;
      }
      if (progress.done) {
        c.move = GlobalVelocity{};
        c.dribbler_speed = receive->dribbler_rpm;
      }
    }
  }
  return c;
}

void ScriptController::tick(const Observation& observation, TeamCommand& command) {
  world_.update(observation);
  command.annotations.strategy = "script";
  for (const RobotScript& script : scripts_) {
    const auto robot = std::find_if(world_.own_robots().begin(), world_.own_robots().end(),
                                    [&](const SeenRobot& r) { return r.id.id == script.id; });
    if (robot == world_.own_robots().end() || script.id > kMaxRobotId) continue;
    Progress& progress = progress_[script.id];
    advance(*robot, script, progress);
    RobotCommand c;
    if (!progress.action) {
      // Before the first action: stay.
      c.id = script.id;
      c.move = GlobalVelocity{};
    } else {
      c = act(*robot, script.actions[*progress.action], progress);
      RobotAnnotation note;
      note.id = script.id;
      note.tactic = action_name(script.actions[*progress.action].kind);
      command.annotations.robots.push_back(note);
    }
    if (std::holds_alternative<std::monostate>(c.move)) c.move = GlobalVelocity{};
    progress.last_velocity = velocity_of(c);
    command.robots.push_back(c);
  }
}

}  // namespace susano::scenarios
