// One hypothesis of where a ball is: a ground filter, and once the detections show a chip, the
// fitted flight and its hops. The tracker keeps several (the ball, false detections, a kicked
// ball that has just left its old track) and picks one.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "ai/tracking/ball_filter.h"
#include "ai/tracking/ball_flight.h"
#include "ai/tracking/camera_model.h"
#include "ai/tracking/chip_fit.h"
#include "ai/tracking/tracker_params.h"
#include "common/ball_model.h"

namespace susano::ai {

/// What every ball track needs to know besides its own state.
struct BallContext {
  const BallFilterParams& ball;
  const ChipParams& chip;
  const BallModel& model;
  double ball_radius = 0.0215;  // [m]
};

/// Where a ball track began when it continues the ball after a kick or an impact: the old
/// track's last detection, and its motion then.
struct KickOrigin {
  double time = 0.0;                                   // [s] of the old track's last detection
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m] the old track's estimate then
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s] and its velocity
};

/// A ball track's state at some time (field frame).
struct BallTrackEstimate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();       // [m] ground point below the ball
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();       // [m/s] horizontal
  double z = 0.0;                                           // [m] height of its lowest point
  double vz = 0.0;                                          // [m/s] upward
  bool flying = false;                                      // a chip in the air
  bool sliding = false;                                     // on the ground, in the sliding phase
  Eigen::Vector2d landing_point = Eigen::Vector2d::Zero();  // [m] while flying
  double landing_time = 0.0;                                // [s] while flying
};

class BallTrack {
 public:
  /// A new track at its first detection `seen` [m] at `t` [s] (from `camera`, null when its
  /// calibration is unknown). With an `origin`, it began where the ball was, so it is the ball
  /// after a kick or an impact: it slides, and it may be a chip, kicked from the origin some
  /// time between the origin's time and `t`.
  void start(const BallContext& context, double t, const TrackingCamera* camera,
             const Eigen::Vector2d& seen, const std::optional<KickOrigin>& origin);
  /// [m] where `camera` (null: unknown) would report this ball at `t` [s].
  Eigen::Vector2d expected_detection(const BallContext& context, const TrackingCamera* camera,
                                     double t) const;
  /// [m] how far from expected_detection a detection at `t` [s] may be to belong here.
  double gate(const BallContext& context, double t) const;
  /// One detection of this ball.
  void update(const BallContext& context, double t, const TrackingCamera* camera,
              const Eigen::Vector2d& seen);
  /// This track takes over the ball from `old` at `t` [s]. Unless the velocity changed by
  /// kick_speed_change or more (a kick, a bounce), nothing happened to the ball (a duplicate,
  /// a track lost for a frame): it keeps the old track's phase and is no chip.
  void take_over(const BallContext& context, const BallTrack& old, double t);
  /// The track's state at `t` [s] (extrapolated by the ball model or the flight and its hops).
  BallTrackEstimate estimate_at(const BallContext& context, double t) const;

  /// [s] capture times of the first and the latest detection.
  double born() const { return born_; }
  double last_update() const { return last_update_; }
  /// Detections at distinct capture times (two cameras at the same time count once).
  int distinct_updates() const { return distinct_updates_; }
  bool from_kick() const { return from_kick_; }
  bool flying() const { return flight_.has_value(); }
  /// The current hop, while flying.
  const std::optional<BallFlight>& flight() const { return flight_; }

  /// Kick times tried at once for a kicked ball, spread between the old track's last
  /// detection and this track's first: for each, a chip and a ground ball that start on the
  /// carpet at the old ball.
  static constexpr int kKickTimes = 4;

 private:
  void test_for_chip(const BallContext& context);
  /// [m^2/s^3] the ground filter's process noise now: higher while a chip is not ruled out.
  double acceleration_noise(const BallContext& context) const;
  void follow_hops(const BallContext& context, double t);
  void add_to_fits(const BallContext& context, double t, const TrackingCamera* camera,
                   const Eigen::Vector2d& seen);

  BallFilter ground_;
  std::array<ChipFitter, kKickTimes> chip_fits_{};
  std::array<KickedGroundFitter, kKickTimes> ground_fits_{};
  int hypotheses_ = 0;  // fits in use
  int chosen_fit_ = 0;  // the chip fit that follows the flight
  std::optional<BallFlight> flight_;
  bool testing_for_chip_ = false;
  bool from_kick_ = false;
  double born_ = 0.0;
  double last_update_ = 0.0;
  int distinct_updates_ = 0;
};

}  // namespace susano::ai
