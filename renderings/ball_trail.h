// The ball's recent positions, for drawing its trail.
#pragma once

#include <span>
#include <vector>

#include "common/trace.h"
#include "renderings/style.h"

namespace susano::render {

/// One remembered ball position [s, m].
struct TrailPoint {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
};

/// Keeps the ball positions of the last `duration` seconds. Time going backwards (a new trace
/// or a jump) starts over.
class BallTrail {
 public:
  explicit BallTrail(double duration = style::kTrailDuration) : duration_(duration) {}

  /// Remembers the frame's ball (if it was seen) and forgets points older than the duration.
  void add(const TraceFrame& frame);
  void clear() { points_.clear(); }
  std::span<const TrailPoint> points() const { return points_; }
  double duration() const { return duration_; }

 private:
  double duration_;
  std::vector<TrailPoint> points_;
};

}  // namespace susano::render
