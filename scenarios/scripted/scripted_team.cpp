#include "scenarios/scripted/scripted_team.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.h"

namespace susano::scenarios {

namespace {

// The keeper stands this far [m] in front of its goal line.
constexpr double kKeeperDepth = 0.15;
// At the opponent's penalty the keeper stands this far [m] in front of its goal line: on it, as
// the rules want (within a robot radius).
constexpr double kPenaltyKeeperDepth = 0.04;
// At a penalty the other robots stand this far [m] behind the ball (rules: 1 m).
constexpr double kPenaltyBehind = 1.2;
// Robots not taking a penalty line up behind the ball from this far [m] to the side of it, this
// far [m] apart.
constexpr double kPenaltyLaneOffset = 0.35;
constexpr double kPenaltyLaneSpacing = 0.4;
// A robot closer than this [m] to the way of a moving robot is walked round (two hulls and room).
constexpr double kRobotClearance = 0.3;
// ... when it is within this distance [m] ahead.
constexpr double kRobotLookAhead = 0.8;
// Another robot takes over our restart only when it is this much [m] closer to the ball.
constexpr double kTakerHysteresis = 0.3;
// At kickoff the kicker waits this far [m] behind the ball, in its own half.
constexpr double kKickoffWait = 0.3;
// Field robots spread around the ball on an arc at STOP and free kicks [rad between robots].
constexpr double kSpreadAngle = 0.5;
// A ball faster than this [m/s] towards our goal line is a shot the keeper goes to meet, when
// it crosses the keeper's line no further than this [m] outside the posts.
constexpr double kKeeperReactSpeed = 0.5;
constexpr double kKeeperReach = 0.3;
// A change of the ball's velocity [m/s] from one tick to the next this large is a touch (rolling
// friction takes 0.005 m/s a tick; the vision's velocity jitters by about 0.1 m/s).
constexpr double kTouchVelocityJump = 0.4;
// A ball slower than this [m/s] is at rest for a kick's approach.
constexpr double kBallAtRest = 0.2;
// A slow ball [m/s] in our defense area is the keeper's to clear.
constexpr double kKeeperClearSpeed = 0.5;

}  // namespace

RobotCommand velocity_command(std::uint32_t id, const GlobalVelocity& v) {
  RobotCommand c;
  c.id = id;
  c.move = v;
  return c;
}

ScriptedTeam::ScriptedTeam(TeamColor team, ScriptedTeamParams params)
    : world_(team), params_(params) {}

Eigen::Vector2d ScriptedTeam::waiting_spot(const Eigen::Vector2d& ball,
                                           const Eigen::Vector2d& own_goal, int index) const {
  // Spots alternate left and right of the line from the ball to our goal. Near a corner some of
  // them lie outside the field: keep turning until one is inside and legal.
  constexpr int kTries = 12;
  const FieldGeometry& field = world_.field();
  const double base = angle_of(own_goal - ball);
  const double side = index % 2 ? 1.0 : -1.0;
  for (int k = 0; k < kTries; ++k) {
    const double angle = base + side * kSpreadAngle * ((index + 1) / 2 + k);
    const Eigen::Vector2d spot = ball + params_.stop_distance * unit_vector(angle);
    if (field.in_field(spot, -field.max_robot_radius) &&
        !field.in_defense_area(1, spot, params_.defense_margin) &&
        !field.in_defense_area(-1, spot, params_.defense_margin)) {
      return spot;
    }
  }
  // Nowhere round the ball: wait towards the middle of the field.
  return ball + params_.stop_distance * (Eigen::Vector2d(0.0, 0.0) - ball).normalized();
}

Eigen::Vector2d ScriptedTeam::clear_of_placement(const SeenRobot& robot,
                                                 Eigen::Vector2d target) const {
  const auto& designated = world_.referee().designated_position();
  if (!designated || !world_.ball()) return target;
  // Stand off the line from the ball to the placement target (rules: 0.5 m), on the robot's side.
  const Segment line{world_.ball()->position, *designated};
  const double clearance = params_.stop_distance;
  for (const Eigen::Vector2d& p : {target, robot.position}) {
    const Eigen::Vector2d closest = line.closest_point(p);
    const Eigen::Vector2d away = p - closest;
    if (away.norm() >= clearance) {
      if (&p == &target) return target;
      continue;
    }
    const Eigen::Vector2d normal =
        away.norm() > 1e-6 ? Eigen::Vector2d(away.normalized()) : perpendicular(line.direction());
    // On the robot's side of the line, unless that side is off the field (a line along the
    // goal line or a touch line): then across it, rather than stuck against the wall beside it.
    const Eigen::Vector2d beside = closest + normal * clearance;
    const Eigen::Vector2d across = closest - normal * clearance;
    const double margin = -world_.field().max_robot_radius;
    if (!world_.field().in_field(beside, margin) && world_.field().in_field(across, margin)) {
      return across;
    }
    return beside;
  }
  return target;
}

RobotCommand ScriptedTeam::place_ball(const SeenRobot& robot, const Eigen::Vector2d& ball,
                                      const Eigen::Vector2d& target) const {
  // Below this speed [m/s] the placer stands, and may let go of a placed ball.
  constexpr double kStill = 0.05;
  MotionLimits gentle = params_.motion;
  gentle.max_speed = params_.placement_speed;
  gentle.braking = params_.placement_braking;
  DribbleLimits dribble;
  dribble.speed = params_.placement_speed;
  dribble.acceleration = params_.placement_braking;
  dribble.dribbler_rpm = params_.placement_dribbler_rpm;
  dribble.hold_distance = params_.placement_grab_tolerance;
  const bool holding = holds_ball(robot, ball, dribble, world_.dribbler_contact(robot.id.id));
  const Eigen::Vector2d to_target = target - ball;
  if (to_target.norm() < params_.placement_done_distance &&
      (!holding || robot.velocity.norm() < kStill)) {
    // Placed and standing: let go and step back, as the rules want the placer clear of the ball.
    RobotCommand c;
    c.id = robot.id.id;
    const Eigen::Vector2d from_ball = (robot.position - ball).normalized();
    c.move = move_to(robot, ball + from_ball * (kBallOnFront + params_.placement_clearance),
                     angle_of(-from_ball), gentle);
    return c;
  }
  if (holding) {
    // Carry the ball: turn towards the target with it, then drive, ramping speed and turn rate
    // within the dribbler's grip, and brake to a stop with the ball on the target.
    const Eigen::Vector2d front_target = target;
    return carry_ball(robot, front_target, last_command_[robot.id.id], params_.tick_interval,
                      dribble);
  }
  const FieldGeometry& field = world_.field();
  const Eigen::Vector2d from_ball = robot.position - ball;
  const Eigen::Vector2d behind_ball =
      ball - to_target.normalized() * (kBallOnFront + params_.approach_distance);
  const bool room_behind = field.playing_area().contains(behind_ball, -field.max_robot_radius);
  if (!room_behind) return pull_ball(robot, ball, target);
  // Take the ball from the side away from the target when the robot is far, so that it turns
  // little with it; from where it is when close.
  if (from_ball.norm() > 2.0 * kBallOnFront + params_.approach_distance) {
    RobotCommand c;
    c.id = robot.id.id;
    c.dribbler_speed = params_.placement_dribbler_rpm;
    const Eigen::Vector2d way = route_around(robot.position, behind_ball, ball, 2.0 * kBallOnFront);
    c.move = move_to(robot, way, angle_of(to_target), params_.motion);
    return c;
  }
  return take_ball(robot, ball, gentle, dribble);
}

RobotCommand ScriptedTeam::pull_ball(const SeenRobot& robot, const Eigen::Vector2d& ball,
                                     const Eigen::Vector2d& target) const {
  // No room behind the ball (against a wall): grab it facing it and back away with it, speeding
  // up no harder than the dribbler's grip allows.
  MotionLimits gentle = params_.motion;
  gentle.max_speed = params_.placement_speed;
  gentle.braking = params_.placement_braking;
  RobotCommand c;
  c.id = robot.id.id;
  c.dribbler_speed = params_.placement_dribbler_rpm;
  const Eigen::Vector2d to_ball = ball - robot.position;
  const double heading_to_ball = angle_of(to_ball);
  const bool on_front = to_ball.norm() < kBallOnFront + params_.placement_grab_tolerance &&
                        std::abs(normalize_angle(heading_to_ball - robot.orientation)) <
                            params_.alignment_tolerance * 2.0;
  if (!on_front) {
    c.move = move_to(robot, ball - to_ball.normalized() * kBallOnFront, heading_to_ball, gentle);
    return c;
  }
  const Eigen::Vector2d heading = unit_vector(robot.orientation);
  GlobalVelocity v = move_to(robot, target - heading * kBallOnFront, robot.orientation, gentle);
  // The onboard controller would reach the new velocity at its full acceleration: ask for no more
  // than one tick of the placement acceleration above the present speed.
  const double allowed = robot.velocity.norm() + params_.placement_braking * params_.tick_interval;
  const double wanted = std::hypot(v.x, v.y);
  if (wanted > allowed && wanted > 0.0) {
    v.x *= allowed / wanted;
    v.y *= allowed / wanted;
  }
  c.move = v;
  return c;
}

RobotCommand ScriptedTeam::hold_position(const SeenRobot& robot, Eigen::Vector2d target,
                                         double speed) const {
  MotionLimits limits = params_.motion;
  limits.max_speed = std::min(limits.max_speed, speed);
  target = world_.field().field_area().clamp_inside(target, world_.field().max_robot_radius);
  bool near_ball = false;
  if (world_.ball() && world_.situation() != GameSituation::kRunning) {
    // Outside running play the ball is out of bounds for everyone but the kicker.
    const double keep = params_.stop_distance - params_.route_margin;
    near_ball = (robot.position - world_.ball()->position).norm() < keep;
    target = route_around_in_field(world_.field(), robot.position, target, world_.ball()->position,
                                   keep);
  }
  // Walking round robots on the way, but first of all away from a ball it must keep off.
  if (!near_ball) target = avoid_robots(robot, target);
  const Eigen::Vector2d face = world_.ball() ? world_.ball()->position : world_.opponent_goal();
  return velocity_command(robot.id.id, move_to(robot, target,
                                               angle_of(face - robot.position), limits));
}

Eigen::Vector2d ScriptedTeam::avoid_robots(const SeenRobot& robot,
                                           const Eigen::Vector2d& target) const {
  // Round the nearest robot in the way, so that robots crossing the field to their restart
  // positions do not run into each other (a crash is a foul).
  const Segment way{robot.position, target};
  const SeenRobot* blocking = nullptr;
  double nearest = kRobotLookAhead;
  for (const auto* robots : {&world_.own_robots(), &world_.opponents()}) {
    for (const SeenRobot& other : *robots) {
      if (&other == &robot || (other.id == robot.id)) continue;
      const double ahead = (other.position - robot.position).norm();
      if (ahead < nearest && way.distance_to(other.position) < kRobotClearance &&
          (target - other.position).norm() > kRobotClearance) {
        nearest = ahead;
        blocking = &other;
      }
    }
  }
  if (blocking == nullptr || (target - robot.position).norm() < kRobotClearance) return target;
  return route_around(robot.position, target, blocking->position, kRobotClearance);
}

RobotCommand ScriptedTeam::kick_ball_towards(const SeenRobot& robot, const Eigen::Vector2d& ball,
                                             const Eigen::Vector2d& aim, double speed,
                                             double angle) const {
  KickApproach approach = kick_approach();
  // Our free kick's ball is struck gently: a fast front can bounce it off before the kicker
  // fires, and a ball pushed like that is in play without a kick.
  if (world_.situation() == GameSituation::kOurFreeKick && world_.ball() &&
      world_.ball()->velocity.norm() < kBallAtRest) {
    approach.strike_speed = params_.strike_speed;
  }
  return scenarios::kick_ball_towards(world_.field(), robot, ball, aim, speed, angle, approach);
}

KickApproach ScriptedTeam::kick_approach() const {
  KickApproach approach;
  approach.approach_distance = params_.approach_distance;
  approach.alignment_tolerance = params_.alignment_tolerance;
  approach.lateral_tolerance = params_.lateral_tolerance;
  approach.motion = params_.motion;
  approach.defense_margin = params_.defense_margin;
  approach.max_lateral_speed = params_.max_lateral_speed;
  approach.own_speed_gain = params_.own_speed_gain;
  return approach;
}

RobotCommand ScriptedTeam::keeper(const SeenRobot& robot) const {
  const FieldGeometry& field = world_.field();
  const int side = world_.own_side();
  const Eigen::Vector2d goal = world_.own_goal();
  const GameSituation situation = world_.situation();
  const bool penalty =
      situation == GameSituation::kTheirPenaltyPrepare || situation == GameSituation::kTheirPenalty;
  Eigen::Vector2d target(goal.x() - side * (penalty ? kPenaltyKeeperDepth : kKeeperDepth), 0.0);
  if (world_.ball()) {
    const SeenBall& ball = *world_.ball();
    const GameSituation s = world_.situation();
    const bool play = s == GameSituation::kRunning || s == GameSituation::kOurFreeKick;
    if (play && field.in_defense_area(side, ball.position) &&
        ball.velocity.norm() < kKeeperClearSpeed && may_touch_ball(robot.id.id)) {
      // The keeper's approach may stay in its defense area: that is where the ball lies.
      KickApproach approach = kick_approach();
      approach.defense_margin.reset();
      return scenarios::kick_ball_towards(field, robot, ball.position, world_.opponent_goal(),
                                          params_.kick_speed, 0.0, approach);
    }
    // Covering the goal: on the line from the ball to the goal centre, or, for a ball on its
    // way to the goal, where it crosses the keeper's line.
    const double half = field.goal_width / 2.0;
    const double to_line = target.x() - ball.position.x();
    double y = ball.position.y();
    const double ball_to_goal = goal.x() - ball.position.x();
    const bool in_front = to_line * -side < 0.0;  // the ball is further out than the keeper
    if (in_front && std::abs(ball_to_goal) > kKeeperDepth) {
      y += (goal.y() - ball.position.y()) * (to_line / ball_to_goal);
    }
    const double approach = ball.velocity.x() * side;  // towards our goal line [m/s]
    if (approach > kKeeperReactSpeed && to_line * ball.velocity.x() > 0.0) {
      const double crossing = ball.position.y() + ball.velocity.y() * (to_line / ball.velocity.x());
      if (std::abs(crossing - goal.y()) < half + kKeeperReach) y = crossing;
    }
    target.y() = std::clamp(y, goal.y() - half, goal.y() + half);
  }
  // At the opponent's placement even the keeper keeps off the ball's way (rules 8.4.3).
  if (situation == GameSituation::kTheirPlacement) target = clear_of_placement(robot, target);
  const double heading = side > 0 ? kPi : 0.0;
  return velocity_command(robot.id.id, move_to(robot, target, heading, params_.motion));
}

void ScriptedTeam::tick(const Observation& observation, TeamCommand& command) {
  world_.update(observation);
  targets_.fill(std::nullopt);
  decide(command);
  for (const RobotCommand& c : command.robots) {
    if (c.id > kMaxRobotId) continue;
    const auto* v = std::get_if<GlobalVelocity>(&c.move);
    last_command_[c.id] = v != nullptr ? *v : GlobalVelocity{};
    if (targets_[c.id]) {
      RobotAnnotation note;
      note.id = c.id;
      note.target = targets_[c.id];
      command.annotations.robots.push_back(note);
    }
  }
}

void ScriptedTeam::decide(TeamCommand& command) {
  const GameSituation situation = world_.situation();
  const std::uint32_t keeper_id = world_.referee().own_goalkeeper();
  const auto& robots = world_.own_robots();
  command.annotations.strategy = strategy();

  if (situation == GameSituation::kHalt || situation == GameSituation::kTimeout || !world_.ball()) {
    for (const SeenRobot& r : robots) command.robots.push_back(velocity_command(r.id.id, {}));
    return;
  }
  const Eigen::Vector2d ball = world_.ball()->position;
  const Eigen::Vector2d own_goal = world_.own_goal();
  const int side = world_.own_side();

  // The field robot closest to the ball takes kickoffs, free kicks and penalties.
  const SeenRobot* closest = nullptr;
  double closest_distance = std::numeric_limits<double>::infinity();
  const SeenRobot* previous = nullptr;
  for (const SeenRobot& r : robots) {
    if (r.id.id == keeper_id) continue;
    const double d = (r.position - ball).norm();
    if (r.id.id == taker_) previous = &r;
    if (d < closest_distance) {
      closest_distance = d;
      closest = &r;
    }
  }
  // The taker stays the taker unless another robot is clearly closer, so that two robots at
  // about the same distance do not take turns walking to the ball.
  if (previous != nullptr &&
      (previous->position - ball).norm() < closest_distance + kTakerHysteresis) {
    closest = previous;
  }
  taker_ = closest != nullptr ? closest->id.id : kNoRobot;

  // Our free kick in our defense area is the keeper's (field robots keep out of the area).
  const SeenRobot* kicker = closest;
  if (situation == GameSituation::kOurFreeKick &&
      world_.field().in_defense_area(side, ball)) {
    for (const SeenRobot& r : robots) {
      if (r.id.id == keeper_id) kicker = &r;
    }
  }
  track_kicker(kicker);
  if (situation == GameSituation::kRunning) {
    field_robots_.clear();
    for (const SeenRobot& r : robots) {
      if (r.id.id != keeper_id && may_touch_ball(r.id.id)) field_robots_.push_back(&r);
    }
    plan(field_robots_);
  }

  int spread_index = 0;
  int penalty_index = 0;
  for (const SeenRobot& robot : robots) {
    if (robot.id.id == keeper_id) {
      command.robots.push_back(keeper(robot));
      continue;
    }
    const bool taker = &robot == closest;
    // A place around the ball on our side, each robot at its own angle, inside the field.
    const Eigen::Vector2d waiting = waiting_spot(ball, own_goal, spread_index++);

    // A penalty in play is still a penalty until the referee stops it (rules 5.3.5): the kicker
    // plays on alone, everyone else stays behind the ball.
    const GameSituation raw = world_.referee().situation();
    const bool penalty_on = situation == GameSituation::kRunning &&
                            (raw == GameSituation::kOurPenalty || raw == GameSituation::kTheirPenalty);
    const GameSituation acting =
        !penalty_on ? situation
        : raw == GameSituation::kOurPenalty && taker ? GameSituation::kOurPenalty
        : raw == GameSituation::kOurPenalty          ? GameSituation::kOurPenaltyPrepare
                                                     : GameSituation::kTheirPenalty;
    switch (acting) {
      case GameSituation::kRunning:
        command.robots.push_back(may_touch_ball(robot.id.id) ? play_robot(robot)
                                                             : keep_off_ball(robot));
        break;
      case GameSituation::kOurKickoff:
      case GameSituation::kOurFreeKick:
      case GameSituation::kOurPenalty:
        if (taker) {
          command.robots.push_back(take_restart(robot));
        } else if (situation == GameSituation::kOurFreeKick) {
          command.robots.push_back(support_restart(robot, waiting));
        } else {
          command.robots.push_back(hold_position(robot, waiting, params_.motion.max_speed));
        }
        break;
      case GameSituation::kOurKickoffPrepare:
      case GameSituation::kTheirKickoffPrepare: {
        // Own half, outside the centre circle; our taker waits just behind the ball.
        Eigen::Vector2d spot = waiting;
        if (taker && situation == GameSituation::kOurKickoffPrepare) {
          spot = ball + Eigen::Vector2d(side * kKickoffWait, 0.0);
        } else {
          spot = away_from(ball, spot, world_.field().center_circle_radius + params_.stop_distance);
          spot.x() = side * std::max(side * spot.x(), world_.field().max_robot_radius);
        }
        command.robots.push_back(hold_position(robot, spot, params_.motion.max_speed));
        break;
      }
      case GameSituation::kOurPlacement:
        if (taker && world_.referee().designated_position()) {
          command.robots.push_back(
              place_ball(robot, ball, *world_.referee().designated_position()));
        } else {
          command.robots.push_back(
              hold_position(robot, clear_of_placement(robot, robot.position), params_.stop_speed));
        }
        break;
      case GameSituation::kTheirPlacement:
        // Stay out of the way: where the robot is, unless that is near the ball's way.
        command.robots.push_back(
            hold_position(robot, clear_of_placement(robot, robot.position), params_.stop_speed));
        break;
      case GameSituation::kOurPenaltyPrepare:
      case GameSituation::kTheirPenaltyPrepare:
      case GameSituation::kTheirPenalty: {
        // Everyone but the kicker and the keeper 1 m behind the ball (rules 5.3.5): on the side
        // of it away from the goal under attack, whichever team they are.
        const bool ours = acting == GameSituation::kOurPenaltyPrepare;
        const int attacked_side = ours ? -side : side;
        if (taker && ours && !penalty_on) {
          // Straight to its spot behind the ball: the kicker alone may come close to it.
          const Eigen::Vector2d spot =
              ball + (own_goal - ball).normalized() * (kBallOnFront + params_.approach_distance);
          const Eigen::Vector2d way =
              route_around(robot.position, spot, ball, kBallOnFront + params_.touch_margin * 2.0);
          command.robots.push_back(velocity_command(
              robot.id.id, move_to(robot, avoid_robots(robot, way), angle_of(ball - spot),
                                   params_.motion)));
          break;
        }
        // On the line behind the ball, each team on its own side of the ball (blue to the left
        // of the attack, yellow to the right), so that the two teams do not meet there.
        const double team_side = world_.own_color() == TeamColor::kBlue ? 1.0 : -1.0;
        const int index = penalty_index++;
        Eigen::Vector2d spot(ball.x() - attacked_side * kPenaltyBehind,
                             ball.y() + attacked_side * team_side *
                                            (kPenaltyLaneOffset + index * kPenaltyLaneSpacing));
        if (!world_.field().in_field(spot, -world_.field().max_robot_radius)) {
          spot.y() = ball.y() - attacked_side * team_side *
                                    (kPenaltyLaneOffset + index * kPenaltyLaneSpacing);
        }
        command.robots.push_back(hold_position(robot, spot, params_.motion.max_speed));
        break;
      }
      default:
        // STOP, their kickoff or free kick, placements: keep away from the ball, slowly.
        command.robots.push_back(acting == GameSituation::kTheirFreeKick
                                     ? defend_restart(robot, waiting)
                                     : hold_position(robot, waiting, params_.stop_speed));
        break;
    }
  }
}

void ScriptedTeam::track_kicker(const SeenRobot* taker) {
  const GameSituation situation = world_.situation();
  const bool our_restart = previous_situation_ == GameSituation::kOurKickoff ||
                           previous_situation_ == GameSituation::kOurFreeKick;
  if (situation != GameSituation::kRunning) {
    kicker_ = kNoRobot;  // a stoppage or a new restart: the last one is over
  } else if (our_restart) {
    kicker_ = restart_taker_;  // our kick put the ball in play
  }
  previous_situation_ = situation;
  const bool taking = situation == GameSituation::kOurKickoff ||
                      situation == GameSituation::kOurFreeKick;
  restart_taker_ = taking && taker != nullptr ? taker->id.id : kNoRobot;
  if (kicker_ == kNoRobot || !world_.ball()) {
    if (world_.ball()) last_ball_velocity_ = world_.ball()->velocity;
    return;
  }
  // Another robot touched the ball, and the kicker may play again: an own robot's feedback says
  // so, or a robot is at the ball as its velocity jumps (a robot merely shadowing a rolling ball
  // within the vision's noise has not touched it).
  const SeenBall& seen = *world_.ball();
  const Eigen::Vector2d ball = seen.position;
  const bool jumped = (seen.velocity - last_ball_velocity_).norm() > kTouchVelocityJump;
  last_ball_velocity_ = seen.velocity;
  const double touching =
      world_.field().max_robot_radius + world_.field().ball_radius + params_.touch_margin;
  for (const SeenRobot& r : world_.own_robots()) {
    if (r.id.id == kicker_) continue;
    if (world_.dribbler_contact(r.id.id) || (jumped && (r.position - ball).norm() < touching)) {
      kicker_ = kNoRobot;
      return;
    }
  }
  for (const SeenRobot& r : world_.opponents()) {
    if (jumped && (r.position - ball).norm() < touching) {
      kicker_ = kNoRobot;
      return;
    }
  }
}

RobotCommand ScriptedTeam::keep_off_ball(const SeenRobot& robot) const {
  // Back away from the ball, and out of its way when it comes towards the robot.
  const SeenBall& ball = *world_.ball();
  Eigen::Vector2d target = away_from(ball.position, robot.position, params_.kicker_keep_off);
  const double speed = ball.velocity.norm();
  if (speed > kKeeperClearSpeed) {
    const Eigen::Vector2d direction = ball.velocity / speed;
    const Eigen::Vector2d offset = target - ball.position;
    const double along = offset.dot(direction);
    const double across = cross(direction, offset);
    if (along > 0.0 && std::abs(across) < params_.kicker_keep_off) {
      target += perpendicular(direction) * std::copysign(params_.kicker_keep_off, across);
    }
  }
  target = world_.field().field_area().clamp_inside(target, world_.field().max_robot_radius);
  target = outside_defense_areas(world_.field(), target, params_.defense_margin);
  target = route_around_in_field(world_.field(), robot.position, target, ball.position,
                                 kBallOnFront + params_.touch_margin + params_.route_margin);
  return velocity_command(robot.id.id, move_to(robot, target, angle_of(ball.position - robot.position),
                                               params_.motion));
}

}  // namespace susano::scenarios

namespace susano::scenarios {

RobotCommand ScriptedTeam::take_restart(const SeenRobot& taker) {
  return kick_ball_towards(taker, world_.ball()->position, world_.opponent_goal(),
                           params_.kick_speed);
}

RobotCommand ScriptedTeam::support_restart(const SeenRobot& robot, const Eigen::Vector2d& waiting) {
  return hold_position(robot, waiting, params_.motion.max_speed);
}

RobotCommand ScriptedTeam::defend_restart(const SeenRobot& robot, const Eigen::Vector2d& waiting) {
  return hold_position(robot, waiting, params_.stop_speed);
}

RobotCommand ScriptedTeam::go_to(const SeenRobot& robot, Eigen::Vector2d target,
                                 double heading) const {
  const FieldGeometry& field = world_.field();
  target = field.field_area().clamp_inside(target, field.max_robot_radius);
  target = outside_defense_areas(field, target, params_.defense_margin);
  if (robot.id.id <= kMaxRobotId) targets_[robot.id.id] = target;
  return velocity_command(robot.id.id, move_to(robot, target, heading, params_.motion));
}

}  // namespace susano::scenarios
