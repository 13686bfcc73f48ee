// Measurements of the tracker against the simulator's ground truth (lock-step, simulated
// vision): the scenarios of tracker_measurement_test.cpp as functions of the tracker's
// parameters and the vision's realism, so that the same code serves tests and tuning.
#pragma once

#include <cstdint>
#include <optional>

#include "common/ball_model.h"
#include "common/ids.h"

#include "ai/tracking/tracker_params.h"
#include "sim/realism.h"

namespace susano::ai::test {

/// Root mean square and maximum of a series of errors.
class ErrorStats {
 public:
  void add(double error);
  double rms() const;
  double max() const { return max_; }
  int count() const { return count_; }

 private:
  double sum_squares_ = 0.0;
  double max_ = 0.0;
  int count_ = 0;
};

/// A ball kicked at 4 m/s across the cameras' overlaps, measured while it rolls.
struct RollingBallResult {
  ErrorStats position;          // [m] while the truth is rolling
  ErrorStats velocity;          // [m/s] while the truth is rolling
  /// [m/s] while the truth is sliding, from 0.1 s after the kick or a bounce (before, no
  /// tracker can know the new velocity: the vision delay and two frames to confirm it)
  ErrorStats sliding_velocity;
};
/// `published_ball_model`: what the geometry packet tells the tracker (default: the truth).
RollingBallResult measure_rolling_ball(
    const TrackerParams& params, const sim::VisionRealism& realism, int kicks = 4,
    std::optional<BallModelParams> published_ball_model = std::nullopt);

/// 11 + 11 robots driving between random targets in Division A for `duration` [s].
struct MovingRobotsResult {
  ErrorStats position;           // [m] predicted to the observation time, against the truth then
  ErrorStats own_position;       // [m] likewise, blue (ours: predicted with its commands)
  ErrorStats opponent_position;  // [m] likewise, yellow (extrapolated)
  ErrorStats velocity;           // [m/s] likewise
  ErrorStats orientation;        // [rad] likewise
  ErrorStats filtered_position;  // [m] at the newest frame's capture time (no prediction)
  ErrorStats filtered_velocity;  // [m/s] likewise
  /// [m] the floor: the true state at the newest capture time (position, velocity and the
  /// acceleration over the tick before it) extrapolated to the observation time, against the
  /// truth then. What no filter can beat without knowing the robots' commands.
  ErrorStats oracle_position;
  /// [m] TDP eq. (13) 0.3 s ahead against the true position 0.3 s later (how far the robots'
  /// own changes of acceleration make the prediction miss, plus the tracker's jitter).
  ErrorStats prediction;
  int lost = 0;  // robot-ticks at which a robot was missing from the world state
};
MovingRobotsResult measure_moving_robots(const TrackerParams& params,
                                         const sim::VisionRealism& realism, double duration = 15.0);

/// 4 m/s chips at 45 degrees from several places in several directions.
struct ChipResult {
  int chips = 0;
  int detected = 0;            // flagged flying before the first touchdown
  int false_rolling = 0;       // ticks flagged flying that were not (the truth on the ground)
  ErrorStats detection_delay;  // [s] from the kick to the first tick flagged flying
  ErrorStats at_detection;     // [m] landing error at that tick
  /// [m] landing error at the first tick 0.2 s and 0.3 s or more after the kick (a chip not yet
  /// detected then counts with the distance from the ball's reported position to the landing
  /// point: a robot would go there)
  ErrorStats after_0_2;
  ErrorStats after_0_3;
  /// [m] landing error of the last estimate of the first touchdown (before the tracker moves on
  /// to the next hop)
  ErrorStats before_landing;
};
ChipResult measure_chips(const TrackerParams& params, const sim::VisionRealism& realism,
                         int chips = 8);

/// Straight kicks (no chip) of 1 to 6 m/s in many directions: ticks wrongly flagged flying.
int count_false_chips(const TrackerParams& params, const sim::VisionRealism& realism,
                      int kicks = 24);

/// A robot cruising at a constant 1.55 m/s: TDP eq. (13) 0.3 s ahead against where it is then.
/// Blue is ours (the tracker knows its commands), yellow the opponent.
struct PredictionJitterResult {
  ErrorStats error;         // [m] prediction minus the true position 0.3 s later
  ErrorStats acceleration;  // [m/s^2] of the reported acceleration (the truth is 0)
  /// [m] the same prediction with the acceleration of a raw second difference of the last
  /// three frames' detections instead (what the window of at least 0.1 s avoids)
  ErrorStats raw_difference_error;
};
PredictionJitterResult measure_prediction_jitter(const TrackerParams& params,
                                                 const sim::VisionRealism& realism, TeamColor team);

}  // namespace susano::ai::test
