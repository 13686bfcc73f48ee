// Where a robot can meet a moving ball (TIGERs' approach): the earliest point on the ball's path
// that the robot reaches, and stops on, sooner than the ball; else where the ball stops. With a
// hysteresis that keeps a chosen target unless a new one is clearly better.
#pragma once

#include <limits>
#include <optional>
#include <string_view>

#include "ai/ball_prediction.h"
#include "common/geometry.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// How the path is searched.
struct InterceptionParams {
  /// Spacing [m] of the sampled points along the ball's path. TIGERs sample about every 0.3 m
  /// (docs/ai.md section 7); Susano samples finer and then refines the crossing by bisection.
  double sample_step = 0.1;
  /// At most this many samples per path (bounded work per robot and tick); a longer path is
  /// sampled more coarsely.
  int max_samples = 200;
  /// The robot must be at the point at least this long [s] before the ball: vision delay
  /// (35 ms, docs/physics.md section 7), one control tick (15 ms) and about 50 ms to turn and
  /// settle (Susano's choice).
  double min_slack = 0.1;
  /// Precision [m] of the bisection between the last late sample and the first early one.
  double refine_tolerance = 0.005;
};

/// What the point is.
enum class InterceptionKind {
  kBeforeBall,  // the robot gets there min_slack or more before the ball
  kLate,        // a point the robot reaches too late (only from interception_at)
  kStopPoint,   // where the ball comes to rest: the robot gets it there whenever it arrives
  kPathEnd,     // nowhere in time before the search's max_distance: the point there
};
std::string_view to_string(InterceptionKind kind);

/// A point on the ball's path with both arrival times, for the robot and for annotations.
struct Interception {
  Vec2 point = Vec2::Zero();  // [m] team frame, on the ball's path
  double distance = 0.0;      // [m] along the path from the ball
  double ball_time = 0.0;     // [s] until the ball gets there
  double robot_time = 0.0;    // [s] until the robot gets there and stops (bang_bang_time_2d)
  double slack = 0.0;         // [s] ball_time - robot_time (positive: the robot is early)
  InterceptionKind kind = InterceptionKind::kStopPoint;
};

/// The robot (at `robot_position` [m], moving at `robot_velocity` [m/s], with `limits`) against
/// the ball at `distance` [m] along `ball`'s path (clamped to the path). The robot's centre goes
/// to the point. Kind kStopPoint at (or beyond) the stop point, else kBeforeBall when the slack
/// is at least `min_slack` [s], else kLate.
Interception interception_at(const BallTrajectory& ball, double distance,
                             const Vec2& robot_position, const Vec2& robot_velocity,
                             const RobotLimits& limits, double min_slack);

/// The earliest point of `ball`'s path (within `max_distance` [m] of the ball, e.g. where it
/// leaves the field) with slack >= min_slack: the path is sampled every sample_step from the
/// ball to its stop point, and the first early sample is refined by bisection against the late
/// one before it. A point the sampling steps over (an early window narrower than a step) can be
/// missed. If no sample is early: the stop point, or the point at max_distance when the path is
/// cut there. A ball at rest gives its own position (kStopPoint).
Interception find_interception(const BallTrajectory& ball, const Vec2& robot_position,
                               const Vec2& robot_velocity, const RobotLimits& limits,
                               const InterceptionParams& params = {},
                               double max_distance = std::numeric_limits<double>::infinity());

/// When a new target replaces the previous one.
struct InterceptionHysteresisParams {
  /// The new target must be reached by the ball at least this much sooner [s] (TIGERs keep the
  /// previous target unless a new one is clearly better; the value is Susano's choice: about
  /// seven AI ticks, more than the jitter of a sampled, noisy search).
  double min_time_gain = 0.1;
  /// The previous target still lies on the path when within this distance [m] of the path's
  /// line (a ball that turned has a new path). About a robot radius; Susano's choice.
  double max_path_offset = 0.09;
};

/// Keeps `previous_point` [m] when it is still valid and `candidate` is not clearly better;
/// returns the previous point re-evaluated on the present path (projected onto it) then.
/// Valid: on the path (within max_path_offset of its line, not behind the ball, not beyond the
/// stop point by more than max_path_offset) and either still early by min_slack [s] or the stop
/// point. Clearly better: the ball reaches the candidate at least min_time_gain sooner.
Interception keep_or_replace(const Interception& candidate,
                             const std::optional<Vec2>& previous_point, const BallTrajectory& ball,
                             const Vec2& robot_position, const Vec2& robot_velocity,
                             const RobotLimits& limits, double min_slack,
                             const InterceptionHysteresisParams& hysteresis);

/// One robot's interception target over ticks: find_interception, then keep_or_replace against
/// the previous tick's target.
class InterceptionTarget {
 public:
  explicit InterceptionTarget(InterceptionParams params = {},
                              InterceptionHysteresisParams hysteresis = {})
      : params_(params), hysteresis_(hysteresis) {}

  /// This tick's target for the robot.
  Interception update(const BallTrajectory& ball, const Vec2& robot_position,
                      const Vec2& robot_velocity, const RobotLimits& limits,
                      double max_distance = std::numeric_limits<double>::infinity());
  /// The last target, if any.
  const std::optional<Interception>& target() const { return target_; }
  /// Forget the target (e.g. when the robot gets another task).
  void reset() { target_.reset(); }

 private:
  InterceptionParams params_;
  InterceptionHysteresisParams hysteresis_;
  std::optional<Interception> target_;
};

}  // namespace susano::ai
