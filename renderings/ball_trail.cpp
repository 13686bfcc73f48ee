// The trail is short (about 67 points a second), so a vector with erase at the front is enough.
#include "renderings/ball_trail.h"

#include <algorithm>

namespace susano::render {

void BallTrail::add(const TraceFrame& frame) {
  if (!points_.empty() && frame.t < points_.back().t) points_.clear();
  if (frame.ball) points_.push_back({frame.t, frame.ball->x, frame.ball->y});
  const double oldest = frame.t - duration_;
  const auto first_kept = std::find_if(points_.begin(), points_.end(),
                                       [oldest](const TrailPoint& p) { return p.t >= oldest; });
  points_.erase(points_.begin(), first_kept);
}

}  // namespace susano::render
