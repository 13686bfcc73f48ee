// Everything a strategy works with for one tick: the tracked world, the ball's path, the
// possession estimate, the parameters, and the team's tools (each robot's plays, the role
// assigner, the pass sampler, the game memory).
#pragma once

#include "ai/ai_params.h"
#include "ai/ball_prediction.h"
#include "ai/evaluation/pass_sampler.h"
#include "ai/navigation/motion_constraints.h"
#include "ai/plays/play_context.h"
#include "ai/possession.h"
#include "ai/roles/role_assignment.h"
#include "ai/strategies/game_memory.h"
#include "ai/tactics/robot_skills.h"
#include "ai/world_state.h"

namespace susano::ai {

/// One tick's context. References stay valid for the tick.
struct StrategyContext {
  const WorldState& world;
  const BallTrajectory& ball;   // the ball's path from its tracked state
  const BallModel& ball_model;  // the model the path comes from
  Possession possession;        // TDP eq. (1)-(8), this tick
  const AiParams& params;
  SkillBank& skills;
  RoleAssigner& roles;
  PassSampler& passes;
  GameMemory& memory;

  /// True for the referee's goalkeeper of ours.
  bool is_keeper(const TrackedRobot& robot) const { return robot.id == world.our_keeper; }
  /// The rules' constraints on `robot` in this tick's situation, with the set pieces' speed
  /// cap (StrategyParams::set_piece_max_speed) outside RUNNING.
  MotionConstraints rules_for(const TrackedRobot& robot) const {
    MotionConstraints c = rule_constraints(world.situation, is_keeper(robot), world, params.rules);
    if (world.situation != GameSituation::kRunning && world.situation != GameSituation::kHalt &&
        !c.max_speed) {
      c.max_speed = params.strategies.set_piece_max_speed;
    }
    return c;
  }
  /// The play context of `robot` under `constraints`.
  PlayContext play_context(const TrackedRobot& robot, const MotionConstraints& constraints) const {
    return PlayContext{world, robot, ball, params.robot, constraints};
  }
  /// Our robot `id`, or nullptr when it is not on the field.
  const TrackedRobot* ours(std::uint32_t id) const {
    for (const TrackedRobot& r : world.ours) {
      if (r.id == id) return &r;
    }
    return nullptr;
  }
};

}  // namespace susano::ai
