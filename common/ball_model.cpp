// The ER-Force two-phase straight model and the fixed-loss chip model in closed form
// (docs/physics.md sections 3-4). Symbols: A_f = acc_slide, A_s = acc_roll, k = k_switch,
// v_stop = stop_speed, g = gravity.
#include "common/ball_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "common/number_checks.h"

namespace susano {

namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;  // [rad] steepest chip angle

/// Below this sin(2a) a chip is flat or vertical and lands nowhere useful (a within about
/// 1e-12 rad of 0 or pi/2, where sin(pi) = 1.2e-16 would otherwise give an absurd speed).
constexpr double kMinChipSin2a = 1e-12;

/// A bound on the hops of one chip, so that extreme parameters (damping_z = 1, min_hop_height
/// = 0) still end. Real parameter sets give fewer than 10 hops; 0.95 damping about 90.
constexpr std::size_t kMaxChipHops = 1000;

// ---- presets (docs/physics.md sections 3 and 4) ---------------------------------------------

// ER-Force, real field: framework config/field-properties/field.txt.
constexpr double kErforceFieldSlide = 2.79;  // [m/s^2]
constexpr double kErforceFieldRoll = 0.33;   // [m/s^2]
constexpr double kErforceFieldSwitch = 0.70;
constexpr double kErforceFieldChipXy = 0.6;  // one xy factor for every hop
constexpr double kErforceFieldChipZ = 0.7;

// ER-Force, their simulator: framework config/field-properties/simulator.txt.
constexpr double kErforceSimSlide = 3.9;  // [m/s^2]
constexpr double kErforceSimRoll = 0.35;  // [m/s^2]
constexpr double kErforceSimSwitch = 0.69;
constexpr double kErforceSimChipXy = 0.71;
constexpr double kErforceSimChipZ = 0.57;

// TIGERs Mannheim: Sumatra BallParameters / geometry DIV_A.txt (straight), Sumatra
// config/geometry (chip).
constexpr double kTigersSlide = 3.0;  // [m/s^2]
constexpr double kTigersRoll = 0.26;  // [m/s^2]
constexpr double kTigersSwitch = 0.64;
constexpr double kTigersChipXyFirst = 0.75;
constexpr double kTigersChipXyOther = 0.95;
constexpr double kTigersChipZ = 0.50;

constexpr std::array<std::string_view, 3> kPresetNames = {"erforce_field", "erforce_sim", "tigers"};

// ---- input guards ------------------------------------------------------------------------------

/// A speed [m/s] as the model uses it: negative, NaN and infinite count as 0.
double speed_input(double v) {
  return std::isfinite(v) && v > 0.0 ? v : 0.0;
}
/// A time [s] or distance [m]: negative and NaN count as 0; +infinity stays.
double length_input(double x) {
  return x > 0.0 ? x : 0.0;
}
/// A chip angle [rad] clamped to [0, pi/2]; NaN counts as 0.
double angle_input(double a) {
  return a > 0.0 ? std::min(a, kHalfPi) : 0.0;
}

bool unit_factor(double x) {
  return x >= 0.0 && x <= 1.0;
}

/// t such that v t - a t^2 / 2 = d (the earlier root), for 0 <= d <= v^2 / (2 a). Written as
/// 2 d / (v + sqrt(v^2 - 2 a d)) so that small a d does not cancel.
double time_for_distance(double v, double a, double d) {
  if (d <= 0.0) return 0.0;
  const double root = std::sqrt(std::max(0.0, v * v - 2.0 * a * d));
  const double denominator = v + root;
  return denominator > 0.0 ? 2.0 * d / denominator : 0.0;
}

/// The phases of one straight run, precomputed: sliding for [0, t1), rolling for [t1, t_stop).
struct Run {
  double v0 = 0.0;      // [m/s] at the start
  double t1 = 0.0;      // [s] end of sliding (0 for a rolling-only run)
  double d1 = 0.0;      // [m] distance at t1
  double v1 = 0.0;      // [m/s] speed at t1
  double t_stop = 0.0;  // [s]
  double d_stop = 0.0;  // [m]
};

}  // namespace

std::string_view to_string(BallPhase phase) {
  switch (phase) {
    case BallPhase::kSliding:
      return "sliding";
    case BallPhase::kRolling:
      return "rolling";
    case BallPhase::kFlying:
      return "flying";
    case BallPhase::kStopped:
      return "stopped";
  }
  return "stopped";
}

