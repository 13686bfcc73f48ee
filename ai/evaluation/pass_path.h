// A passed ball's way from the kick point to the receive point under the shared ball model: when
// it gets where and how fast, and where robots can touch it (a chip above them cannot be).
#pragma once

#include <array>
#include <span>

#include "ai/world_state.h"
#include "common/ball_model.h"

namespace susano::ai {

/// Most flights of a chip a path follows; later ones count as rolling (real models: under 10).
inline constexpr int kMaxPassHops = 16;

/// A stretch [m] along the path, from <= to.
struct DistanceInterval {
  double from = 0.0;  // [m]
  double to = 0.0;    // [m]
};

/// A ground or chipped ball from `from` towards `to`, kicked `kick_time` from now; distances
/// along that line, times from now. Points to `model`, which must outlive it. Allocation-free.
class PassPath {
 public:
  /// A straight kick at `kick_speed` [m/s] (sliding from the kick), `kick_time` [s] from now.
  static PassPath straight(const BallModel& model, const Vec2& from, const Vec2& to,
                           double kick_speed, double kick_time = 0.0);
  /// A chip at `chip_speed` [m/s] (3D) and `angle` [rad] above the ground; robots up to
  /// `robot_height` [m] cannot touch it while it is higher.
  static PassPath chip(const BallModel& model, const Vec2& from, const Vec2& to, double chip_speed,
                       double angle, double robot_height, double kick_time = 0.0);

  const Vec2& from() const { return from_; }            // [m]
  const Vec2& to() const { return to_; }                // [m]
  const Vec2& direction() const { return direction_; }  // unit, +x when from == to
  double length() const { return length_; }             // [m] from `from` to `to`
  bool chipped() const { return chipped_; }
  /// [m] The point `distance` [m] along the line.
  Vec2 point_at(double distance) const { return from_ + distance * direction_; }
  /// [s] When (from now) the ball has travelled `distance` [m]; +infinity when it stops before.
  double time_at(double distance) const;
  /// [s] From now until the kick.
  double kick_time() const { return kick_time_; }
  /// [m/s] Horizontal speed after `distance` [m]; 0 when it stops before.
  double speed_at(double distance) const;
  /// [m] Height of the ball's lowest point after `distance` [m] (0 for a ground ball).
  double height_at(double distance) const;
  /// The parts of [0, length()] where the ball is low enough to be touched, in order.
  std::span<const DistanceInterval> touchable() const {
    return std::span(touchable_).first(static_cast<std::size_t>(touchable_count_));
  }

 private:
  PassPath(const BallModel& model, const Vec2& from, const Vec2& to, double kick_time);
  /// [s] Since the kick, to `distance` >= 0.
  double flight_time(double distance) const;
  /// The flight containing `distance`, or -1 after the last touchdown.
  int hop_at(double distance) const;

  const BallModel* model_;
  Vec2 from_;
  Vec2 to_;
  Vec2 direction_;
  double length_ = 0.0;
  bool chipped_ = false;
  double kick_time_ = 0.0;   // [s] from now
  double kick_speed_ = 0.0;  // [m/s] straight: the kick; chip: the rolling speed after the hops
  std::array<ChipHop, kMaxPassHops> hops_;
  int hop_count_ = 0;
  double roll_time_ = 0.0;      // [s] when a chip starts rolling
  double roll_distance_ = 0.0;  // [m] where it starts rolling
  std::array<DistanceInterval, kMaxPassHops + 1> touchable_;
  int touchable_count_ = 0;
};

}  // namespace susano::ai
