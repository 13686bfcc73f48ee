#include "ai/plays/trap_play.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ai/plays/ball_contact.h"

namespace susano::ai {

namespace {

constexpr std::string_view kTrapName = "Trap";

/// [s] the tick length assumed before two updates have been seen (the match's 66.7 Hz).
constexpr double kDefaultTick = 0.015;
/// [s] a longer gap between updates is not one tick (the play was not run): use kDefaultTick.
constexpr double kMaxTick = 0.05;
/// [m/s] an average speed of a robot going for a slow ball, to predict where it will be.
constexpr double kCollectSpeed = 1.0;
/// [s] cap of that prediction.
constexpr double kMaxCollectLead = 1.0;
/// [m/s] the speed cap when braking with the ball never goes below this (a cap of 0 would stop
/// the robot short of the point the brake aims at).
constexpr double kMinBrakeCap = 0.05;
/// [m] tiny vectors have no direction.
constexpr double kMinDirection = 1e-6;

/// Distance [m] along the ray from `origin` in `direction` (unit) to the boundary of `rect`
/// (origin inside; 0 when outside).
double distance_to_leave(const Rect& rect, const Vec2& origin, const Vec2& direction) {
  if (!rect.contains(origin)) return 0.0;
  double t = std::numeric_limits<double>::infinity();
  if (direction.x() > 0.0) t = std::min(t, (rect.max.x() - origin.x()) / direction.x());
  if (direction.x() < 0.0) t = std::min(t, (rect.min.x() - origin.x()) / direction.x());
  if (direction.y() > 0.0) t = std::min(t, (rect.max.y() - origin.y()) / direction.y());
  if (direction.y() < 0.0) t = std::min(t, (rect.min.y() - origin.y()) / direction.y());
  return t;
}

/// The trap's command with the dribbler at `dribbler_speed` [rpm] and the context's
/// constraints, standing where the robot is.
PlayCommand base_command(const PlayContext& context, double dribbler_speed) {
  PlayCommand command;
  command.play = kTrapName;
  command.dribbler_speed = dribbler_speed;
  command.move.constraints = context.constraints;
  command.move.target = context.robot.position;
  command.move.orientation = context.robot.orientation;
  return command;
}

}  // namespace

void TrapPlay::reset() {
  target_.reset();
  status_ = PlayStatus::kRunning;
  held_ticks_ = 0;
  ball_came_ = false;
  giving_way_ = false;
  last_time_ = -1.0;
  dt_ = 0.0;
}

PlayCommand TrapPlay::hold(const PlayContext& context) const {
  const TrackedRobot& robot = context.robot;
  PlayCommand command;
  command.play = kTrapName;
  command.dribbler_speed = params_.dribbler_speed;
  command.move.constraints = context.constraints;
  command.move.constraints.avoid_ball = false;
  command.move.orientation = robot.orientation;
  // Brake at brake_fraction of the pull: aim at where that brake stops the robot and cap its
  // speed a little lower every tick, so that the navigation cannot brake harder.
  const double a = params_.brake_fraction * context.specs.dribbler.max_pull_acceleration;
  const double speed = robot.velocity.norm();
  command.move.target = robot.position + robot.velocity * (speed / (2.0 * a));
  const double cap = std::max(speed - a * dt_, kMinBrakeCap);
  const double limit = cap + params_.speed_cap_margin;
  command.move.constraints.max_speed =
      context.constraints.max_speed ? std::min(*context.constraints.max_speed, limit) : limit;
  return command;
}

PlayCommand TrapPlay::collect(const PlayContext& context) const {
  const TrackedRobot& robot = context.robot;
  const RobotSpecs& specs = context.specs;
  const double arm = specs.center_to_dribbler + context.world.field.ball_radius;
  const double lead = std::min(
      (context.world.ball.position - robot.position).norm() / kCollectSpeed, kMaxCollectLead);
  const PredictedBall predicted = context.ball.at(lead);
  const Vec2 to_ball = predicted.position - robot.position;
  const Vec2 dir =
      to_ball.norm() > kMinDirection ? Vec2(to_ball.normalized()) : unit_vector(robot.orientation);
  const double heading = angle_of(dir);
  PlayCommand command;
  command.play = kTrapName;
  command.dribbler_speed = params_.dribbler_speed;
  command.move.constraints = context.constraints;
  command.move.orientation = heading;
  command.move.arrival_velocity = predicted.velocity;
  if (std::abs(angle_difference(heading, robot.orientation)) > params_.collect_heading_tolerance) {
    // Turn first, clear of the ball.
    command.move.target = predicted.position - (arm + params_.collect_standoff) * dir;
    command.move.constraints.avoid_ball = true;
  } else {
    command.move.target = predicted.position - (arm - params_.collect_depth) * dir;
    command.move.constraints.avoid_ball = false;
  }
  return command;
}

PlayCommand TrapPlay::intercept(const PlayContext& context) {
  const TrackedRobot& robot = context.robot;
  const RobotSpecs& specs = context.specs;
  const BallTrajectory& ball = context.ball;
  const double arm = specs.center_to_dribbler + context.world.field.ball_radius;
  const Vec2 u = ball.direction();
  const double min_slack = params_.interception.min_slack;

  // Interception is computed for the robot's front as it will stand (facing the ball): the
  // centre then goes to the point plus arm along the path.
  const Vec2 front = robot.position - arm * u;
  Interception chosen;
  if (giving_way_ && target_ && ball.distance_along(target_->point) > 0.0 &&
      ball.path_offset(target_->point) < params_.hysteresis.max_path_offset) {
    // The ball is about to arrive: keep the point (projected onto the path).
    chosen = interception_at(ball, ball.distance_along(target_->point), front, robot.velocity,
                             specs.limits, min_slack);
  } else {
    giving_way_ = false;
    // The nearest point of the path, when the robot gets there in time (a sideways step, the
    // ball met head-on); else the earliest reachable one.
    const double max_distance =
        distance_to_leave(context.world.field.field_with_lines(), ball.position(), u);
    const double nearest = ball.distance_along(front);
    Interception candidate;
    bool have = false;
    if (nearest > 0.0 && nearest < std::min(ball.stop_distance(), max_distance)) {
      candidate = interception_at(ball, nearest, front, robot.velocity, specs.limits, min_slack);
      have = candidate.kind == InterceptionKind::kBeforeBall;
    }
    if (!have) {
      candidate = find_interception(ball, front, robot.velocity, specs.limits, params_.interception,
                                    max_distance);
    }
    std::optional<Vec2> previous;
    if (target_) previous = target_->point;
    chosen = keep_or_replace(candidate, previous, ball, front, robot.velocity, specs.limits,
                             min_slack, params_.hysteresis);
    // In place with the ball close: commit to the point (its slack shrinks as the ball comes,
    // which must not move it).
    const bool in_place =
        (robot.position - (chosen.point + arm * u)).norm() < params_.commit_distance;
    if (in_place && chosen.kind == InterceptionKind::kBeforeBall &&
        chosen.ball_time < params_.commit_time) {
      giving_way_ = true;
    }
  }
  target_ = chosen;
  status_ = chosen.kind == InterceptionKind::kPathEnd ? PlayStatus::kFailed : PlayStatus::kRunning;

  PlayCommand command;
  command.play = kTrapName;
  command.dribbler_speed = params_.dribbler_speed;
  command.move.constraints = context.constraints;
  command.move.constraints.avoid_ball = false;
  // Face the ball coming along u, the front on the point.
  command.move.orientation = angle_of(-u);
  const Vec2 centre = chosen.point + arm * u;
  command.move.target = centre;
  const double ball_time = chosen.ball_time;
  if (giving_way_ && chosen.kind != InterceptionKind::kStopPoint &&
      ball_time < params_.give_way_time) {
    // Give way: move along with the ball at give_way_fraction of its speed when it arrives,
    // so that it meets the roller slowly.
    const double arriving = ball.at(ball_time).velocity.norm();
    const double v = params_.give_way_fraction * arriving;
    command.move.target = centre + (v * params_.give_way_time) * u;
    command.move.arrival_velocity = v * u;
  }
  return command;
}

PlayCommand TrapPlay::update(const PlayContext& context, std::optional<Vec2> receive_point) {
  const double now = context.world.time;
  dt_ = (last_time_ >= 0.0 && now - last_time_ > 0.0 && now - last_time_ <= kMaxTick)
            ? now - last_time_
            : kDefaultTick;
  last_time_ = now;

  const TrackedBall& ball = context.world.ball;
  const TrackedRobot& robot = context.robot;
  const double ball_radius = context.world.field.ball_radius;
  BallContactParams contact;
  contact.max_forward = params_.hold_distance;
  contact.max_relative_speed = params_.hold_speed;
  const bool on = ball_on_dribbler(robot, ball, context.specs, ball_radius, contact);
  held_ticks_ = on ? held_ticks_ + 1 : 0;
  if (held_ticks_ > 0) {
    giving_way_ = false;
    status_ = held_ticks_ >= params_.hold_ticks ? PlayStatus::kDone : PlayStatus::kRunning;
    return hold(context);
  }
  status_ = PlayStatus::kRunning;

  if (!ball.visible) {
    // Wait where the pass is aimed, or where the robot is.
    PlayCommand command = base_command(context, params_.dribbler_speed);
    command.move.target = receive_point.value_or(robot.position);
    command.move.orientation = robot.orientation;
    return command;
  }
  if (ball.flying) {
    // Meet it where it lands, facing it.
    PlayCommand command = base_command(context, params_.dribbler_speed);
    const Vec2 from = ball.landing_point - ball.position;
    const Vec2 u = from.norm() > kMinDirection ? Vec2(from.normalized())
                                               : unit_vector(robot.orientation + kPi);
    const double arm = context.specs.center_to_dribbler + ball_radius;
    command.move.target = ball.landing_point + arm * u;
    command.move.orientation = angle_of(-u);
    command.move.constraints.avoid_ball = true;
    return command;
  }

  const BallTrajectory& trajectory = context.ball;
  const double speed = ball.velocity.norm();
  const bool moving = speed >= params_.slow_ball_speed;
  const bool towards_robot = moving && trajectory.distance_along(robot.position) > 0.0;
  const bool towards_receiver =
      !receive_point || trajectory.path_offset(*receive_point) < params_.receive_radius;
  if (towards_robot && towards_receiver) ball_came_ = true;

  if (receive_point && !ball_came_) {
    // The pass is not on its way yet: wait at the receive point facing the ball.
    target_.reset();
    PlayCommand command = base_command(context, params_.dribbler_speed);
    command.move.target = *receive_point;
    const Vec2 to_ball = ball.position - *receive_point;
    command.move.orientation =
        to_ball.norm() > kMinDirection ? angle_of(to_ball) : robot.orientation;
    return command;
  }
  if (!moving) {
    target_.reset();
    giving_way_ = false;
    return collect(context);
  }
  return intercept(context);
}

}  // namespace susano::ai