namespace ball_presets {

namespace {

/// A preset: its name, straight model and chip model; the rest keeps BallModelParams' defaults.
BallModelParams preset(std::string_view name, StraightTwoPhaseParams straight,
                       ChipFixedLossParams chip) {
  BallModelParams p;
  p.name = std::string(name);
  p.straight = straight;
  p.chip = chip;
  return p;
}

}  // namespace

BallModelParams erforce_field() {
  return preset(kPresetNames[0], {kErforceFieldSlide, kErforceFieldRoll, kErforceFieldSwitch},
                {kErforceFieldChipXy, kErforceFieldChipXy, kErforceFieldChipZ});
}

BallModelParams erforce_sim() {
  return preset(kPresetNames[1], {kErforceSimSlide, kErforceSimRoll, kErforceSimSwitch},
                {kErforceSimChipXy, kErforceSimChipXy, kErforceSimChipZ});
}

BallModelParams tigers() {
  return preset(kPresetNames[2], {kTigersSlide, kTigersRoll, kTigersSwitch},
                {kTigersChipXyFirst, kTigersChipXyOther, kTigersChipZ});
}

}  // namespace ball_presets

std::optional<BallModelParams> ball_model_preset(std::string_view name) {
  if (name == kPresetNames[0]) return ball_presets::erforce_field();
  if (name == kPresetNames[1]) return ball_presets::erforce_sim();
  if (name == kPresetNames[2]) return ball_presets::tigers();
  return std::nullopt;
}

std::span<const std::string_view> ball_model_preset_names() {
  return kPresetNames;
}

std::optional<std::string> ball_model_params_problem(const BallModelParams& p) {
  const auto bad = [](const char* field, const char* expected, double value) {
    return std::string(field) + ": expected " + expected + ", got " + number_text(value);
  };
  if (!is_positive(p.straight.acc_slide)) {
    return bad("straight.acc_slide", "a positive deceleration [m/s^2]", p.straight.acc_slide);
  }
  if (!is_positive(p.straight.acc_roll)) {
    return bad("straight.acc_roll", "a positive deceleration [m/s^2]", p.straight.acc_roll);
  }
  // k = 0 would mean no rolling phase at all; no measured ball does that, and a rolling-only
  // phase is often set up as speed / k.
  if (!(p.straight.k_switch > 0.0 && p.straight.k_switch <= 1.0)) {
    return bad("straight.k_switch", "a factor in (0, 1]", p.straight.k_switch);
  }
  if (!unit_factor(p.chip.damping_xy_first_hop)) {
    return bad("chip.damping_xy_first_hop", "a factor in [0, 1]", p.chip.damping_xy_first_hop);
  }
  if (!unit_factor(p.chip.damping_xy_other_hops)) {
    return bad("chip.damping_xy_other_hops", "a factor in [0, 1]", p.chip.damping_xy_other_hops);
  }
  if (!unit_factor(p.chip.damping_z)) {
    return bad("chip.damping_z", "a factor in [0, 1]", p.chip.damping_z);
  }
  if (!is_non_negative(p.stop_speed)) {
    return bad("stop_speed", "a non-negative speed [m/s]", p.stop_speed);
  }
  if (!is_non_negative(p.min_hop_height)) {
    return bad("min_hop_height", "a non-negative height [m]", p.min_hop_height);
  }
  if (!is_positive(p.gravity)) {
    return bad("gravity", "a positive acceleration [m/s^2]", p.gravity);
  }
  return std::nullopt;
}

BallModel::BallModel(BallModelParams params) : params_(std::move(params)) {
  if (const auto problem = ball_model_params_problem(params_)) {
    throw std::invalid_argument("ball model '" + params_.name + "': " + *problem);
  }
}

