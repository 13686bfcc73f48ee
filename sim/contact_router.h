// Box2D contact callbacks: sets each pair's restitution and friction by fixture kind, lets a
// ball in the air pass over robots, goals and walls, and reports robot-robot collisions and
// every robot the ball touched during a step.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <box2d/b2_world_callbacks.h>

#include "common/geometry.h"
#include "sim/dribbler.h"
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
  /// `goal_height` and `wall_height` [m]: a ball in the air higher than them passes over the
  /// goals and the field walls. `ball_radius` [m] and the dribbler model decide how a ball
  /// bounces off a turning dribbler.
  ContactRouter(const ContactParams& params, const Ball& ball, double ball_radius,
                const std::vector<Robot>& robots, double goal_height, double wall_height,
                DribblerModel dribbler);

  void BeginContact(b2Contact* contact) override;
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;

  void EndContact(b2Contact* contact) override;

  /// Robot-robot contacts begun since the last clear.
  const std::vector<RobotContactBegin>& robot_contacts() const { return robot_contacts_; }
  void clear_robot_contacts() { robot_contacts_.clear(); }

  /// Whether the ball touched robot `index` (robot table index) since the last clear: Box2D
  /// solved a contact between them, even one that began and ended within a step (a hard
  /// impact), and where the ball was then [m].
  bool ball_touched(std::uint32_t index) const { return ball_touched_[index] != 0; }
  const Vec2& ball_touch_position(std::uint32_t index) const { return ball_touch_position_[index]; }
  void clear_ball_touches();

 private:
  const ContactParams& params_;
  const Ball& ball_;
  double ball_radius_;
  const std::vector<Robot>& robots_;
  double goal_height_;
  double wall_height_;
  DribblerModel dribbler_;
  std::vector<RobotContactBegin> robot_contacts_;
  std::vector<char> ball_touched_;         // by robot index (char: std::vector<bool> is no array)
  std::vector<Vec2> ball_touch_position_;  // [m] by robot index
  // Ball-wall contacts that began with the ball above the wall: the ball passes over the wall
  // until the contact ends, even when it comes down meanwhile (it is outside the field then).
  static constexpr std::size_t kMaxWallContacts = 8;
  std::array<const b2Contact*, kMaxWallContacts> passing_walls_{};
};

}  // namespace susano::sim
