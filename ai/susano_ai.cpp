#include "ai/susano_ai.h"

#include <algorithm>
#include <array>
#include <iterator>

#include "common/robots_on_field.h"

namespace susano::ai {

namespace {
constexpr std::array<PlanOrder, 3> kOrders = {PlanOrder::kKeeper, PlanOrder::kBall,
                                              PlanOrder::kSupport};
}  // namespace

SusanoAi::SusanoAi(const AiParams& params)
    : params_(params),
      tracker_(params.tracker),
      ball_in_play_(params.strategies.ball_in_play),
      possession_(params.possession),
      ball_predictor_(params.ball_phase),
      navigator_(params.robot, params.navigation),
      roles_(params.roles),
      passes_(params.pass),
      skills_(params),
      memory_(params.strategies.attack),
      dribble_guard_(params.dribble_guard) {}

void SusanoAi::tick(const Observation& observation, TeamCommand& command) {
  // A copy (its buffers reused: no allocation once warm) whose situation says when a set
  // piece's ball is in play, which the referee's command does not.
  world_ = tracker_.update(observation);
  world_.situation = ball_in_play_.update(world_);
  keep_robots_on_field(observation);
  const WorldState& world = world_;
  const TeamFrame frame(observation.own_goal_on_positive_x);
  const Possession possession = possession_.update(world);
  ball_predictor_.update(world);
  const BallTrajectory ball = ball_predictor_.trajectory();
  memory_.update(world);
  navigator_.begin_tick(world);
  StrategyContext context{
      world, ball, ball_predictor_.model(), possession, params_, skills_, roles_, passes_, memory_};
  super_.plan(context, plan_);
  dribble_guard_.update(world, params_.robot);
  dribble_guard_.apply(world, plan_);
  execute(frame, command);
  annotate(frame, command);
  tracker_.set_commands(command, observation.time);
}

void SusanoAi::keep_robots_on_field(const Observation& observation) {
  // The simulator rejects a command for a robot that is not on the field: a robot that vision
  // lost is gone, and beyond the referee's max_allowed_bots the team gives up the robots the
  // match takes off for a card (common/robots_on_field.h).
  std::vector<TrackedRobot>& ours = world_.ours;
  const double absent = params_.strategies.robot_absent_after;
  std::erase_if(ours, [&](const TrackedRobot& r) { return world_.time - r.last_seen > absent; });
  if (!observation.referee) return;
  keep_allowed_robots(ours, *observation.referee, observation.own_color,
                      [](const TrackedRobot& r) { return r.id; });
}

void SusanoAi::execute(const TeamFrame& frame, TeamCommand& command) {
  // Navigation in order: the keeper, the robot at the ball, then the others avoid their paths.
  for (const PlanOrder order : kOrders) {
    for (std::size_t i = 0; i < plan_.count; ++i) {
      const RobotPlan& p = plan_.robots[i];
      if (p.order != order) continue;
      const MotionCommand motion = p.command.motion == PlayMotion::kStop
                                       ? navigator_.stop(p.id)
                                       : navigator_.move(p.id, p.command.move);
      RobotCommand rc = to_robot_command(p.id, motion, frame);
      rc.kick_speed = p.command.kick_speed;
      rc.kick_angle = p.command.kick_angle;
      rc.dribbler_speed = p.command.dribbler_speed;
      command.robots.push_back(rc);
    }
  }
}

void SusanoAi::annotate(const TeamFrame& frame, TeamCommand& command) const {
  Annotations& a = command.annotations;
  a.strategy = plan_.strategy;
  a.possession = to_string(possession_.estimate());
  for (std::size_t i = 0; i < plan_.count; ++i) {
    const RobotPlan& p = plan_.robots[i];
    RobotAnnotation& r = a.robots.emplace_back();
    r.id = p.id;
    r.tactic = p.tactic;
    r.play = p.command.play;
    if (p.command.motion == PlayMotion::kMove) {
      const NavigationResult& nav = navigator_.result(p.id);
      r.target = frame.to_field(nav.valid ? nav.target : p.command.move.target);
    }
  }
  if (plan_.pass_line) {
    a.pass_line = {
        {frame.to_field(plan_.pass_line->first), frame.to_field(plan_.pass_line->second)}};
  }
  if (plan_.intercept_point) a.intercept_point = frame.to_field(*plan_.intercept_point);
}

}  // namespace susano::ai
