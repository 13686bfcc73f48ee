// Rolling-ball prediction for the AI with the shared ER-Force two-phase model (common/ball_model):
// where a ground ball will be and how fast, where it stops, when it passes a point, and which
// phase (sliding or rolling) it is in, guessed from its recent speeds.
#pragma once

#include <optional>

#include "ai/world_state.h"
#include "common/ball_model.h"
#include "common/geometry.h"

namespace susano::ai {

/// The phase a ball is in and the speed at which that phase began, as the model needs them.
struct BallPhaseEstimate {
  BallPhase phase = BallPhase::kStopped;
  /// [m/s] speed at the start of the current phase: the slide's v0 while sliding (at least the
  /// present speed), the present speed otherwise.
  double phase_start_speed = 0.0;
};

/// The ball predicted at some time.
struct PredictedBall {
  Vec2 position = Vec2::Zero();  // [m] team frame
  Vec2 velocity = Vec2::Zero();  // [m/s]
  BallPhase phase = BallPhase::kStopped;
};

/// The straight path of a ground ball from its present state under the two-phase model. Times
/// [s] count from now, distances [m] from the present position along the present direction.
/// Holds a pointer to `model`, which must outlive the trajectory. Cheap to make (a few closed
/// forms), allocation-free.
///
/// A phase hint of kSliding with phase_start_speed v0 puts the ball (v0 - v) / A_f into a slide
/// that began at v0; a hint of kSliding whose speed is already at or below k v0 (the slide would
/// have ended) counts as rolling; kRolling is a rolling-only phase from the present speed;
/// kFlying counts as kSliding, as in BallModel (the straight model has no flight: a chipped ball
/// is predicted as if it were on the ground); a speed at or below the model's stop_speed, or
/// kStopped, is a ball at rest.
class BallTrajectory {
 public:
  BallTrajectory(const BallModel& model, const Vec2& position, const Vec2& velocity,
                 BallPhaseEstimate phase);

  /// The ball `t` [s] from now (negative and NaN count as 0; from stop_time() on, at rest on the
  /// stop point).
  PredictedBall at(double t) const;
  /// Distance [m] travelled `t` [s] from now.
  double distance_at(double t) const;
  /// The point `distance` [m] ahead on the path, clamped to [0, stop_distance()].
  Vec2 point_at_distance(double distance) const;
  /// When [s] the ball will have travelled `distance` [m], or nullopt if it stops before.
  std::optional<double> time_to_distance(double distance) const;
  /// When [s] the ball passes `point` [m], projected onto the path; nullopt when the projection is
  /// behind the ball or beyond the stop point. The lateral offset is ignored (see path_offset).
  std::optional<double> time_to_point(const Vec2& point) const;
  /// Where `point` [m] projects onto the path's line: distance ahead of the ball [m] (negative:
  /// behind it).
  double distance_along(const Vec2& point) const;
  /// Distance [m] of `point` from the path's line.
  double path_offset(const Vec2& point) const;

  /// Where the ball comes to rest [m].
  Vec2 stop_point() const { return point_at_distance(stop_distance_); }
  /// Distance [m] to the stop point.
  double stop_distance() const { return stop_distance_; }
  /// Time [s] until the ball is at rest.
  double stop_time() const { return stop_time_; }

  const Vec2& position() const { return origin_; }
  /// Unit vector of the motion (+x for a ball at rest).
  const Vec2& direction() const { return direction_; }
  double speed() const { return speed_; }
  /// The phase the ball is in now (after the hint's corrections).
  BallPhase phase() const { return phase_; }
  /// The model the trajectory follows.
  const BallModel& model() const { return *model_; }

