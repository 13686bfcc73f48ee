// Things that happen during physics steps and that the referee and statistics need to know.
#pragma once

#include "common/geometry.h"
#include "common/ids.h"

namespace susano::sim {

enum class SimEventType {
  kTouch,           // a robot started touching the ball
  kKick,            // a robot's kicker fired
  kRobotCollision,  // two robots started touching
};

struct SimEvent {
  SimEventType type = SimEventType::kTouch;
  double time = 0.0;             // [s] simulated time after the step
  RobotId robot;                 // who touched, kicked, or the first robot
  RobotId other;                 // kRobotCollision: the second robot
  Vec2 position = Vec2::Zero();  // [m] ball (touch, kick) or contact point
  /// kKick: 3D ball speed right after the kick [m/s]. kRobotCollision: relative speed of the
  /// two robots along the line between their centres, positive when approaching [m/s].
  double speed = 0.0;
  double kick_angle = 0.0;  // kKick: [degree] above the ground
  /// kRobotCollision: each robot's speed along the line between the centres towards the other
  /// [m/s].
  double robot_speed = 0.0;
  double other_speed = 0.0;
};

}  // namespace susano::sim
