// The tracker against the simulator's ground truth under the `realistic` vision preset (noise,
// missed and false detections, 35 ms delay): RMS errors of a rolling ball and of moving robots,
// the landing error of 4 m/s chips, and the jitter of a TDP eq. (13) prediction 0.3 s ahead.
// The figures are printed; docs/ai/tracker.md reports them.
#include <gtest/gtest.h>

#include <cstdio>

#include "tracker_measurement.h"

namespace susano::ai {
namespace {

using namespace test;

const sim::VisionRealism kRealistic = sim::realism_presets::realistic().vision;

void print(const char* what, const RollingBallResult& r) {
  std::printf(
      "%s: position RMS %.2f mm (max %.1f), velocity RMS %.3f m/s (max %.3f) over %d "
      "ticks; while sliding: velocity RMS %.3f m/s\n",
      what, r.position.rms() * 1e3, r.position.max() * 1e3, r.velocity.rms(), r.velocity.max(),
      r.position.count(), r.sliding_velocity.rms());
}

TEST(TrackerMeasurement, RollingBall) {
  const RollingBallResult r = measure_rolling_ball(TrackerParams{}, kRealistic);
  print("rolling ball", r);
  EXPECT_GT(r.position.count(), 500);
  EXPECT_LE(r.position.rms(), 0.005);
  EXPECT_LE(r.velocity.rms(), 0.1);
}

TEST(TrackerMeasurement, RollingBallUnderAWrongPublishedModel) {
  // The geometry packet publishes TIGERs' model (rolling 0.26 m/s^2, k 0.64) while the ball
  // follows ER-Force's (0.33, 0.70): the filter's process noise must absorb the difference.
  const RollingBallResult r =
      measure_rolling_ball(TrackerParams{}, kRealistic, 4, ball_presets::tigers());
  print("rolling ball, TIGERs' model published", r);
  EXPECT_LE(r.position.rms(), 0.005);
  EXPECT_LE(r.velocity.rms(), 0.1);
}

TEST(TrackerMeasurement, MovingRobots) {
  const MovingRobotsResult r = measure_moving_robots(TrackerParams{}, kRealistic);
  std::printf(
      "moving robots (11 + 11, %d robot-ticks): at the capture time: position RMS %.2f mm, "
      "velocity RMS %.3f m/s; predicted to the observation time: ours (with commands) "
      "%.2f mm, theirs %.2f mm (max of all %.1f), velocity RMS %.3f m/s, orientation RMS "
      "%.4f rad; floor of the prediction (true state extrapolated) %.2f mm; eq. (13) "
      "0.3 s ahead %.0f mm\n",
      r.position.count(), r.filtered_position.rms() * 1e3, r.filtered_velocity.rms(),
      r.own_position.rms() * 1e3, r.opponent_position.rms() * 1e3, r.position.max() * 1e3,
      r.velocity.rms(), r.orientation.rms(), r.oracle_position.rms() * 1e3,
      r.prediction.rms() * 1e3);
  EXPECT_EQ(r.lost, 0);
  EXPECT_LE(r.filtered_position.rms(), 0.003);
  EXPECT_LE(r.own_position.rms(), 0.003);
  // The opponent's changes of acceleration within the 45 ms the prediction spans cannot be
  // seen in time; bounded against regressions.
  EXPECT_LE(r.opponent_position.rms(), 0.007);
}

TEST(TrackerMeasurement, ChipLanding) {
  const ChipResult r = measure_chips(TrackerParams{}, kRealistic, 16);
  std::printf(
      "4 m/s chips: %d of %d detected, %.3f s after the kick (RMS, max %.3f); landing "
      "error at detection %.3f m RMS (max %.3f), 0.2 s after the kick %.3f m (max %.3f), "
      "0.3 s after %.3f m (max %.3f), last estimate before the touchdown %.3f m (max "
      "%.3f)\n",
      r.detected, r.chips, r.detection_delay.rms(), r.detection_delay.max(), r.at_detection.rms(),
      r.at_detection.max(), r.after_0_2.rms(), r.after_0_2.max(), r.after_0_3.rms(),
      r.after_0_3.max(), r.before_landing.rms(), r.before_landing.max());
  EXPECT_EQ(r.detected, r.chips);
  EXPECT_LE(r.detection_delay.max(), 0.35);
  EXPECT_LE(r.after_0_3.rms(), 0.15);
  EXPECT_LE(r.before_landing.max(), 0.15);
}

TEST(TrackerMeasurement, StraightKicksAreNotChips) {
  const int flagged = count_false_chips(TrackerParams{}, kRealistic, 96);
  std::printf("96 straight kicks of 1 to 6 m/s: %d ticks flagged flying\n", flagged);
  EXPECT_EQ(flagged, 0);
}

TEST(TrackerMeasurement, LinearPredictionJitter) {
  for (TeamColor team : kTeamColors) {
    const PredictionJitterResult r = measure_prediction_jitter(TrackerParams{}, kRealistic, team);
    std::printf(
        "eq. (13) 0.3 s ahead of a robot at 1.55 m/s (%s): error RMS %.1f mm (max %.1f) "
        "over %d ticks, reported acceleration RMS %.2f m/s^2 (max %.2f); with a raw "
        "second difference instead: %.0f mm RMS\n",
        team == TeamColor::kBlue ? "ours, with commands" : "theirs", r.error.rms() * 1e3,
        r.error.max() * 1e3, r.error.count(), r.acceleration.rms(), r.acceleration.max(),
        r.raw_difference_error.rms() * 1e3);
    EXPECT_LE(r.error.rms(), team == TeamColor::kBlue ? 0.01 : 0.03);
    EXPECT_GT(r.raw_difference_error.rms(), 10.0 * r.error.rms());
  }
}

}  // namespace
}  // namespace susano::ai
