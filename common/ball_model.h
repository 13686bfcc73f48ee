// The ball model shared by the simulator (as its truth) and the AI (as its prediction):
// the ER-Force two-phase straight model and the fixed-loss chip model (docs/physics.md sections
// 3-4), as closed-form functions.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace susano {

/// SSL_BallModelStraightTwoPhase. Decelerations are positive magnitudes here; on the wire
/// (SSL_GeometryData.models) they are negative, as SSL-Vision publishes them.
struct StraightTwoPhaseParams {
  double acc_slide = 2.79;  // [m/s^2] deceleration while sliding (A_f)
  double acc_roll = 0.33;   // [m/s^2] deceleration while rolling (A_s)
  /// Sliding ends when the speed falls to k_switch times the phase's start speed.
  double k_switch = 0.70;

  bool operator==(const StraightTwoPhaseParams&) const = default;
};

/// SSL_BallModelChipFixedLoss: velocity factors applied at each touchdown of a chipped ball.
struct ChipFixedLossParams {
  double damping_xy_first_hop = 0.6;   // v_xy factor at the first touchdown
  double damping_xy_other_hops = 0.6;  // v_xy factor at later touchdowns
  double damping_z = 0.7;              // v_z factor at every touchdown

  bool operator==(const ChipFixedLossParams&) const = default;
};

/// Everything the ball model needs. Presets are named after their sources.
struct BallModelParams {
  std::string name = "erforce_field";
  StraightTwoPhaseParams straight;
  ChipFixedLossParams chip;
  double stop_speed = 0.01;      // [m/s] below this the ball stops (settles into the carpet)
  double min_hop_height = 0.01;  // [m] a hop that would stay lower than this becomes rolling
  double gravity = 9.81;         // [m/s^2]

  bool operator==(const BallModelParams&) const = default;
};

namespace ball_presets {
/// ER-Force, real field (framework config/field-properties/field.txt). The default.
BallModelParams erforce_field();
/// ER-Force, their simulator (framework config/field-properties/simulator.txt).
BallModelParams erforce_sim();
/// TIGERs Mannheim (Sumatra BallParameters and geometry config).
BallModelParams tigers();
}  // namespace ball_presets

/// Nothing when `params` are usable, else what is wrong, naming the field: decelerations and
/// gravity must be positive and finite, k_switch within (0, 1], the damping factors within [0, 1],
/// stop_speed and min_hop_height non-negative and finite.
std::optional<std::string> ball_model_params_problem(const BallModelParams& params);

/// The preset with this name ("erforce_field", "erforce_sim", "tigers"), or nullopt.
std::optional<BallModelParams> ball_model_preset(std::string_view name);
/// The names ball_model_preset accepts, in a fixed order.
std::span<const std::string_view> ball_model_preset_names();

/// What a ball is doing. Names match the `phase` of `susano ball` output.
enum class BallPhase { kSliding, kRolling, kFlying, kStopped };
std::string_view to_string(BallPhase phase);

/// A straight (ground) ball along its path, `t` after the start of a phase.
struct StraightBallState {
  double distance = 0.0;  // [m] travelled since the start
  double speed = 0.0;     // [m/s]
  BallPhase phase = BallPhase::kStopped;
};

/// One flight of a chipped ball, from lift-off to touchdown (distances along the kick direction).
struct ChipHop {
  double t_start = 0.0;             // [s] since the kick
  double t_touchdown = 0.0;         // [s] since the kick
  double distance_start = 0.0;      // [m] from the kick point
  double distance_touchdown = 0.0;  // [m] from the kick point
  double apex_height = 0.0;         // [m]
  double v_xy = 0.0;                // [m/s] horizontal speed during this hop
  double v_z = 0.0;                 // [m/s] vertical speed at lift-off
};

/// A chipped ball `t` after the kick: in the air during its hops, then rolling, then stopped.
struct ChipBallState {
  double distance = 0.0;  // [m] from the kick point along the kick direction
  double height = 0.0;    // [m] of the ball's lowest point above the ground
  double speed_xy = 0.0;  // [m/s] horizontal
  double speed_z = 0.0;   // [m/s] vertical, positive upwards
  BallPhase phase = BallPhase::kStopped;
};

