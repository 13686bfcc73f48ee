// Carrying the ball on the dribbler to a point (ball placement; the seed's DribbleShoot strategy):
// take the ball on the front, then move with it no harder than the dribbler keeps it (the
// robot's RobotDribblerSpecs envelope), stop with the ball on the point, let go and back away.
#pragma once

#include "ai/plays/play_command.h"
#include "ai/plays/play_context.h"

namespace susano::ai {

/// Tunable parameters of dribbling.
struct DribblePlayParams {
  double dribbler_speed = 10000.0;  // [rpm]
  /// Fraction of the dribbler's max_pull_acceleration used to speed up and brake with the ball
  /// (the rest is margin for noise).
  double acceleration_fraction = 0.5;
  double max_speed = 1.0;          // [m/s] with the ball
  double placed_tolerance = 0.05;  // [m] ball from the point at which it counts as placed
  double release_distance = 0.15;  // [m] backed away from the ball after placing (rules: 0.05)
};

/// Dribble for one robot.
class DribblePlay {
 public:
  explicit DribblePlay(DribblePlayParams params = {}) : params_(params) {}

  /// This tick's command to bring the ball to `point` [m] facing `orientation` [rad] at the end.
  /// status(): kDone when the ball rests within placed_tolerance of the point and the robot has
  /// backed away; kFailed when the ball is moving away fast (lost).
  PlayCommand update(const PlayContext& context, const Vec2& point, double orientation);
  PlayStatus status() const { return status_; }
  void reset();

 private:
  DribblePlayParams params_;
  PlayStatus status_ = PlayStatus::kRunning;
  int phase_ = 0;  // grab, carry, settle, release
};

}  // namespace susano::ai
