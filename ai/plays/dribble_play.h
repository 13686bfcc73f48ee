// Carrying the ball on the dribbler to a point (ball placement; the seed's DribbleShoot strategy):
// take the ball on the front, then move with it no harder than the dribbler keeps it (the
// robot's RobotDribblerSpecs envelope), stop with the ball on the point, let go and back away.
#pragma once

#include <optional>

#include "ai/navigation/motion_control.h"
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
  /// [rad/s] the heading turns towards the final orientation at most this fast with the ball
  /// (well inside the envelope's 7.2 rad/s on the spot and its bound on an arc at max_speed).
  double max_turn_rate = 1.0;
  /// [m/s] the ball and the robot slower than this count as at rest (placed).
  double settle_speed = 0.05;
  /// [m] the robot lines up this far beyond its front behind the ball before taking it ...
  double grab_standoff = 0.05;
  double grab_speed = 0.3;               // [m/s] ... and then drives onto it at most this fast
  double grab_depth = 0.01;              // [m] aiming its front this far into the ball
  double grab_lateral_tolerance = 0.02;  // [m] of the robot from the line to the ball
  double grab_heading_tolerance = 0.1;   // [rad]
  /// Ticks in a row the ball must be on (off) the dribbler before it counts as taken (lost).
  int grab_ticks = 3;
  /// [m] the ball counts as taken once it is within this of the hold point (or the robot has
  /// stopped against it): the standoff (grab_standoff) is well outside it.
  double grab_forward = 0.02;
  /// The robot counts as stopped against the ball when it has moved less than stall_distance
  /// [m] in stall_time [s] while driving onto it.
  double stall_distance = 0.005;
  double stall_time = 0.15;
  int lost_ticks = 10;
  /// [m] a ball closer than this to a wall is first pulled out backwards, without turning,
  /// until it is this far from the walls: a robot needs its radius (0.09) plus room to turn.
  double wall_clearance = 0.25;
  /// [m] a point this close behind the robot's heading is reached backwards, without the half
  /// turn with the ball on the dribbler (a ball taken facing a wall is brought back out).
  double backward_carry_distance = 0.6;
  /// [s] the dribbler stops this long before the robot backs away.
  double release_wait = 0.1;
  double release_speed = 0.3;  // [m/s] backing away
  /// [m/s] a ball faster than this, not on the dribbler, is lost (kFailed).
  double lost_ball_speed = 1.0;
  /// [m/s] the navigation plans a speed cap this much lower (MotionControlParams'
  /// speed_cap_margin): the caps the play asks for add it back.
  double speed_cap_margin = MotionControlParams{}.speed_cap_margin;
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
  const DribblePlayParams& params() const { return params_; }
  /// True while the play carries the ball (after grabbing it, before letting go).
  bool carrying() const { return phase_ == Phase::kCarry; }
  /// True once the dribbler is off and the robot backs away (or has).
  bool released() const { return phase_ == Phase::kRelease || phase_ == Phase::kDone; }

 private:
  enum class Phase { kGrab, kCarry, kRelease, kDone };
  // Each with `ball`: the tracked ball, or where it is taken to be while carried unseen.
  PlayCommand grab(const PlayContext& context, const TrackedBall& ball, const Vec2& point);
  PlayCommand carry(const PlayContext& context, const TrackedBall& ball, const Vec2& point,
                    double orientation);
  PlayCommand release(const PlayContext& context, const TrackedBall& ball) const;
  /// `limit` [m/s] as the navigation's cap, within the context's own cap.
  std::optional<double> speed_cap(const PlayContext& context, double limit) const;

  DribblePlayParams params_;
  PlayStatus status_ = PlayStatus::kRunning;
  Phase phase_ = Phase::kGrab;
  int on_ticks_ = 0;                  // ticks in a row with the ball on the dribbler
  int off_ticks_ = 0;                 // ticks in a row without
  int grab_ticks_ = 0;                // ticks in a row with the ball taken while grabbing
  TrackedBall last_seen_;             // the last visible ball
  bool seen_ = false;                 // last_seen_ is set
  Vec2 stall_anchor_ = Vec2::Zero();  // [m] where the robot was when it last moved
  double stall_since_ = 0.0;          // [s] since when it has not moved
  bool approaching_ = false;          // lined up, driving onto the ball
  bool has_approach_ = false;         // approach_ is set
  Vec2 approach_ = Vec2::Zero();      // the direction the ball was last taken from (unit)
  double heading_ = 0.0;              // [rad] the heading commanded while carrying
  double cap_ = 0.0;                  // [m/s] the speed allowed while carrying
  double released_at_ = 0.0;          // [s] when the dribbler was switched off
  double last_time_ = -1.0;           // [s] of the last update
  double dt_ = 0.0;                   // [s] since the update before
};

}  // namespace susano::ai