 private:
  const BallModel* model_;
  Vec2 origin_;
  Vec2 direction_;
  double speed_ = 0.0;
  BallPhase phase_ = BallPhase::kStopped;
  // The model's run that the ball is in: started at run_speed_ in run_start_, run_time_ [s] and
  // run_distance_ [m] ago.
  BallPhase run_start_ = BallPhase::kStopped;
  double run_speed_ = 0.0;
  double run_time_ = 0.0;
  double run_distance_ = 0.0;
  double stop_time_ = 0.0;
  double stop_distance_ = 0.0;
};

/// When the ball's phase changes, as the estimator sees it in the tracked velocity.
struct BallPhaseEstimatorParams {
  /// A speed rising faster than this [m/s^2] between two updates starts a new sliding phase from
  /// the new speed (a kick or a push; a collision also leaves the ball sliding, docs/physics.md
  /// section 3). Well above the model's decelerations and the tracker's velocity noise (about
  /// 0.05 m/s per 15 ms tick, 3 m/s^2), well below a kick's (hundreds of m/s^2). Susano's choice.
  double kick_acceleration = 5.0;
  /// A speed above the current run's peak by more than this [m/s] starts a new sliding phase
  /// (a push, or a kick the acceleration test missed); smaller excesses are taken for noise and
  /// only raise the peak of a sliding run. About the tracker's speed noise; Susano's choice.
  double speed_noise = 0.05;
  /// A turn of the ball's direction by more than this [rad] between two updates is an impact
  /// (robot, wall): a new sliding phase from the speed after it. Susano's choice.
  double impact_angle = to_radians(15.0);
  /// Turns are ignored unless the ball is faster than this [m/s] before and after, because the
  /// direction of a slow ball is mostly noise. Susano's choice.
  double impact_min_speed = 0.3;
  /// A ball reported higher than this [m] is flying (chipped). Above the vision noise of a ball
  /// on the ground; the model's min_hop_height is 0.01. Susano's choice.
  double flying_height = 0.02;
  /// The phase of a ball first seen moving, whose history is unknown: rolling (Susano's choice:
  /// a ball slides for a fraction of a second after a kick and rolls for seconds, so a ball seen
  /// at a random moment is most likely rolling).
  BallPhase unknown_history_phase = BallPhase::kRolling;
};

/// Guesses the phase from recent speeds, since vision does not report it: sliding while the speed
/// is above k_switch times the peak of the current run, rolling below; kicks, pushes and impacts
/// start a new run (docs/ai.md section 6). An invisible ball keeps the last estimate.
class BallPhaseEstimator {
 public:
  explicit BallPhaseEstimator(BallPhaseEstimatorParams params = {}) : params_(params) {}

  /// One observation of the ball at `time` [s]; `model` gives k_switch and stop_speed.
  BallPhaseEstimate update(const TrackedBall& ball, double time, const BallModel& model);
  BallPhaseEstimate estimate() const { return estimate_; }
  const BallPhaseEstimatorParams& params() const { return params_; }
  /// Forget the history.
  void reset();

 private:
  BallPhaseEstimatorParams params_;
  BallPhaseEstimate estimate_;
  bool started_ = false;
  double last_time_ = 0.0;  // [s]
  Vec2 last_velocity_ = Vec2::Zero();
  double peak_speed_ = 0.0;    // [m/s] of the current run (the slide's v0)
  bool rolling_only_ = false;  // the current run started rolling (after a landing or unknown)
  bool flying_ = false;        // the last observation was in the air
};

/// Ball prediction for one team: owns the ball model (rebuilt when the world's parameters
/// change) and the phase estimator, and hands out the present trajectory. Allocation-free per
/// update unless the model's parameters change.
class BallPredictor {
 public:
  explicit BallPredictor(BallPhaseEstimatorParams params = {});

  /// One tick: take the world's ball model (ignored, keeping the previous one, when
  /// ball_model_params_problem rejects it) and observe the ball.
  void update(const WorldState& world);
  /// The ball's path from its last observed state; valid until this predictor changes.
  BallTrajectory trajectory() const;
  BallPhaseEstimate phase() const { return estimator_.estimate(); }
  const BallModel& model() const { return model_; }

 private:
  BallModel model_;
  std::optional<BallModelParams> rejected_;  // last parameters that failed validation
  BallPhaseEstimator estimator_;
  Vec2 position_ = Vec2::Zero();
  Vec2 velocity_ = Vec2::Zero();
};

}  // namespace susano::ai
