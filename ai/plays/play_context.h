// What every play sees for one robot and one tick: the tracked world, the robot, the ball's
// predicted path, the robot's specification and the constraints the rules and the tactic put on
// its motion. Plays only read it; they answer with a PlayCommand.
#pragma once

#include "ai/ball_prediction.h"
#include "ai/navigation/motion_constraints.h"
#include "ai/world_state.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// One robot's view for one tick (team frame). References stay valid for the tick.
struct PlayContext {
  const WorldState& world;
  const TrackedRobot& robot;      // ours
  const BallTrajectory& ball;     // the ball's path from its present state (BallPredictor)
  const RobotSpecs& specs;        // our robots' specification
  MotionConstraints constraints;  // the rules' constraints for this robot (rule_constraints)
};

/// How far a play has got.
enum class PlayStatus {
  kRunning,  // still working
  kDone,     // did what it was asked (the ball was kicked, received, placed; the robot arrived)
  kFailed,   // cannot do it now (the ball went elsewhere, was lost); the tactic decides what next
};

}  // namespace susano::ai