/// Closed-form ball motion. `start` says how a phase begins: kSliding after a kick or an impact,
/// kRolling after a chipped ball's last hop (rolling phase only); kStopped is a resting ball and
/// kFlying counts as kSliding (the straight model has no flight).
///
/// Bad inputs never produce NaN: a negative, NaN or infinite speed counts as 0, a negative or NaN
/// time or distance counts as 0, an infinite time means "after the ball stopped", angles are
/// clamped to [0, pi/2]. A speed at or below stop_speed means the ball is stopped.
class BallModel {
 public:
  /// Throws std::invalid_argument when ball_model_params_problem(params) reports a problem.
  explicit BallModel(BallModelParams params = ball_presets::erforce_field());

  const BallModelParams& params() const { return params_; }

  /// Deceleration [m/s^2] of a ball moving at `speed` in a sliding phase that began at
  /// `phase_start_speed`: A_f until the speed falls to k times the start speed, then A_s.
  /// In a rolling-only phase (`start` = kRolling) always A_s; 0 for a ball at rest.
  double deceleration(double phase_start_speed, double speed,
                      BallPhase start = BallPhase::kSliding) const;

  /// Time [s] from the start of a sliding phase at v0 until it rolls: (1 - k) v0 / A_f.
  double slide_duration(double v0) const;
  /// Distance [m] covered while sliding: (1 - k^2) v0^2 / (2 A_f).
  double slide_distance(double v0) const;
  /// Time [s] until the ball's speed falls to stop_speed: t1 + (k v0 - v_stop) / A_s, or
  /// (v0 - v_stop) / A_f when it gets that slow while still sliding; 0 when v0 <= stop_speed.
  double stop_time(double v0, BallPhase start = BallPhase::kSliding) const;
  /// Distance [m] covered until the ball stops (speed down to stop_speed, as stop_time).
  double stop_distance(double v0, BallPhase start = BallPhase::kSliding) const;
  /// Distance, speed and phase `t` [s] after the start; from stop_time on: the stop distance,
  /// speed 0, kStopped.
  StraightBallState state_at(double v0, double t, BallPhase start = BallPhase::kSliding) const;
  /// Time [s] to travel `distance` [m], or nullopt when the ball stops before it gets there.
  std::optional<double> time_to_distance(double v0, double distance,
                                         BallPhase start = BallPhase::kSliding) const;
  /// Kick speed [m/s] so that a kicked (sliding) ball arrives at `distance` with `arrival_speed`
  /// (docs/physics.md section 3: rolling or still sliding on arrival). An arrival speed below
  /// stop_speed is raised to stop_speed: the ball then stops at `distance`.
  double kick_speed_for(double distance, double arrival_speed) const;

  /// The flights of a ball chipped at `speed` [m/s] (3D) and `angle` [rad] above the ground, until
  /// a hop would stay below min_hop_height. The ball then rolls from the last touchdown. Empty
  /// when even the first flight would stay that low: the ball rolls from the kick point.
  std::vector<ChipHop> chip_hops(double speed, double angle) const;
  /// The same flights written into `out` without allocating: at most out.size() of them (later
  /// ones are left out); returns how many were written.
  std::size_t chip_hops(double speed, double angle, std::span<ChipHop> out) const;
  /// Speed [m/s] at which the chipped ball starts rolling: the horizontal speed after the last
  /// touchdown's damping (cos(a) v when there are no hops).
  double chip_rolling_speed(double speed, double angle) const;
  /// Where a chipped ball is `t` [s] after the kick (hops, then a rolling-only phase).
  ChipBallState chip_state_at(double speed, double angle, double t) const;
  /// Distance [m] of the first touchdown: v^2 sin(2a) / g (ballistic, even below min_hop_height).
  double chip_first_touchdown(double speed, double angle) const;
  /// Chip speed [m/s] whose first touchdown is at `distance` (45 degrees: sqrt(d g)); infinity
  /// when no speed reaches it (angle 0 or pi/2 and distance > 0).
  double chip_speed_for(double distance, double angle) const;

 private:
  BallModelParams params_;
};

}  // namespace susano
