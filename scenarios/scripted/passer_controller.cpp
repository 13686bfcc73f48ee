#include "scenarios/scripted/passer_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.h"
#include "scenarios/scripted/lanes.h"

namespace susano::scenarios {

namespace {

// A ball faster than this [m/s] moving towards the receiver is a pass on its way...
constexpr double kPassDetectSpeed = 0.8;
// ... within this angle [rad] of the line to the receiver.
constexpr double kPassDetectAngle = 0.5;
// A pass is over when the ball is slower than this [m/s] ...
constexpr double kPassEndSpeed = 0.25;
// ... or after the expected travel time plus this much [s].
constexpr double kPassExtraTime = 1.0;
// Opponents this close [m] to the ball stand at the kick point and do not block the lane.
constexpr double kIgnoreAtBall = 0.15;
// Forward progress [m] towards the opponent goal is worth this much lane clearance [m].
constexpr double kProgressWeight = 0.1;
// Support robots spread over this fraction of the field width.
constexpr double kSupportSpread = 0.8;

}  // namespace

PasserController::PasserController(TeamColor team, PasserParams params)
    : ScriptedTeam(team, params.team), params_(params) {}

const SeenRobot* PasserController::own_robot(std::uint32_t id) const {
  for (const SeenRobot& r : world().own_robots()) {
    if (r.id.id == id) return &r;
  }
  return nullptr;
}

void PasserController::plan(std::span<const SeenRobot* const> field_robots) {
  const SeenBall& ball = *world().ball();
  const double now = world().time();
  const SeenRobot* receiver = own_robot(receiver_);

  // Is the chosen receiver's pass on its way, still on its way, or over?
  if (receiver != nullptr && receiver_ != holder_) {
    const Eigen::Vector2d to_receiver = receiver->position - ball.position;
    const bool towards =
        ball.velocity.norm() > kPassDetectSpeed &&
        std::abs(normalize_angle(angle_of(ball.velocity) - angle_of(to_receiver))) <
            kPassDetectAngle;
    if (!pass_running_ && towards) {
      pass_running_ = true;
      pass_started_at_ = now;
    }
  }
  if (pass_running_) {
    const double expected = params_.max_pass / std::max(params_.receive_speed, kPassEndSpeed);
    const bool arrived =
        receiver != nullptr && (receiver->position - ball.position).norm() < 2.0 * kBallOnFront;
    if (receiver == nullptr || ball.velocity.norm() < kPassEndSpeed || arrived ||
        now - pass_started_at_ > expected + kPassExtraTime) {
      pass_running_ = false;
      if (arrived) holder_ = receiver_;
      receiver_ = kNobody;
    }
  }

  // The holder: the receiver while the pass runs, else the field robot nearest the ball.
  if (!pass_running_) {
    holder_ = kNobody;
    double nearest = std::numeric_limits<double>::infinity();
    for (const SeenRobot* r : field_robots) {
      const double d = (r->position - ball.position).norm();
      if (d < nearest) {
        nearest = d;
        holder_ = r->id.id;
      }
    }
  }
  supporters_ = 0;
  for (const SeenRobot* r : field_robots) {
    if (r->id.id != holder_ && !(pass_running_ && r->id.id == receiver_)) {
      slot_[r->id.id] = supporters_++;
    }
  }
}

std::uint32_t PasserController::choose_receiver(const SeenRobot& holder) const {
  const Eigen::Vector2d ball = world().ball()->position;
  const Eigen::Vector2d goal = world().opponent_goal();
  std::uint32_t best = kNobody;
  double best_score = -std::numeric_limits<double>::infinity();
  const std::uint32_t keeper = world().referee().own_goalkeeper();
  for (const SeenRobot& r : world().own_robots()) {
    if (r.id.id == holder.id.id || r.id.id == keeper) continue;
    const double length = (r.position - ball).norm();
    if (length < params_.min_pass || length > params_.max_pass) continue;
    const double clearance = lane_clearance(world(), ball, r.position, kIgnoreAtBall);
    if (clearance < params_.pass_clearance) continue;
    const double progress = (ball - goal).norm() - (r.position - goal).norm();
    const double score = std::min(clearance, params_.max_pass) + kProgressWeight * progress;
    if (score > best_score) {
      best_score = score;
      best = r.id.id;
    }
  }
  return best;
}

RobotCommand PasserController::play_ball(const SeenRobot& holder) {
  const Eigen::Vector2d ball = world().ball()->position;
  const Eigen::Vector2d goal = world().opponent_goal();
  const double now = world().time();

  // Shoot when close and open.
  const Eigen::Vector2d aim = open_goal_corner(world(), params_.shot_clearance);
  if ((ball - goal).norm() < params_.shoot_range &&
      lane_clearance(world(), ball, aim, kIgnoreAtBall) > params_.shot_clearance) {
    receiver_ = kNobody;
    return kick_ball_towards(holder, ball, aim, params_.shot_speed);
  }

  // Keep the receiver for a while unless its lane closes, so that the holder can line up.
  const SeenRobot* receiver = own_robot(receiver_);
  const bool keep = receiver != nullptr && receiver_ != holder.id.id &&
                    now - receiver_chosen_at_ < params_.decision_time &&
                    lane_clearance(world(), ball, receiver->position, kIgnoreAtBall) >
                        params_.pass_clearance / 2.0;
  if (!keep) {
    receiver_ = choose_receiver(holder);
    receiver_chosen_at_ = now;
    receiver = own_robot(receiver_);
  }
  if (receiver == nullptr) {
    return kick_ball_towards(holder, ball, goal, team_params().kick_speed);
  }
  const double length = (receiver->position - ball).norm();
  const double speed = std::min(world().ball_model().kick_speed_for(length, params_.receive_speed),
                                params_.max_pass_speed);
  return kick_ball_towards(holder, ball, receiver->position, speed);
}

RobotCommand PasserController::receive(const SeenRobot& robot) const {
  // Step onto the ball's path, face the ball, and let the dribbler absorb it.
  const SeenBall& ball = *world().ball();
  Eigen::Vector2d spot = robot.position;
  if (ball.velocity.norm() > kPassEndSpeed) {
    const Eigen::Vector2d direction = ball.velocity.normalized();
    const double along = std::max(0.0, (robot.position - ball.position).dot(direction));
    spot = ball.position + direction * along;
  }
  RobotCommand c = go_to(robot, spot, angle_of(ball.position - robot.position));
  c.dribbler_speed = params_.receive_dribbler_rpm;
  return c;
}

RobotCommand PasserController::play_robot(const SeenRobot& robot) {
  if (pass_running_ && robot.id.id == receiver_) return receive(robot);
  if (robot.id.id == receiver_ && robot.id.id != holder_) {
    // Chosen: wait where it is, facing the ball, until the pass comes.
    RobotCommand c =
        go_to(robot, robot.position, angle_of(world().ball()->position - robot.position));
    c.dribbler_speed = params_.receive_dribbler_rpm;
    return c;
  }
  if (robot.id.id == holder_) {
    if (pass_running_) return receive(robot);
    return play_ball(robot);
  }
  // Support: spread over the field at the support distance from the ball, on the side towards
  // the opponent goal, each robot in its own lane across the field.
  const FieldGeometry& field = world().field();
  const Eigen::Vector2d ball = world().ball()->position;
  const int their_side = -world().own_side();
  const double lanes = static_cast<double>(supporters_ + 1);
  const double y = field.field_width * kSupportSpread * ((slot_[robot.id.id] + 1) / lanes - 0.5);
  const double x_room = field.half_length() - field.defense_area_depth;
  const double x = std::clamp(ball.x() + their_side * params_.support_distance, -x_room, x_room);
  Eigen::Vector2d spot(x, y);
  spot = away_from(ball, spot, params_.min_pass);
  return go_to(robot, spot, angle_of(ball - robot.position));
}

RobotCommand PasserController::take_restart(const SeenRobot& taker) {
  holder_ = taker.id.id;
  return play_ball(taker);
}

}  // namespace susano::scenarios
