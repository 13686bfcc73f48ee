// The same clock when the first frame's capture time is near the observation time; otherwise
// the largest t_sent - arrival seen so far bounds the offset from below (arrival >= t_sent).
#include "ai/tracking/capture_clock.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

void CaptureClock::observe(const ClockParams& params, const SSL_DetectionFrame& frame, double now) {
  if (!std::isfinite(frame.t_capture()) || !std::isfinite(now)) return;
  if (!decided_) {
    decided_ = true;
    foreign_ = std::abs(frame.t_capture() - now) > params.same_clock_tolerance;
    offset_ = foreign_ ? -std::numeric_limits<double>::infinity() : 0.0;
  }
  if (!foreign_) return;
  const double sent =
      frame.has_t_sent() && std::isfinite(frame.t_sent()) ? frame.t_sent() : frame.t_capture();
  offset_ = std::max(offset_, sent - now);
}

}  // namespace susano::ai
