// Times along a pass: the two-phase model for a ground ball; for a chip, uniform horizontal
// motion in each flight (ballistic height), then the model's rolling-only phase.
#include "ai/evaluation/pass_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Below this [m] `from` and `to` count as one point.
constexpr double kMinLength = 1e-9;

}  // namespace

PassPath::PassPath(const BallModel& model, const Vec2& from, const Vec2& to, double kick_time)
    : model_(&model),
      from_(from),
      to_(to),
      direction_(Vec2::UnitX()),
      kick_time_(std::isfinite(kick_time) ? std::max(0.0, kick_time) : 0.0) {
  const Vec2 d = to - from;
  length_ = d.norm();
  if (length_ > kMinLength) direction_ = d / length_;
}

PassPath PassPath::straight(const BallModel& model, const Vec2& from, const Vec2& to,
                            double kick_speed, double kick_time) {
  PassPath p(model, from, to, kick_time);
  p.kick_speed_ = std::isfinite(kick_speed) ? std::max(0.0, kick_speed) : 0.0;
  p.touchable_[0] = {0.0, p.length_};
  p.touchable_count_ = 1;
  return p;
}

PassPath PassPath::chip(const BallModel& model, const Vec2& from, const Vec2& to, double chip_speed,
                        double angle, double robot_height, double kick_time) {
  PassPath p(model, from, to, kick_time);
  p.chipped_ = true;
  p.hop_count_ = static_cast<int>(model.chip_hops(chip_speed, angle, p.hops_));
  const ChipFixedLossParams& damping = model.params().chip;
  if (p.hop_count_ == 0) {
    // Too flat to fly: it rolls from the kick point (no flights, so this does not allocate).
    p.kick_speed_ = model.chip_rolling_speed(chip_speed, angle);
  } else {
    const ChipHop& last = p.hops_[p.hop_count_ - 1];
    p.kick_speed_ = last.v_xy * (p.hop_count_ == 1 ? damping.damping_xy_first_hop
                                                   : damping.damping_xy_other_hops);
    p.roll_time_ = last.t_touchdown;
    p.roll_distance_ = last.distance_touchdown;
  }
  // Touchable: everything but the stretches of each flight above robot_height.
  const double g = model.params().gravity;
  const double h = std::max(0.0, robot_height);
  double cursor = 0.0;
  for (int i = 0; i < p.hop_count_ && cursor < p.length_; ++i) {
    const ChipHop& hop = p.hops_[i];
    if (hop.apex_height <= h) continue;
    // Above h while v_z tau - g tau^2 / 2 > h: tau in ((v_z - q) / g, (v_z + q) / g).
    const double q = std::sqrt(hop.v_z * hop.v_z - 2.0 * g * h);
    const double up = hop.distance_start + hop.v_xy * (hop.v_z - q) / g;
    const double down = hop.distance_start + hop.v_xy * (hop.v_z + q) / g;
    if (up > cursor) p.touchable_[p.touchable_count_++] = {cursor, std::min(up, p.length_)};
    cursor = down;
  }
  if (cursor < p.length_) p.touchable_[p.touchable_count_++] = {cursor, p.length_};
  return p;
}

int PassPath::hop_at(double distance) const {
  for (int i = 0; i < hop_count_; ++i) {
    if (distance < hops_[i].distance_touchdown) return i;
  }
  return -1;
}

double PassPath::time_at(double distance) const {
  const double d = std::isfinite(distance) ? std::max(0.0, distance) : 0.0;
  return kick_time_ + flight_time(d);
}

double PassPath::flight_time(double d) const {
  if (!chipped_) {
    const std::optional<double> t = model_->time_to_distance(kick_speed_, d);
    return t ? *t : kInfinity;
  }
  const int i = hop_at(d);
  if (i >= 0) {
    const ChipHop& hop = hops_[i];
    return hop.t_start + (d - hop.distance_start) / hop.v_xy;
  }
  const std::optional<double> t =
      model_->time_to_distance(kick_speed_, d - roll_distance_, BallPhase::kRolling);
  return t ? roll_time_ + *t : kInfinity;
}

double PassPath::speed_at(double distance) const {
  const double d = std::isfinite(distance) ? std::max(0.0, distance) : 0.0;
  if (chipped_) {
    const int i = hop_at(d);
    if (i >= 0) return hops_[i].v_xy;
  }
  const double t = flight_time(d);
  if (!std::isfinite(t)) return 0.0;
  if (!chipped_) return model_->state_at(kick_speed_, t).speed;
  return model_->state_at(kick_speed_, t - roll_time_, BallPhase::kRolling).speed;
}

double PassPath::height_at(double distance) const {
  if (!chipped_) return 0.0;
  const double d = std::isfinite(distance) ? std::max(0.0, distance) : 0.0;
  const int i = hop_at(d);
  if (i < 0) return 0.0;
  const ChipHop& hop = hops_[i];
  const double tau = (d - hop.distance_start) / hop.v_xy;
  return std::max(0.0, hop.v_z * tau - 0.5 * model_->params().gravity * tau * tau);
}

}  // namespace susano::ai
