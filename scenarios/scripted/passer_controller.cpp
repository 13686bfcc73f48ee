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
// Forward progress [m] towards the opponent goal is worth this much lane clearance [m] ...
constexpr double kProgressWeight = 0.5;
// ... of which no more than this [m] counts: a lane this clear is open, and more does not make
// a sideways pass better than one forward.
constexpr double kUsefulClearance = 1.0;
// The last stretch [m] of a shot lane, in front of the goal, is the keeper's: it does not count.
constexpr double kKeeperZone = 0.5;
// Support robots spread over this fraction of the field width.
constexpr double kSupportSpread = 0.8;
// A holder waiting at a restart stands this far [m] behind the ball (not touching it).
constexpr double kWaitBehind = 0.1;
// Support spots are tried at these fractions of the support distance ahead of the ball.
constexpr double kSupportDepths[] = {-0.5, 0.3, 0.7, 1.0};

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
  in_restart_ = false;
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
      holder_ = kNobody;  // the passer lets the ball go (a second touch would be a foul)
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
    const double score = std::min(clearance, kUsefulClearance) + kProgressWeight * progress;
    if (score > best_score) {
      best_score = score;
      best = r.id.id;
    }
  }
  return best;
}

RobotCommand PasserController::play_ball(const SeenRobot& holder, bool may_wait) {
  const Eigen::Vector2d ball = world().ball()->position;
  const Eigen::Vector2d goal = world().opponent_goal();
  const double now = world().time();

  // Shoot when close and open.
  // Open: no opponent near the lane but in front of the goal, where only the keeper stands.
  const Eigen::Vector2d aim = open_goal_corner(world(), params_.shot_clearance);
  const Eigen::Vector2d lane_end = aim + (ball - aim).normalized() * kKeeperZone;
  const double shot_lane = std::min(lane_clearance(world(), ball, lane_end, kIgnoreAtBall),
                                    own_lane_clearance(world(), ball, lane_end, holder.id.id));
  if ((ball - goal).norm() < params_.shoot_range && shot_lane > params_.shot_clearance) {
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
  if (receiver == nullptr && may_wait) {
    // A restart with nobody open yet: wait behind the ball, facing the goal, for a lane.
    const Eigen::Vector2d direction = (goal - ball).normalized();
    return go_to(holder, ball - direction * (kBallOnFront + kWaitBehind), angle_of(direction));
  }
  if (receiver == nullptr) return advance(holder);
  const double length = (receiver->position - ball).norm();
  const double speed = std::min(world().ball_model().kick_speed_for(length, params_.receive_speed),
                                params_.max_pass_speed);
  return kick_ball_towards(holder, ball, receiver->position, speed);
}

RobotCommand PasserController::advance(const SeenRobot& holder) const {
  // Nobody to pass to and no shot: a soft kick into the open space towards the goal, which the
  // team follows (rather than a hard kick at the goal, into whoever stands in front).
  const Eigen::Vector2d ball = world().ball()->position;
  const Eigen::Vector2d spot =
      open_space_ahead(world(), ball, params_.advance_distance, team_params().defense_margin);
  const double speed =
      world().ball_model().kick_speed_for((spot - ball).norm(), params_.advance_arrival);
  return kick_ball_towards(holder, ball, spot, std::min(speed, params_.max_pass_speed));
}

RobotCommand PasserController::receive(const SeenRobot& robot) const {
  // Step onto the ball's path, face the ball, and let the dribbler absorb it.
  return receive_ball(robot, *world().ball(), team_params().motion, params_.receive_dribbler_rpm);
}

RobotCommand PasserController::play_robot(const SeenRobot& robot) {
  if (pass_running_ && robot.id.id == receiver_) return receive(robot);
  if (robot.id.id == receiver_ && robot.id.id != holder_ &&
      world().ball()->velocity.norm() > kPassDetectSpeed &&
      (robot.position - world().ball()->position).dot(world().ball()->velocity) > 0.0) {
    return receive(robot);  // a ball coming its way: take it, detected as a pass or not
  }
  if (robot.id.id == receiver_ && robot.id.id != holder_) {
    // Chosen: wait where it is, facing the ball, until the pass comes.
    RobotCommand c =
        go_to(robot, robot.position, angle_of(world().ball()->position - robot.position));
    c.dribbler_speed = params_.receive_dribbler_rpm;
    return c;
  }
  if (robot.id.id == holder_) {
    if (pass_running_) return receive(robot);
    return play_ball(robot, false);
  }
  const Eigen::Vector2d ball = world().ball()->position;
  return go_to(robot, support_spot(robot), angle_of(ball - robot.position));
}

Eigen::Vector2d PasserController::support_spot(const SeenRobot& robot) const {
  // Spread over the field at the support distance from the ball, on the side towards the
  // opponent goal, each robot in its own lane across the field.
  const FieldGeometry& field = world().field();
  const Eigen::Vector2d ball = world().ball()->position;
  const int their_side = -world().own_side();
  // Its lane: its rank by id among the supporters (everyone but the keeper and the holder).
  const std::uint32_t keeper = world().referee().own_goalkeeper();
  int rank = 0, supporters = 0;
  for (const SeenRobot& r : world().own_robots()) {
    if (r.id.id == keeper || r.id.id == holder_) continue;
    rank += r.id.id < robot.id.id;
    ++supporters;
  }
  const double lanes = static_cast<double>(supporters + 1);
  const double y = field.field_width * kSupportSpread * ((rank + 1) / lanes - 0.5);
  const double x_room = field.half_length() - field.defense_area_depth;
  // The spot of the lane whose passing lane is the clearest.
  Eigen::Vector2d best = ball;
  double best_clearance = -std::numeric_limits<double>::infinity();
  for (const double depth : kSupportDepths) {
    const double x =
        std::clamp(ball.x() + their_side * depth * params_.support_distance, -x_room, x_room);
    const Eigen::Vector2d spot = away_from(ball, Eigen::Vector2d(x, y), params_.min_pass);
    const double clearance =
        std::min(lane_clearance(world(), ball, spot, kIgnoreAtBall), kUsefulClearance);
    const double score = clearance + kProgressWeight * depth * params_.support_distance;
    if (score > best_clearance) {
      best_clearance = score;
      best = spot;
    }
  }
  return best;
}

RobotCommand PasserController::support_restart(const SeenRobot& robot,
                                               const Eigen::Vector2d& waiting) {
  (void)waiting;
  if (robot.id.id == receiver_ && world().ball()) {
    // Chosen: wait where it is, facing the ball, until the pass comes.
    RobotCommand c =
        go_to(robot, robot.position, angle_of(world().ball()->position - robot.position));
    c.dribbler_speed = params_.receive_dribbler_rpm;
    return c;
  }
  // Offer a lane for the free kick: the support spots of running play, reached slowly enough
  // to keep clear of the ball on the way (hold_position walks round it).
  if (!world().ball()) return hold_position(robot, robot.position, team_params().stop_speed);
  return hold_position(robot, support_spot(robot), team_params().motion.max_speed);
}

RobotCommand PasserController::take_restart(const SeenRobot& taker) {
  // A kickoff goes forward: every team mate stands in our half, behind the kicker.
  if (world().situation() == GameSituation::kOurKickoff) return ScriptedTeam::take_restart(taker);
  holder_ = taker.id.id;  // the others offer lanes round it
  if (!in_restart_) restart_since_ = world().time();
  in_restart_ = true;
  return play_ball(taker, world().time() - restart_since_ < params_.restart_patience);
}

}  // namespace susano::scenarios
