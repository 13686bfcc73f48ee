#include "ai/plays/dribble_play.h"

#include <algorithm>
#include <cmath>

#include "ai/plays/ball_contact.h"

namespace susano::ai {

namespace {

constexpr std::string_view kDribbleName = "Dribble";

/// [s] the tick length assumed before two updates have been seen (the match's 66.7 Hz).
constexpr double kDefaultTick = 0.015;
/// [s] a longer gap between updates is not one tick (the play was not run): use kDefaultTick.
constexpr double kMaxTick = 0.05;
/// [m/s] the carrying speed cap never goes below this near the point (a cap of 0 would stop
/// the robot short of it).
constexpr double kMinCarryCap = 0.05;
/// [m] tiny vectors have no direction.
constexpr double kMinDirection = 1e-6;
/// [m] the robot lines up within this of its standoff point before driving onto the ball.
constexpr double kLineUpDistance = 0.04;
/// Once driving onto the ball, it keeps going while within this multiple of the line-up
/// tolerances (no flicker between lining up and taking the ball on noise).
constexpr double kGrabHysteresis = 2.0;
/// [m] a ball pulled away from a wall is aimed this far beyond wall_clearance.
constexpr double kWallExtra = 0.05;
/// [rad] with no room behind the ball, the approach direction turns in these steps ...
constexpr double kApproachStep = 0.26;
/// ... at most this many (a right angle) before the robot faces the wall instead.
constexpr int kApproachSteps = 6;
/// [m] the room behind the ball the last approach direction may lack, and any other must have
/// beyond it (a few times the vision's noise on a ball).
constexpr double kApproachHysteresis = 0.01;
/// [m] the robot backs away this far beyond release_distance (it stops short by its arrival
/// tolerance and the vision's noise).
constexpr double kReleaseExtra = 0.03;

/// Brake to rest where the robot is.
PlayCommand stop_command(const PlayContext& context) {
  PlayCommand command;
  command.play = kDribbleName;
  command.motion = PlayMotion::kStop;
  command.move.constraints = context.constraints;
  command.move.target = context.robot.position;
  command.move.orientation = context.robot.orientation;
  return command;
}

}  // namespace

void DribblePlay::reset() {
  status_ = PlayStatus::kRunning;
  phase_ = Phase::kGrab;
  on_ticks_ = 0;
  off_ticks_ = 0;
  grab_ticks_ = 0;
  seen_ = false;
  last_seen_ = TrackedBall{};
  stall_anchor_ = Vec2::Zero();
  stall_since_ = 0.0;
  approaching_ = false;
  has_approach_ = false;
  approach_ = Vec2::Zero();
  heading_ = 0.0;
  cap_ = 0.0;
  released_at_ = 0.0;
  last_time_ = -1.0;
  dt_ = 0.0;
}

std::optional<double> DribblePlay::speed_cap(const PlayContext& context, double limit) const {
  const double cap = limit + params_.speed_cap_margin;
  if (context.constraints.max_speed) return std::min(*context.constraints.max_speed, cap);
  return cap;
}

PlayCommand DribblePlay::grab(const PlayContext& context, const TrackedBall& ball,
                              const Vec2& point) {
  const TrackedRobot& robot = context.robot;
  const RobotSpecs& specs = context.specs;
  const FieldGeometry& field = context.world.field;
  const double arm = specs.center_to_dribbler + field.ball_radius;
  const Rect area = field.playing_area();

  // Take the ball facing the point, from behind it; a ball too close to a wall for the robot
  // to get behind it is taken facing the wall (or the corner) and pulled out backwards.
  const double wall_distance = -area.signed_distance(ball.position);
  Vec2 d = point - ball.position;
  if (d.norm() < params_.placed_tolerance) d = ball.position - robot.position;
  if (d.norm() < kMinDirection) d = unit_vector(robot.orientation);
  d.normalize();
  const bool near_wall = wall_distance < params_.wall_clearance;
  // Room to line up behind the ball in direction `dir`: inside the walls and clear of both
  // goals (a ball behind the goal line next to a goal).
  // The last tick's direction needs a little less room, any other a little more: a ball near
  // a wall, whose room for a direction comes and goes with the vision's noise, would otherwise
  // switch the approach every few ticks and the robot never lines up.
  const auto clearance_for = [&](const Vec2& dir) {
    const double clearance = specs.radius + params_.grab_standoff;
    if (!has_approach_) return clearance;
    return dir.dot(approach_) > std::cos(0.5 * kApproachStep) ? clearance - kApproachHysteresis
                                                               : clearance + kApproachHysteresis;
  };
  const auto room_behind = [&](const Vec2& dir) {
    const double clearance = clearance_for(dir);
    const Vec2 standoff_point = ball.position - (arm + params_.grab_standoff) * dir;
    if (!area.contains(standoff_point, -clearance)) return false;
    for (int side : {-1, 1}) {
      if (field.goal(side).signed_distance(standoff_point) - field.goal_wall_thickness <
          clearance) {
        return false;
      }
    }
    return true;
  };
  if (!room_behind(d)) {
    // The nearest direction with room, turning away from the point by up to a right angle
    // (the carry turns towards the point on the way).
    for (int k = 1; k <= kApproachSteps; ++k) {
      const Vec2 left = rotate(d, k * kApproachStep);
      const Vec2 right = rotate(d, -k * kApproachStep);
      if (room_behind(left)) {
        d = left;
        break;
      }
      if (room_behind(right)) {
        d = right;
        break;
      }
    }
  }
  if (!room_behind(d)) {
    // No room behind the ball: face the nearest wall (or the corner) instead. The direction is
    // taken to where the ball would have room to be taken from behind, which is defined also
    // for a ball farther than wall_clearance from the wall.
    const double room = arm + params_.grab_standoff + specs.radius + params_.grab_standoff;
    const Vec2 inside = area.clamp_inside(ball.position, room);
    const Vec2 towards_wall = ball.position - inside;
    if (towards_wall.norm() > kMinDirection) d = towards_wall.normalized();
  }
  approach_ = d;
  has_approach_ = true;
  const double heading = angle_of(d);
  const Vec2 rel = robot.position - ball.position;
  const double lateral = std::abs(rel.dot(perpendicular(d)));
  const double heading_error = std::abs(angle_difference(heading, robot.orientation));
  const Vec2 standoff = ball.position - (arm + params_.grab_standoff) * d;

  const double slack = approaching_ ? kGrabHysteresis : 1.0;
  const bool lined_up = lateral < slack * params_.grab_lateral_tolerance &&
                        heading_error < slack * params_.grab_heading_tolerance && rel.dot(d) < 0.0;
  approaching_ = lined_up && (approaching_ || (robot.position - standoff).norm() < kLineUpDistance);

  PlayCommand command;
  command.play = kDribbleName;
  command.dribbler_speed = params_.dribbler_speed;
  command.move.constraints = context.constraints;
  command.move.orientation = heading;
  // At a wall the robot has to go where the navigation's wall margin would not let it.
  if (near_wall) command.move.constraints.field_bound = FieldBound::kNone;
  if (approaching_) {
    command.move.target = ball.position - (arm - params_.grab_depth) * d;
    command.move.constraints.avoid_ball = false;
    command.move.constraints.max_speed = speed_cap(context, params_.grab_speed);
  } else {
    // Lining up, the dribbler is off: a robot that still touches the ball would drag it along.
    command.move.target = standoff;
    command.move.constraints.avoid_ball = true;
    command.dribbler_speed = 0.0;
  }
  return command;
}

PlayCommand DribblePlay::carry(const PlayContext& context, const TrackedBall& ball,
                               const Vec2& point, double orientation) {
  const TrackedRobot& robot = context.robot;
  const RobotSpecs& specs = context.specs;
  const FieldGeometry& field = context.world.field;
  const double arm = specs.center_to_dribbler + field.ball_radius;
  const Rect area = field.playing_area();
  const double a = params_.acceleration_fraction * specs.dribbler.max_pull_acceleration;

  PlayCommand command;
  command.play = kDribbleName;
  command.dribbler_speed = params_.dribbler_speed;
  command.move.constraints = context.constraints;
  command.move.constraints.avoid_ball = false;

  Vec2 target;
  if (-area.signed_distance(ball.position) < params_.wall_clearance) {
    // Out from the wall first, backwards and without turning.
    command.move.constraints.field_bound = FieldBound::kNone;
    const Vec2 out = area.clamp_inside(ball.position, params_.wall_clearance + kWallExtra);
    target = out - arm * unit_vector(heading_);
  } else {
    // Turn gently towards the final heading on the way (the envelope's bound on an arc); a
    // short way back (a ball taken facing a wall) is carried backwards without turning.
    const Vec2 to_point = point - ball.position;
    const bool backwards = to_point.norm() < params_.backward_carry_distance &&
                           to_point.dot(unit_vector(heading_)) < 0.0;
    const double turn = backwards ? 0.0 : angle_difference(orientation, heading_);
    const double step = params_.max_turn_rate * dt_;
    heading_ = normalize_angle(heading_ + std::clamp(turn, -step, step));
    target = point - arm * unit_vector(heading_);
  }
  // Speed up and brake within the share of the pull: the cap rises by a dt per tick and falls
  // along sqrt(2 a d) towards the point, so that the navigation cannot go harder.
  const double remaining = (target - robot.position).norm();
  cap_ = std::min({cap_ + a * dt_, std::sqrt(2.0 * a * remaining), params_.max_speed});
  cap_ = std::max(cap_, kMinCarryCap);
  command.move.constraints.max_speed = speed_cap(context, cap_);
  command.move.target = target;
  command.move.orientation = heading_;
  return command;
}

PlayCommand DribblePlay::release(const PlayContext& context, const TrackedBall& ball) const {
  const TrackedRobot& robot = context.robot;
  const double arm = context.specs.center_to_dribbler + context.world.field.ball_radius;
  PlayCommand command;
  command.play = kDribbleName;
  command.dribbler_speed = 0.0;
  command.move.constraints = context.constraints;
  command.move.constraints.avoid_ball = false;
  command.move.constraints.field_bound = FieldBound::kNone;
  command.move.orientation = robot.orientation;
  if (context.world.time - released_at_ < params_.release_wait) {
    command.move.target = robot.position;
    return command;
  }
  command.move.target = ball.position - (arm + params_.release_distance + kReleaseExtra) *
                                            unit_vector(robot.orientation);
  command.move.constraints.max_speed = speed_cap(context, params_.release_speed);
  return command;
}

PlayCommand DribblePlay::update(const PlayContext& context, const Vec2& point, double orientation) {
  const double now = context.world.time;
  dt_ = (last_time_ >= 0.0 && now - last_time_ > 0.0 && now - last_time_ <= kMaxTick)
            ? now - last_time_
            : kDefaultTick;
  last_time_ = now;

  const TrackedRobot& robot = context.robot;
  const RobotSpecs& specs = context.specs;
  const double ball_radius = context.world.field.ball_radius;
  // Carried, the ball is often hidden from the cameras by the robot (the tracker then loses it
  // after a while): a ball not seen, or hidden, while carrying is taken to be on the front.
  TrackedBall ball = context.world.ball;
  if (phase_ == Phase::kCarry && (!ball.visible || ball.occluded)) {
    ball.position = hold_point(robot, specs, ball_radius);
    ball.velocity = robot.velocity;
    ball.visible = true;
    ball.occluded = true;
  }
  // Driving onto it, a ball the tracker stops seeing (it forgets a hidden ball after
  // max_occlusion, while the robot holds it against a wall) is where it was last seen.
  if (phase_ == Phase::kGrab && approaching_ && !ball.visible && seen_) ball = last_seen_;
  // Letting go, a ball hidden behind the robot (carried backwards, it lies between the robot
  // and a camera's line of sight) stays where it was left: back away from there.
  if (phase_ == Phase::kRelease && !ball.visible && seen_) ball = last_seen_;
  if (ball.visible) {
    last_seen_ = ball;
    seen_ = true;
  }
  // The robot stalled: it has not moved for a while although driving onto the ball (the
  // tracker's velocity of our robots follows the commands, so it does not show a stall).
  if ((robot.position - stall_anchor_).norm() > params_.stall_distance) {
    stall_anchor_ = robot.position;
    stall_since_ = now;
  }
  const bool stalled = now - stall_since_ >= params_.stall_time;
  const bool on = ball_on_dribbler(robot, ball, specs, ball_radius);
  on_ticks_ = on ? on_ticks_ + 1 : 0;
  off_ticks_ = on ? 0 : off_ticks_ + 1;
  const double ball_error = (ball.position - point).norm();
  const bool ball_placed =
      ball_error <= params_.placed_tolerance && ball.velocity.norm() < params_.settle_speed;
  const BallOnFront front = ball_on_front(robot, ball, specs, ball_radius);
  const bool clear = front.forward >= params_.release_distance ||
                     (ball.position - robot.position).norm() >=
                         specs.radius + ball_radius + params_.release_distance;

  if (phase_ == Phase::kDone) return stop_command(context);
  if (!ball.visible) {
    status_ = PlayStatus::kRunning;
    return stop_command(context);
  }
  if (!on && phase_ != Phase::kRelease && ball.velocity.norm() > params_.lost_ball_speed) {
    status_ = PlayStatus::kFailed;
    phase_ = Phase::kGrab;
    return stop_command(context);
  }
  status_ = PlayStatus::kRunning;

  if (phase_ == Phase::kGrab) {
    if (ball_placed && clear && !on) {
      phase_ = Phase::kDone;
      status_ = PlayStatus::kDone;
      return stop_command(context);
    }
    if (ball_placed && !approaching_) {
      // The ball lies on the point (the carry lost it there, or it was let go a little early):
      // back off from it, dribbler off and around it, rather than take it again.
      PlayCommand command = grab(context, ball, point);
      Vec2 away = robot.position - ball.position;
      if (away.norm() < kMinDirection) away = -unit_vector(robot.orientation);
      const double arm = specs.center_to_dribbler + ball_radius;
      command.move.target =
          ball.position + (arm + params_.release_distance + kReleaseExtra) * away.normalized();
      command.move.orientation = angle_of(-away);
      command.move.constraints.avoid_ball = true;
      command.move.constraints.max_speed = speed_cap(context, params_.release_speed);
      command.dribbler_speed = 0.0;
      approaching_ = false;
      return command;
    }
    // Taken: on the front while driving onto it, and either pressed in or the robot stopped
    // against it (near a wall the vision's offsets leave a centimetre or two of doubt).
    const bool taken = on && approaching_ && (front.forward < params_.grab_forward || stalled);
    grab_ticks_ = taken ? grab_ticks_ + 1 : 0;
    if (grab_ticks_ >= params_.grab_ticks) {
      phase_ = Phase::kCarry;
      grab_ticks_ = 0;
      heading_ = robot.orientation;
      cap_ = robot.velocity.norm();
      approaching_ = false;
    } else {
      return grab(context, ball, point);
    }
  }
  if (phase_ == Phase::kCarry) {
    if (off_ticks_ >= params_.lost_ticks) {
      phase_ = Phase::kGrab;
      return grab(context, ball, point);
    }
    if (ball_placed && robot.velocity.norm() < params_.settle_speed) {
      phase_ = Phase::kRelease;
      released_at_ = now;
    } else {
      return carry(context, ball, point, orientation);
    }
  }
  // Release.
  if (ball_error > params_.placed_tolerance) {
    phase_ = Phase::kGrab;
    return grab(context, ball, point);
  }
  if (clear && now - released_at_ >= params_.release_wait) {
    phase_ = Phase::kDone;
    status_ = PlayStatus::kDone;
    return stop_command(context);
  }
  return release(context, ball);
}

}  // namespace susano::ai
