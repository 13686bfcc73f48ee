// Box2D contact callbacks: sets each pair's restitution and friction by fixture kind, lets a
// ball in the air pass over robots and goals, and reports robot-robot collisions.
#pragma once

#include <cstdint>
#include <vector>

#include <box2d/b2_world_callbacks.h>

#include "common/geometry.h"
#include "sim/sim_config.h"

namespace susano::sim {

class Ball;
class Robot;

/// A robot-robot contact that began during the last step (indices into the robot table).
struct RobotContactBegin {
  std::uint32_t robot_a = 0;
  std::uint32_t robot_b = 0;
  Vec2 point = Vec2::Zero();  // [m] midway between the centres
  double speed_a = 0.0;       // [m/s] robot a's speed towards b along the line between the centres
  double speed_b = 0.0;       // [m/s] robot b's speed towards a
};

class ContactRouter : public b2ContactListener {
 public:
  ContactRouter(const ContactParams& params, const Ball& ball, const std::vector<Robot>& robots,
                double goal_height);

  void BeginContact(b2Contact* contact) override;
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;

  /// Robot-robot contacts begun since the last clear.
  const std::vector<RobotContactBegin>& robot_contacts() const { return robot_contacts_; }
  void clear_robot_contacts() { robot_contacts_.clear(); }

 private:
  const ContactParams& params_;
  const Ball& ball_;
  const std::vector<Robot>& robots_;
  double goal_height_;
  std::vector<RobotContactBegin> robot_contacts_;
};

}  // namespace susano::sim
