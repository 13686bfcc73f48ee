// The ball model shared by the simulator (as its truth) and the AI (as its prediction):
// the ER-Force two-phase straight model and the fixed-loss chip model (PHYSICS.md sections 3-4),
// as closed-form functions.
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
  double k_switch = 0.70;   // sliding ends when the speed falls to k_switch times the phase's start speed
};

/// SSL_BallModelChipFixedLoss: velocity factors applied at each touchdown of a chipped ball.
struct ChipFixedLossParams {
  double damping_xy_first_hop = 0.6;   // v_xy factor at the first touchdown
  double damping_xy_other_hops = 0.6;  // v_xy factor at later touchdowns
  double damping_z = 0.7;              // v_z factor at every touchdown
};

/// Everything the ball model needs. Presets are named after their sources.
struct BallModelParams {
  std::string name = "erforce_field";
  StraightTwoPhaseParams straight;
  ChipFixedLossParams chip;
  double stop_speed = 0.01;      // [m/s] below this the ball stops (settles into the carpet)
  double min_hop_height = 0.01;  // [m] a hop that would stay lower than this becomes rolling
  double gravity = 9.81;         // [m/s^2]
};

namespace ball_presets {
/// ER-Force, real field (framework config/field-properties/field.txt). The default.
BallModelParams erforce_field();
/// ER-Force, their simulator (framework config/field-properties/simulator.txt).
BallModelParams erforce_sim();
/// TIGERs Mannheim (Sumatra BallParameters and geometry config).
BallModelParams tigers();
}  // namespace ball_presets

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
  double t_start = 0.0;          // [s] since the kick
  double t_touchdown = 0.0;      // [s] since the kick
  double distance_start = 0.0;   // [m] from the kick point
  double distance_touchdown = 0.0;  // [m] from the kick point
  double apex_height = 0.0;      // [m]
  double v_xy = 0.0;             // [m/s] horizontal speed during this hop
  double v_z = 0.0;              // [m/s] vertical speed at lift-off
};

/// Closed-form ball motion. `start` says how a phase begins: kSliding after a kick or an impact,
/// kRolling after a chipped ball's last hop (rolling phase only).
class BallModel {
 public:
  explicit BallModel(BallModelParams params = ball_presets::erforce_field());

  const BallModelParams& params() const { return params_; }

  /// Deceleration [m/s^2] of a ball moving at `speed` in a sliding phase that began at
  /// `phase_start_speed`: A_f until the speed falls to k times the start speed, then A_s.
  double deceleration(double phase_start_speed, double speed) const;

  /// Time [s] from the start of a sliding phase at v0 until it rolls: (1 - k) v0 / A_f.
  double slide_duration(double v0) const;
  /// Distance [m] covered while sliding: (1 - k^2) v0^2 / (2 A_f).
  double slide_distance(double v0) const;
  /// Time [s] until the ball's speed falls below stop_speed.
  double stop_time(double v0, BallPhase start = BallPhase::kSliding) const;
  /// Distance [m] covered until the ball stops.
  double stop_distance(double v0, BallPhase start = BallPhase::kSliding) const;
  /// Distance, speed and phase `t` seconds after the start.
  StraightBallState state_at(double v0, double t, BallPhase start = BallPhase::kSliding) const;
  /// Time [s] to travel `distance`, or nullopt when the ball stops before it gets there.
  std::optional<double> time_to_distance(double v0, double distance,
                                         BallPhase start = BallPhase::kSliding) const;
  /// Kick speed [m/s] so that a kicked (sliding) ball arrives at `distance` with `arrival_speed`
  /// (PHYSICS.md section 3: rolling or still sliding on arrival).
  double kick_speed_for(double distance, double arrival_speed) const;

  /// The flights of a ball chipped at `speed` [m/s] (3D) and `angle` [rad] above the ground, until
  /// a hop would stay below min_hop_height. The ball then rolls from the last touchdown.
  std::vector<ChipHop> chip_hops(double speed, double angle) const;
  /// Distance [m] of the first touchdown: v^2 sin(2a) / g.
  double chip_first_touchdown(double speed, double angle) const;
  /// Chip speed [m/s] whose first touchdown is at `distance` (45 degrees: sqrt(d g)).
  double chip_speed_for(double distance, double angle) const;

 private:
  BallModelParams params_;
};

}  // namespace susano
