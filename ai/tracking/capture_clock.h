// Capture times (t_capture, stamped by the vision) on the observation's clock. In Susano's
// lock-step match both are simulated time; a vision that stamps UNIX time (or another machine's
// clock) is mapped by the offset that t_sent reveals: a frame cannot arrive before it was sent.
#pragma once

#include "ai/tracking/tracker_params.h"
#include "messages_robocup_ssl_detection.pb.h"

namespace susano::ai {

class CaptureClock {
 public:
  /// Forgets the offset.
  void reset() { decided_ = false; }
  /// Takes a frame that arrived by observation time `now` [s] into account.
  void observe(const ClockParams& params, const SSL_DetectionFrame& frame, double now);
  /// [s] the frame's capture time on the observation clock.
  double capture_time(const SSL_DetectionFrame& frame) const { return frame.t_capture() - offset_; }
  /// [s] vision clock minus observation clock (0 on one clock).
  double offset() const { return offset_; }
  /// True when the two clocks differ (the offset is estimated).
  bool foreign() const { return foreign_; }

 private:
  bool decided_ = false;
  bool foreign_ = false;
  double offset_ = 0.0;
};

}  // namespace susano::ai