namespace {

Run make_run(const BallModelParams& p, double v0, BallPhase start) {
  const double a_f = p.straight.acc_slide;
  const double a_s = p.straight.acc_roll;
  const double k = p.straight.k_switch;
  const double v_stop = p.stop_speed;
  Run run;
  run.v0 = v0;
  if (start == BallPhase::kStopped || v0 <= v_stop) return run;  // at rest from the start
  if (start == BallPhase::kRolling) {
    // Rolling only: v(t) = v0 - A_s t until v_stop.
    run.v1 = v0;
    run.t_stop = (v0 - v_stop) / a_s;
    run.d_stop = (v0 * v0 - v_stop * v_stop) / (2.0 * a_s);
    return run;
  }
  // Sliding, then rolling (docs/physics.md section 3).
  const double v1 = k * v0;
  if (v1 <= v_stop) {
    // The ball gets down to v_stop while still sliding.
    run.t1 = (v0 - v_stop) / a_f;
    run.d1 = (v0 * v0 - v_stop * v_stop) / (2.0 * a_f);
    run.v1 = v_stop;
    run.t_stop = run.t1;
    run.d_stop = run.d1;
    return run;
  }
  run.t1 = (1.0 - k) * v0 / a_f;                   // t1 = (1 - k) v0 / A_f
  run.d1 = (1.0 - k * k) * v0 * v0 / (2.0 * a_f);  // d1 = (1 - k^2) v0^2 / (2 A_f)
  run.v1 = v1;
  run.t_stop = run.t1 + (v1 - v_stop) / a_s;  // + (k v0 - v_stop) / A_s
  // d_stop = d1 + (k^2 v0^2 - v_stop^2) / (2 A_s)
  run.d_stop = run.d1 + (v1 * v1 - v_stop * v_stop) / (2.0 * a_s);
  return run;
}

/// Calls `sink` with each flight of a ball chipped at `speed` [m/s] and `angle` [rad], at most
/// `max_hops` of them, until a hop would stay below min_hop_height.
template <typename Sink>
void for_each_chip_hop(const BallModelParams& params, double speed, double angle,
                       std::size_t max_hops, Sink sink) {
  const double v = speed_input(speed);
  const double a = angle_input(angle);
  const double g = params.gravity;
  double v_xy = std::cos(a) * v;
  double v_z = std::sin(a) * v;
  double t = 0.0;
  double d = 0.0;
  for (std::size_t count = 0; count < max_hops; ++count) {
    const double apex = v_z * v_z / (2.0 * g);  // v_z^2 / (2 g)
    if (apex < params.min_hop_height || apex <= 0.0) break;
    const double flight = 2.0 * v_z / g;  // 2 v_z / g
    ChipHop hop;
    hop.t_start = t;
    hop.t_touchdown = t + flight;
    hop.distance_start = d;
    hop.distance_touchdown = d + v_xy * flight;
    hop.apex_height = apex;
    hop.v_xy = v_xy;
    hop.v_z = v_z;
    t = hop.t_touchdown;
    d = hop.distance_touchdown;
    v_xy *= count == 0 ? params.chip.damping_xy_first_hop : params.chip.damping_xy_other_hops;
    v_z *= params.chip.damping_z;
    sink(hop);
  }
}

/// Horizontal speed [m/s] after the last touchdown of `hops` (a chip at `speed`, `angle`).
double rolling_speed_after(const ChipFixedLossParams& chip, const std::vector<ChipHop>& hops,
                           double speed, double angle) {
  if (hops.empty()) return std::cos(angle_input(angle)) * speed_input(speed);
  const double damping = hops.size() == 1 ? chip.damping_xy_first_hop : chip.damping_xy_other_hops;
  return hops.back().v_xy * damping;
}

}  // namespace

double BallModel::deceleration(double phase_start_speed, double speed, BallPhase start) const {
  const double v = speed_input(speed);
  if (v <= 0.0 || start == BallPhase::kStopped) return 0.0;
  if (start == BallPhase::kRolling) return params_.straight.acc_roll;
  const double v0 = speed_input(phase_start_speed);
  return v > params_.straight.k_switch * v0 ? params_.straight.acc_slide
                                            : params_.straight.acc_roll;
}

double BallModel::slide_duration(double v0) const {
  return (1.0 - params_.straight.k_switch) * speed_input(v0) / params_.straight.acc_slide;
}

double BallModel::slide_distance(double v0) const {
  const double v = speed_input(v0);
  const double k = params_.straight.k_switch;
  return (1.0 - k * k) * v * v / (2.0 * params_.straight.acc_slide);
}

double BallModel::stop_time(double v0, BallPhase start) const {
  return make_run(params_, speed_input(v0), start).t_stop;
}

double BallModel::stop_distance(double v0, BallPhase start) const {
  return make_run(params_, speed_input(v0), start).d_stop;
}

