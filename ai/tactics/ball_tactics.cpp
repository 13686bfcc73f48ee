#include "ai/tactics/ball_tactics.h"

#include "ai/plays/move_play.h"

namespace susano::ai {

namespace {

/// A ball that trapping started on must slow below this fraction of the kick play's limit
/// before the kick starts, so that a speed near the limit does not toggle the two every tick.
constexpr double kTrapExitFraction = 0.7;
/// [m] a ball this close to the placement point needs no turn towards it.
constexpr double kPlacementNear = 0.05;
/// [m] a placer waits this much beyond the rules' 0.5 m from the ball (control errors).
constexpr double kParkMargin = 0.1;
/// [m] a waiting spot keeps this far from the centres of our other robots: two radii, the
/// navigation's robot margin and room for the control's errors.
constexpr double kParkMateClearance = 0.35;
/// [m] a waiting spot this much nearer the ball than meant moves (less is the control's error).
constexpr double kParkTolerance = 0.03;
/// [rad] a waiting spot beyond the walls or in a goal turns round the ball in these steps, at
/// most this many (half a turn).
constexpr double kParkStep = 0.26;
constexpr int kParkSteps = 12;

bool same_decision(const HeldKick& held, const KickChoice& c, double tolerance) {
  return held.valid && held.tactic == c.tactic && held.goal.chip == c.goal.chip &&
         (held.goal.aim - c.goal.aim).norm() < tolerance &&
         (!c.pass || (held.has_receiver && held.receiver == c.receiver));
}

}  // namespace

BallTacticResult kick_ball(StrategyContext& context, const TrackedRobot& robot,
                           const MotionConstraints& constraints,
                           std::span<const PassRating> passes) {
  const AttackParams& ap = context.params.strategies.attack;
  const double now = context.world.time;
  const KickChoice fresh = choose_kick(context, robot, passes);
  // The tactic name is the held one while it holds, so that the plays keep their state.
  RobotSkills& s = context.skills.of(robot.id);
  KickChoice choice = fresh;
  // A strike under way is never given up for a new decision: the play would start over with
  // the robot driving into the ball, its kicker disarmed (a push: at our set piece the touch
  // that makes the kick a double touch).
  const bool holding =
      s.held.valid &&
      (s.tactic == "MovePosShoot" || s.tactic == "SendPass" || s.tactic == "DrawBall") &&
      (s.kick.striking() || now - s.held.since < ap.decision_hold ||
       same_decision(s.held, fresh, ap.aim_tolerance));
  if (holding) {
    choice.goal = s.held.goal;
    choice.tactic = s.held.tactic;
    choice.pass = s.held.has_receiver;
    choice.receiver = s.held.receiver;
  }
  RobotSkills& skills = context.skills.begin(robot.id, choice.tactic);
  if (!holding || !skills.held.valid) {
    if (skills.held.valid) skills.kick.reset();
    skills.held = HeldKick{true, choice.goal, choice.tactic, choice.receiver, choice.pass, now};
  }
  const PlayContext pc = context.play_context(robot, constraints);
  if (skills.stalled(context.world.ball.position, now, ap.stall_distance, ap.stall_time)) {
    skills.kick.reset();  // lining up has got nowhere: start the approach over
  }
  BallTacticResult r;
  r.command = skills.kick.update(pc, choice.goal);
  r.tactic = choice.tactic;
  r.kicked = skills.kick.status() == PlayStatus::kDone;
  if (skills.kick.status() == PlayStatus::kFailed) {
    skills.kick.reset();
    skills.held.valid = false;
  }
  r.choice = choice;
  return r;
}

BallTacticResult take_ball(StrategyContext& context, const TrackedRobot& robot,
                           const MotionConstraints& constraints,
                           std::span<const PassRating> passes) {
  const TrackedBall& ball = context.world.ball;
  const double limit = context.params.kick.max_ball_speed_to_kick;
  const bool trapping = context.skills.of(robot.id).tactic == "PickBall";
  const double speed = ball.velocity.norm();
  const bool moving = ball.flying || speed > (trapping ? kTrapExitFraction * limit : limit);
  if (!moving) return kick_ball(context, robot, constraints, passes);
  RobotSkills& s = context.skills.begin(robot.id, "PickBall");
  const PlayContext pc = context.play_context(robot, constraints);
  BallTacticResult r;
  r.command = s.trap.update(pc, std::nullopt);
  r.tactic = "PickBall";
  r.held = s.trap.status() == PlayStatus::kDone;
  if (s.trap.status() == PlayStatus::kFailed) s.trap.reset();
  return r;
}

BallTacticResult receive_ball(StrategyContext& context, const TrackedRobot& robot,
                              const Vec2& point) {
  RobotSkills& s = context.skills.begin(robot.id, "ReceiveBall");
  const PlayContext pc = context.play_context(robot, context.rules_for(robot));
  BallTacticResult r;
  r.command = s.trap.update(pc, point);
  r.tactic = "ReceiveBall";
  r.held = s.trap.status() == PlayStatus::kDone;
  if (s.trap.status() == PlayStatus::kFailed) s.trap.reset();
  return r;
}

BallTacticResult place_ball(StrategyContext& context, const TrackedRobot& robot,
                            const Vec2& point) {
  RobotSkills& s = context.skills.begin(robot.id, "PlaceBall");
  MotionConstraints c = context.rules_for(robot);
  // The ball is not in play: the placer fetches it from wherever it lies, defense areas and
  // the field's boundary included (the referee designates a point in the field).
  c.avoid_own_defense_area = false;
  c.avoid_opponent_defense_area = false;
  c.opponent_defense_area_distance = 0.0;
  c.max_speed.reset();  // the dribble play keeps its own, lower, limits with the ball
  const PlayContext pc = context.play_context(robot, c);
  BallTacticResult r;
  r.tactic = "PlaceBall";
  const double park_distance =
      context.params.rules.stop_ball_distance + context.params.robot.radius + kParkMargin;
  if (s.placed) {
    // Placed: wait clear of the ball, facing it, without touching it on the way. The spot was
    // taken from the ball where the play let go of it; a ball seen closer since (it rolled on,
    // or was seen off while hidden by the robot) moves the spot away with it, or the referee
    // never sees the placement done (rules 5.2).
    const Vec2 off = s.park - context.world.ball.position;
    if (!context.world.our_free_kick_next && off.norm() > kPlacementNear &&
        off.norm() < park_distance - kParkTolerance) {
      s.park = context.world.ball.position + park_distance * off.normalized();
    }
    MotionConstraints away = c;
    away.avoid_ball = true;
    r.command = move_facing_ball(context.play_context(robot, away), s.park);
    return r;
  }
  const Vec2 to_point = point - context.world.ball.position;
  const double orientation =
      to_point.norm() > kPlacementNear ? angle_of(to_point) : robot.orientation;
  const AttackParams& ap = context.params.strategies.attack;
  if (s.stalled(context.world.ball.position, context.world.time, ap.stall_distance,
                ap.stall_time)) {
    // The play has not moved the ball for a while (it lost it and waits for it on the front):
    // start over from grabbing it.
    s.dribble.reset();
  }
  r.command = s.dribble.update(pc, point, orientation);
  if (s.dribble.status() == PlayStatus::kDone) {
    // Placed: the play has backed off 0.15 m, enough when our free kick follows (0.05 m, rules
    // 5.2); otherwise wait 0.5 m from the ball, as the referee asks of every robot, at a spot
    // inside the walls and clear of the goals (a ball placed at a corner or a goal line).
    s.placed = true;
    const WorldState& world = context.world;
    const Vec2 ball = world.ball.position;
    if (world.our_free_kick_next) {
      s.park = robot.position;
    } else {
      const Vec2 away = robot.position - ball;
      const double n = away.norm();
      const Vec2 dir = n > kPlacementNear ? Vec2(away / n) : Vec2(-1.0, 0.0);
      const double distance = park_distance;
      const double room = context.params.robot.radius + kParkMargin;
      const Rect area = world.field.playing_area();
      // Clear of the team mates too: a formation robot often stands just there (the wall
      // spot lies 0.7 m from the target towards our goal), and the navigation would move the
      // spot off it, towards the ball (ai vs idle seed 1: 0.57 m, the placement failed).
      const auto clear_of_mates = [&](const Vec2& p) {
        for (const TrackedRobot& o : world.ours) {
          if (o.id != robot.id && (o.position - p).norm() < kParkMateClearance) return false;
        }
        return true;
      };
      const auto free = [&](const Vec2& p) {
        return area.contains(p, -room) && world.field.goal(-1).signed_distance(p) > room &&
               world.field.goal(1).signed_distance(p) > room && clear_of_mates(p);
      };
      s.park = ball + distance * dir;
      for (int k = 1; k <= kParkSteps && !free(s.park); ++k) {
        for (const double sign : {1.0, -1.0}) {
          const Vec2 p = ball + distance * rotate(dir, sign * k * kParkStep);
          if (free(p)) {
            s.park = p;
            break;
          }
        }
      }
    }
  } else if (s.dribble.status() == PlayStatus::kFailed) {
    s.dribble.reset();
  }
  return r;
}

}  // namespace susano::ai
