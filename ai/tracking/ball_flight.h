// A chipped ball in the air: a parabola under gravity with a constant horizontal velocity, and
// the hop that follows its touchdown under the chip model of the geometry packet
// (SSL_BallModelChipFixedLoss: velocity factors at each touchdown).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "common/ball_model.h"

namespace susano::ai {

/// One hop. Heights are those of the ball's lowest point above the carpet.
struct BallFlight {
  double t0 = 0.0;                                      // [s] reference time
  Eigen::Vector2d position0 = Eigen::Vector2d::Zero();  // [m] ground point below the ball at t0
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();   // [m/s] horizontal
  double z0 = 0.0;                                      // [m] height at t0
  double vz = 0.0;                                      // [m/s] upward speed at t0
  double gravity = 9.81;                                // [m/s^2]
  int touchdowns = 0;  // touchdowns before this hop (0: the chip itself)

  /// [m] ground point below the ball at `t` [s].
  Eigen::Vector2d position_at(double t) const { return position0 + velocity * (t - t0); }
  /// [m] height at `t` [s] (negative after the touchdown: the parabola goes on).
  double height_at(double t) const {
    const double tau = t - t0;
    return z0 + vz * tau - 0.5 * gravity * tau * tau;
  }
  /// [m/s] upward speed at `t` [s].
  double vz_at(double t) const { return vz - gravity * (t - t0); }
  /// [s] when the ball comes down to the carpet (the later root of height_at).
  double touchdown_time() const {
    const double discriminant = std::max(vz * vz + 2.0 * gravity * z0, 0.0);
    return t0 + (vz + std::sqrt(discriminant)) / gravity;
  }
  /// [m] where it comes down.
  Eigen::Vector2d touchdown_point() const { return position_at(touchdown_time()); }
  /// [m/s] downward speed at the touchdown.
  double impact_speed() const { return std::sqrt(std::max(vz * vz + 2.0 * gravity * z0, 0.0)); }

  /// The hop after this one's touchdown: the horizontal velocity times the first-hop or
  /// later-hop factor, the upward speed the impact speed times damping_z. Nullopt when that hop
  /// would stay lower than `min_hop_height` [m]: the ball then rolls from the touchdown point
  /// with rolling_velocity().
  std::optional<BallFlight> next_hop(const ChipFixedLossParams& chip, double min_hop_height) const {
    BallFlight next = *this;
    next.t0 = touchdown_time();
    next.position0 = touchdown_point();
    next.velocity = rolling_velocity(chip);
    next.z0 = 0.0;
    next.vz = chip.damping_z * impact_speed();
    next.touchdowns = touchdowns + 1;
    if (next.vz * next.vz / (2.0 * gravity) < min_hop_height) return std::nullopt;
    return next;
  }
  /// [m/s] horizontal velocity right after this hop's touchdown.
  Eigen::Vector2d rolling_velocity(const ChipFixedLossParams& chip) const {
    const double damping = touchdowns == 0 ? chip.damping_xy_first_hop : chip.damping_xy_other_hops;
    return velocity * damping;
  }
};

}  // namespace susano::ai
