// Normal equations of the chip fit (6 x 6 LDLT) and moments of the ground fit (5 x 5),
// accumulated per detection and solved on demand. Positions are relative to a point near the
// data for conditioning.
#include "ai/tracking/chip_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace susano::ai {

namespace {
/// The direction of a kicked ground ball's path is refined this often (it converges in one or
/// two: the deceleration bends nothing, it only shortens the path).
constexpr int kDirectionIterations = 3;
}  // namespace

void ChipFitter::reset(const BallFlight& prior, const FlightPriorStd& std, double noise) {
  prior_ = prior;
  noise_ = noise;
  const double n2 = noise * noise;
  Vector6 information;
  information << n2 / (std.position * std.position), n2 / (std.position * std.position),
      n2 / (std.velocity * std.velocity), n2 / (std.velocity * std.velocity),
      n2 / (std.height * std.height), n2 / (std.vz * std.vz);
  prior_information_ = information.asDiagonal();
  ata_.setZero();
  atb_.setZero();
  btb_ = 0.0;
  count_ = 0;
}

void ChipFitter::add(const TrackingCamera& camera, double ball_radius, double t,
                     const Eigen::Vector2d& seen) {
  const double h = camera.height_above_ball_plane(ball_radius);
  if (!(h > 0.0)) return;
  const double tau = t - prior_.t0;
  const Eigen::Vector2d c = camera.position.head<2>() - prior_.position0;
  const Eigen::Vector2d d = seen - camera.position.head<2>();
  const double lift = 1.0 + prior_.gravity * tau * tau / (2.0 * h);
  for (int axis = 0; axis < 2; ++axis) {
    Vector6 a = Vector6::Zero();
    a(axis) = 1.0;
    a(2 + axis) = tau;
    a(4) = d(axis) / h;
    a(5) = d(axis) * tau / h;
    const double b = d(axis) * lift + c(axis);
    ata_ += a * a.transpose();
    atb_ += a * b;
    btb_ += b * b;
  }
  if (count_ == 0) first_time_ = t;
  last_time_ = t;
  ++count_;
}

std::optional<ChipFitResult> ChipFitter::solve() const {
  if (count_ == 0) return std::nullopt;
  Vector6 mean;
  mean << 0.0, 0.0, prior_.velocity.x(), prior_.velocity.y(), prior_.z0, prior_.vz;
  const Matrix6 m = ata_ + prior_information_;
  const Eigen::LDLT<Matrix6> ldlt(m);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return std::nullopt;
  const Vector6 u = ldlt.solve(atb_ + prior_information_ * mean);
  if (!u.allFinite()) return std::nullopt;

  ChipFitResult result;
  result.count = count_;
  result.flight = prior_;
  result.flight.position0 = prior_.position0 + u.head<2>();
  result.flight.velocity = u.segment<2>(2);
  result.flight.z0 = u(4);
  result.flight.vz = u(5);
  const double rss = btb_ - 2.0 * u.dot(atb_) + u.dot(ata_ * u);
  result.rms = std::sqrt(std::max(rss, 0.0) / (2.0 * count_));
  const double sigma = std::max(noise_, result.rms);
  const Vector6 e5 = Vector6::Unit(5);
  result.vz_std = sigma * std::sqrt(std::max(e5.dot(ldlt.solve(e5)), 0.0));
  return result;
}

void KickedGroundFitter::reset(double t0, const Eigen::Vector2d& origin, double origin_std,
                               double noise) {
  t0_ = t0;
  origin_ = origin;
  prior_weight_ = noise * noise / (origin_std * origin_std);
  s0_ = s1_ = s2_ = s3_ = s4_ = 0.0;
  d0_.setZero();
  d1_.setZero();
  d2_.setZero();
  dd_ = 0.0;
  count_ = 0;
}

void KickedGroundFitter::add(double t, const Eigen::Vector2d& seen) {
  const double tau = t - t0_;
  const double tau2 = tau * tau;
  const Eigen::Vector2d d = seen - origin_;
  s0_ += 1.0;
  s1_ += tau;
  s2_ += tau2;
  s3_ += tau2 * tau;
  s4_ += tau2 * tau2;
  d0_ += d;
  d1_ += tau * d;
  d2_ += tau2 * d;
  dd_ += d.squaredNorm();
  ++count_;
}

std::optional<KickedGroundFitResult> KickedGroundFitter::solve(double max_deceleration) const {
  if (count_ < 2) return std::nullopt;
  // Unknowns u = (p0x, p0y, vx, vy, A) relative to the origin; a detection's model is
  // p0 + v tau - A (tau^2 / 2) e with e the path's direction, the prior p0 ~ 0.
  using Vector5 = Eigen::Matrix<double, 5, 1>;
  using Matrix5 = Eigen::Matrix<double, 5, 5>;
  Eigen::Vector2d direction =
      d1_.norm() > 0.0 ? Eigen::Vector2d(d1_.normalized()) : Eigen::Vector2d::UnitX();
  KickedGroundFitResult result;
  result.count = count_;
  for (int iteration = 0; iteration < kDirectionIterations; ++iteration) {
    Matrix5 m = Matrix5::Zero();
    Vector5 b = Vector5::Zero();
    for (int axis = 0; axis < 2; ++axis) {
      const double e = direction(axis);
      m(axis, axis) += s0_ + prior_weight_;
      m(axis, 2 + axis) += s1_;
      m(2 + axis, 2 + axis) += s2_;
      m(axis, 4) += -0.5 * e * s2_;
      m(2 + axis, 4) += -0.5 * e * s3_;
      m(4, 4) += 0.25 * e * e * s4_;
      b(axis) += d0_(axis);
      b(2 + axis) += d1_(axis);
      b(4) += -0.5 * e * d2_(axis);
    }
    m = m.selfadjointView<Eigen::Upper>();
    Vector5 u = m.ldlt().solve(b);
    if (!u.allFinite()) return std::nullopt;
    const double clamped = std::clamp(u(4), 0.0, max_deceleration);
    if (clamped != u(4)) {
      // The deceleration at its bound: solve for the rest with A fixed.
      const Eigen::Matrix4d m4 = m.topLeftCorner<4, 4>();
      const Eigen::Vector4d b4 = b.head<4>() - m.topRightCorner<4, 1>() * clamped;
      u.head<4>() = m4.ldlt().solve(b4);
      u(4) = clamped;
    }
    // Sum of squared data residuals from the moments: dd - 2 u.b + u' M_data u.
    Matrix5 data = m;
    data(0, 0) -= prior_weight_;
    data(1, 1) -= prior_weight_;
    result.rss = std::max(dd_ - 2.0 * u.dot(b) + u.dot(data * u), 0.0);
    result.position0 = origin_ + u.head<2>();
    result.velocity = u.segment<2>(2);
    result.deceleration = u(4);
    const double speed = result.velocity.norm();
    if (!(speed > 0.0)) break;
    direction = result.velocity / speed;
  }
  return result;
}

}  // namespace susano::ai
