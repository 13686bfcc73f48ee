// Interception by sampling the ball's path (TIGERs): the robot's bang-bang time against the
// ball's time at each sample, the first early sample refined by bisection, a hysteresis on top.
#include "ai/interception.h"

#include <algorithm>
#include <cmath>

#include "ai/bang_bang.h"

namespace susano::ai {

namespace {

/// Smallest sample spacing [m] used whatever the parameters say, so that a zero or negative
/// step cannot make the search endless.
constexpr double kMinSampleStep = 1e-3;
/// Bound on the bisection steps (a step of 0.3 m to 1e-3 m takes 9).
constexpr int kMaxRefineIterations = 40;

}  // namespace

std::string_view to_string(InterceptionKind kind) {
  switch (kind) {
    case InterceptionKind::kBeforeBall:
      return "before_ball";
    case InterceptionKind::kLate:
      return "late";
    case InterceptionKind::kStopPoint:
      return "stop_point";
    case InterceptionKind::kPathEnd:
      return "path_end";
  }
  return "late";
}

Interception interception_at(const BallTrajectory& ball, double distance,
                             const Vec2& robot_position, const Vec2& robot_velocity,
                             const RobotLimits& limits, double min_slack) {
  Interception i;
  const double stop = ball.stop_distance();
  i.distance = std::clamp(std::isnan(distance) ? 0.0 : distance, 0.0, stop);
  i.point = ball.point_at_distance(i.distance);
  i.ball_time = i.distance >= stop ? ball.stop_time()
                                   : ball.time_to_distance(i.distance).value_or(ball.stop_time());
  i.robot_time = bang_bang_time_2d(robot_position, i.point, robot_velocity, limits);
  i.slack = i.ball_time - i.robot_time;
  if (i.distance >= stop) {
    i.kind = InterceptionKind::kStopPoint;
  } else {
    i.kind = i.slack >= min_slack ? InterceptionKind::kBeforeBall : InterceptionKind::kLate;
  }
  return i;
}

Interception find_interception(const BallTrajectory& ball, const Vec2& robot_position,
                               const Vec2& robot_velocity, const RobotLimits& limits,
                               const InterceptionParams& params, double max_distance) {
  const double min_slack = params.min_slack;
  const auto at = [&](double d) {
    return interception_at(ball, d, robot_position, robot_velocity, limits, min_slack);
  };
  const double stop = ball.stop_distance();
  const double limit = std::isnan(max_distance) ? stop : std::clamp(max_distance, 0.0, stop);
  if (limit <= 0.0) {
    Interception here = at(0.0);
    if (stop > 0.0) here.kind = InterceptionKind::kPathEnd;  // cut at the ball itself
    return here;
  }

  // Samples at 0, step, 2 step, ..., limit (the last one shorter).
  const int max_samples = std::max(params.max_samples, 1);
  double step = std::max(params.sample_step, kMinSampleStep);
  int intervals = static_cast<int>(std::ceil(limit / step));
  if (intervals > max_samples) {
    intervals = max_samples;
    step = limit / intervals;
  }
  double late_distance = 0.0;
  for (int n = 0; n <= intervals; ++n) {
    const double d = std::min(n * step, limit);
    const Interception sample = at(d);
    if (sample.slack >= min_slack) {
      if (n == 0) return sample;  // early at the ball itself
      // Bisection between the late sample before and this early one.
      double lo = late_distance;
      double hi = d;
      Interception best = sample;
      const double tolerance = std::max(params.refine_tolerance, 1e-9);
      for (int k = 0; k < kMaxRefineIterations && hi - lo > tolerance; ++k) {
        const double mid = 0.5 * (lo + hi);
        const Interception m = at(mid);
        if (m.slack >= min_slack) {
          hi = mid;
          best = m;
        } else {
          lo = mid;
        }
      }
      if (best.kind == InterceptionKind::kStopPoint && best.distance < stop) {
        best.kind = InterceptionKind::kBeforeBall;
      }
      return best;
    }
    late_distance = d;
  }
  // Late everywhere: the stop point (the ball waits there), or the end of the searched path.
  Interception fallback = at(limit);
  if (limit < stop) fallback.kind = InterceptionKind::kPathEnd;
  return fallback;
}

Interception keep_or_replace(const Interception& candidate,
                             const std::optional<Vec2>& previous_point, const BallTrajectory& ball,
                             const Vec2& robot_position, const Vec2& robot_velocity,
                             const RobotLimits& limits, double min_slack,
                             const InterceptionHysteresisParams& hysteresis) {
  if (!previous_point || !is_finite(*previous_point)) return candidate;
  const double along = ball.distance_along(*previous_point);
  const bool on_path = ball.path_offset(*previous_point) <= hysteresis.max_path_offset &&
                       along >= 0.0 && along <= ball.stop_distance() + hysteresis.max_path_offset;
  if (!on_path) return candidate;
  const Interception previous =
      interception_at(ball, along, robot_position, robot_velocity, limits, min_slack);
  const bool still_good = previous.kind == InterceptionKind::kBeforeBall ||
                          previous.kind == InterceptionKind::kStopPoint;
  if (!still_good) return candidate;
  if (candidate.ball_time <= previous.ball_time - hysteresis.min_time_gain) return candidate;
  return previous;
}

Interception InterceptionTarget::update(const BallTrajectory& ball, const Vec2& robot_position,
                                        const Vec2& robot_velocity, const RobotLimits& limits,
                                        double max_distance) {
  const Interception candidate =
      find_interception(ball, robot_position, robot_velocity, limits, params_, max_distance);
  std::optional<Vec2> previous;
  if (target_) previous = target_->point;
  target_ = keep_or_replace(candidate, previous, ball, robot_position, robot_velocity, limits,
                            params_.min_slack, hysteresis_);
  return *target_;
}

}  // namespace susano::ai