StraightBallState BallModel::state_at(double v0, double t, BallPhase start) const {
  const Run run = make_run(params_, speed_input(v0), start);
  const double time = length_input(t);
  if (time >= run.t_stop) return {run.d_stop, 0.0, BallPhase::kStopped};
  if (time < run.t1) {
    const double a_f = params_.straight.acc_slide;
    return {run.v0 * time - 0.5 * a_f * time * time, run.v0 - a_f * time, BallPhase::kSliding};
  }
  const double a_s = params_.straight.acc_roll;
  const double tr = time - run.t1;
  return {run.d1 + run.v1 * tr - 0.5 * a_s * tr * tr, run.v1 - a_s * tr, BallPhase::kRolling};
}

std::optional<double> BallModel::time_to_distance(double v0, double distance,
                                                  BallPhase start) const {
  const Run run = make_run(params_, speed_input(v0), start);
  const double d = length_input(distance);
  if (d == 0.0) return 0.0;
  if (d > run.d_stop) return std::nullopt;
  if (d <= run.d1) return time_for_distance(run.v0, params_.straight.acc_slide, d);
  return run.t1 + time_for_distance(run.v1, params_.straight.acc_roll, d - run.d1);
}

double BallModel::kick_speed_for(double distance, double arrival_speed) const {
  const double a_f = params_.straight.acc_slide;
  const double a_s = params_.straight.acc_roll;
  const double k = params_.straight.k_switch;
  const double d = length_input(distance);
  const double v_d = std::max(speed_input(arrival_speed), params_.stop_speed);
  // Rolling on arrival: v0^2 = (2 d + v_d^2 / A_s) / ((1 - k^2) / A_f + k^2 / A_s).
  const double v0_rolling =
      std::sqrt((2.0 * d + v_d * v_d / a_s) / ((1.0 - k * k) / a_f + k * k / a_s));
  if (v_d <= k * v0_rolling) return v0_rolling;
  // Still sliding on arrival (v_d > k v0): v0 = sqrt(v_d^2 + 2 A_f d).
  return std::sqrt(v_d * v_d + 2.0 * a_f * d);
}

std::vector<ChipHop> BallModel::chip_hops(double speed, double angle) const {
  std::vector<ChipHop> hops;
  for_each_chip_hop(params_, speed, angle, kMaxChipHops,
                    [&hops](const ChipHop& hop) { hops.push_back(hop); });
  return hops;
}

std::size_t BallModel::chip_hops(double speed, double angle, std::span<ChipHop> out) const {
  std::size_t count = 0;
  for_each_chip_hop(params_, speed, angle, std::min(out.size(), kMaxChipHops),
                    [&](const ChipHop& hop) { out[count++] = hop; });
  return count;
}

double BallModel::chip_rolling_speed(double speed, double angle) const {
  return rolling_speed_after(params_.chip, chip_hops(speed, angle), speed, angle);
}

ChipBallState BallModel::chip_state_at(double speed, double angle, double t) const {
  const double time = length_input(t);
  const std::vector<ChipHop> hops = chip_hops(speed, angle);
  for (const ChipHop& hop : hops) {
    if (time < hop.t_touchdown) {
      const double tau = time - hop.t_start;
      const double g = params_.gravity;
      ChipBallState s;
      s.distance = hop.distance_start + hop.v_xy * tau;
      s.height = std::max(0.0, hop.v_z * tau - 0.5 * g * tau * tau);
      s.speed_xy = hop.v_xy;
      s.speed_z = hop.v_z - g * tau;
      s.phase = BallPhase::kFlying;
      return s;
    }
  }
  const double roll_start_time = hops.empty() ? 0.0 : hops.back().t_touchdown;
  const double roll_start_distance = hops.empty() ? 0.0 : hops.back().distance_touchdown;
  const StraightBallState roll = state_at(rolling_speed_after(params_.chip, hops, speed, angle),
                                          time - roll_start_time, BallPhase::kRolling);
  ChipBallState s;
  s.distance = roll_start_distance + roll.distance;
  s.speed_xy = roll.speed;
  s.phase = roll.phase;
  return s;
}

double BallModel::chip_first_touchdown(double speed, double angle) const {
  const double v = speed_input(speed);
  return v * v * std::sin(2.0 * angle_input(angle)) / params_.gravity;  // v^2 sin(2a) / g
}

double BallModel::chip_speed_for(double distance, double angle) const {
  const double d = length_input(distance);
  if (d == 0.0) return 0.0;
  const double sin_2a = std::sin(2.0 * angle_input(angle));
  if (!(sin_2a > kMinChipSin2a)) return std::numeric_limits<double>::infinity();
  return std::sqrt(d * params_.gravity / sin_2a);  // v = sqrt(d g / sin(2a))
}

}  // namespace susano
