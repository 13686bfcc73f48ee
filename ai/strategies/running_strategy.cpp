#include "ai/strategies/running_strategy.h"

#include <algorithm>
#include <array>
#include <limits>

#include "ai/roles/time_cost.h"
#include "ai/strategies/formation.h"
#include "ai/tactics/ball_tactics.h"
#include "ai/tactics/goalie.h"

namespace susano::ai {

namespace {

/// [m/s] a ball slower than this counts as at rest for the ball role's cost.
constexpr double kResting = 0.1;

/// Whether a field robot of ours may play the ball where it is: not in (or at) either defense
/// area, where touching it is a foul (ours: the keeper's; theirs: nobody's).
bool ball_playable(const StrategyContext& context) {
  const WorldState& world = context.world;
  if (!world.ball.visible) return false;
  const double m = context.params.strategies.attack.defense_area_margin;
  return !world.field.in_defense_area(-1, world.ball.position, m) &&
         !world.field.in_defense_area(1, world.ball.position, m);
}

/// [s] steps and horizon of the coarse search of where a robot meets a moving ball, for the
/// ball role's cost only (the trap play searches finely for the robot that got the role).
constexpr double kMeetStep = 0.1;
constexpr int kMeetSteps = 30;

/// The moving ball's predicted places for the ball role's cost: at k * kMeetStep for
/// k = 1..kMeetSteps, held where it stops (the same for every robot: worked out once per tick).
struct MeetPlaces {
  std::array<Vec2, kMeetSteps> at{};
  double stop = 0.0;  // [s] when the ball comes to rest
};

MeetPlaces meet_places(const StrategyContext& context) {
  MeetPlaces m;
  m.stop = context.ball.stop_time();
  for (int k = 1; k <= kMeetSteps; ++k) {
    m.at[static_cast<std::size_t>(k - 1)] = context.ball.at(std::min(k * kMeetStep, m.stop)).position;
  }
  return m;
}

/// [s] how soon `robot` gets the ball: at rest, its time to it; moving, the first of the ball's
/// predicted places (every kMeetStep) that the robot reaches before the ball, by the closed-form
/// time cost (a few tens of nanoseconds each: the role is costed for every robot every tick).
double ball_cost(const StrategyContext& context, const MeetPlaces& places,
                 const TrackedRobot& robot) {
  const RobotLimits& limits = context.params.robot.limits;
  const Vec2& ball = context.world.ball.position;
  if (context.world.ball.velocity.norm() < kResting) {
    return time_cost(robot.position, robot.velocity, ball, limits);
  }
  for (int k = 1; k <= kMeetSteps; ++k) {
    const double t = k * kMeetStep;
    const Vec2& p = places.at[static_cast<std::size_t>(k - 1)];
    const double robot_time = time_cost(robot.position, robot.velocity, p, limits);
    if (robot_time <= t || t >= places.stop) return std::max(robot_time, t);
  }
  return time_cost(robot.position, robot.velocity, places.at.back(), limits);
}

}  // namespace

void RunningStrategy::enter(StrategyContext& context) {
  context.passes.reset();
}

void RunningStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  const StrategyParams& sp = context.params.strategies;
  for (const TrackedRobot& r : world.ours) {
    if (context.is_keeper(r)) {
      const GoalieDecision g = goalie(context, r, true);
      plan.add(r.id, g.tactic, g.command, PlanOrder::kKeeper);
    }
  }
  const bool attacking = context.possession == Possession::kFriend;
  const bool playable = ball_playable(context);
  const PassInFlight& pass = context.memory.pass();

  table_.clear();
  int ball_role = -1;
  int others = field_robot_count(context);
  if (playable && others > 0) {
    ball_role = table_.add(kBallRoleKey, 0, world.ball.position);
    const bool resting = world.ball.velocity.norm() < kResting;
    const MeetPlaces places = resting ? MeetPlaces{} : meet_places(context);
    for (std::size_t i = 0; i < world.ours.size(); ++i) {
      const TrackedRobot& r = world.ours[i];
      const int index = static_cast<int>(i);
      if (context.memory.banned(r.id)) {
        table_.exclude(ball_role, index);
      } else if (pass.active) {
        // The receiver of a pass on its way keeps the ball; the others stay off it.
        if (r.id == pass.receiver) {
          table_.set_cost(ball_role, index, 0.0);
        } else {
          table_.exclude(ball_role, index);
        }
      } else {
        table_.set_cost(ball_role, index, ball_cost(context, places, r));
      }
    }
    --others;
  }
  FormationShape shape;
  shape.defenders = attacking ? sp.defenders_attacking : sp.defenders_defending;
  shape.attacking = attacking;
  add_formation_roles(table_, context, world.ball.position, others, shape, 1);
  table_.solve(context);

  const int taker_index = table_.robot_of(ball_role);
  if (taker_index >= 0) {
    const TrackedRobot& taker = world.ours[static_cast<std::size_t>(taker_index)];
    if (pass.active && taker.id == pass.receiver) {
      const BallTacticResult r = receive_ball(context, taker, pass.point);
      plan.add(taker.id, r.tactic, r.command, PlanOrder::kBall);
      plan.pass_line = {{world.ball.position, pass.point}};
      if (r.held) context.memory.end_pass();
    } else {
      // Passes only for a ball the taker can kick now (a moving one is trapped first), and not
      // while an opponent is at it (the kick is a poke then: no search needed).
      std::span<const PassRating> passes;
      if (!world.ball.flying &&
          world.ball.velocity.norm() <= context.params.kick.max_ball_speed_to_kick &&
          !ball_contested(context)) {
        passes = context.passes.update(world, context.ball_model, taker.id);
      }
      const BallTacticResult r = take_ball(context, taker, context.rules_for(taker), passes);
      plan.add(taker.id, r.tactic, r.command, PlanOrder::kBall);
      if (r.choice && r.choice->pass) {
        plan.pass_line = {{world.ball.position, r.choice->goal.aim}};
        const TrackedRobot* receiver = context.ours(r.choice->receiver);
        if (r.kicked) {
          context.memory.start_pass(r.choice->receiver, r.choice->goal.aim, world.time);
        } else if (receiver != nullptr && !context.is_keeper(*receiver) &&
                   plan.find(receiver->id) == nullptr) {
          // The receiver goes to the pass's point before the kick.
          const BallTacticResult rr = receive_ball(context, *receiver, r.choice->goal.aim);
          plan.add(receiver->id, rr.tactic, rr.command);
        }
      }
    }
  }
  plan_formation(context, table_, plan);
}

}  // namespace susano::ai
