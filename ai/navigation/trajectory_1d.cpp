// The phases of one-axis bang-bang motion, built case by case in a frame where the target lies
// ahead (symbols as ai/bang_bang.cpp: s distance, v0 speed towards the target, a_u speed-up,
// a_b braking, v_m max speed).
#include "ai/navigation/trajectory_1d.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace susano::ai {

namespace {

double finite_or_zero(double x) {
  return std::isfinite(x) ? x : 0.0;
}

bool usable(const BangBangLimits& l) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  return positive(l.acc_speedup) && positive(l.acc_brake) && positive(l.max_speed);
}

}  // namespace

double Trajectory1D::time(double s0, double v0, double s1, const BangBangLimits& limits,
                          double emergency_brake) {
  s0 = finite_or_zero(s0);
  v0 = finite_or_zero(v0);
  s1 = finite_or_zero(s1);
  const double dir = s1 >= s0 ? 1.0 : -1.0;
  const double s = std::abs(s1 - s0);
  const double w = dir * v0;
  if (usable(limits)) {
    const double a = emergency_deceleration(s, w, limits.acc_brake, emergency_brake);
    if (a > 0.0) return w / a;
  }
  return bang_bang_time(s1 - s0, v0, limits);
}

void Trajectory1D::append(double duration, double acc) {
  if (!(duration > 0.0) || count_ == kMaxPhases) return;
  Phase& p = phases_[count_++];
  p.t0 = duration_;
  p.s0 = end_s_;
  p.v0 = end_v_;
  p.acc = acc;
  end_s_ += end_v_ * duration + 0.5 * acc * duration * duration;
  end_v_ += acc * duration;
  duration_ += duration;
}

Trajectory1D Trajectory1D::plan(double s0, double v0, double s1, const BangBangLimits& limits,
                                double emergency_brake) {
  Trajectory1D t;
  s0 = finite_or_zero(s0);
  v0 = finite_or_zero(v0);
  s1 = finite_or_zero(s1);
  t.end_s_ = s0;
  t.end_v_ = v0;
  t.final_position_ = s0;
  if (!usable(limits) || (s0 == s1 && v0 == 0.0)) {
    t.end_v_ = 0.0;
    return t;
  }
  const double a_u = limits.acc_speedup;
  const double a_b = limits.acc_brake;
  const double v_m = limits.max_speed;
  // Work with the target ahead: `dir` turns accelerations of that frame into real ones.
  const double dir = s1 >= s0 ? 1.0 : -1.0;
  double s = std::abs(s1 - s0);
  double w = dir * v0;

  // From speed 0 <= w <= v_m with the stopping distance within s: speed up, cruise, brake, in
  // the direction `sign` of the frame.
  const auto speed_up_then_brake = [&](double dist, double w0, double sign) {
    const double v_peak = std::sqrt((2.0 * a_u * a_b * dist + a_b * w0 * w0) / (a_u + a_b));
    if (v_peak <= v_m) {
      t.append((v_peak - w0) / a_u, sign * dir * a_u);
      t.append(v_peak / a_b, -sign * dir * a_b);
      return;
    }
    const double d_up = (v_m * v_m - w0 * w0) / (2.0 * a_u);
    const double d_brake = v_m * v_m / (2.0 * a_b);
    t.append((v_m - w0) / a_u, sign * dir * a_u);
    t.append(std::max(0.0, dist - d_up - d_brake) / v_m, 0.0);
    t.append(v_m / a_b, -sign * dir * a_b);
  };

  if (const double a = emergency_deceleration(s, w, a_b, emergency_brake); a > 0.0) {
    // Braking harder than planned instead of overshooting.
    t.append(w / a, -dir * a);
  } else {
    if (w < 0.0) {
      // Moving away: brake to rest, which adds the braking distance to the way.
      t.append(-w / a_b, dir * a_b);
      s += w * w / (2.0 * a_b);
      w = 0.0;
    }
    const double d_stop = w * w / (2.0 * a_b);
    if (d_stop >= s) {
      // Too fast to stop in time: brake at once, overshoot by d_stop - s, come back from rest.
      t.append(w / a_b, -dir * a_b);
      const double back = d_stop - s;
      if (back > 0.0) speed_up_then_brake(back, 0.0, -1.0);
    } else if (w > v_m) {
      // Above the speed cap: brake to v_m, cruise, brake onto the point (see bang_bang_time).
      const double d_slow = (w * w - v_m * v_m) / (2.0 * a_b);
      const double d_brake = v_m * v_m / (2.0 * a_b);
      t.append((w - v_m) / a_b, -dir * a_b);
      t.append(std::max(0.0, s - d_slow - d_brake) / v_m, 0.0);
      t.append(v_m / a_b, -dir * a_b);
    } else {
      speed_up_then_brake(s, w, 1.0);
    }
  }
  // The phases end on the target up to rounding; rest exactly there.
  t.final_position_ = s1;
  t.end_v_ = 0.0;
  return t;
}

int Trajectory1D::phase_at(double t) const {
  int i = 0;
  while (i + 1 < count_ && t >= phases_[i + 1].t0) ++i;
  return i;
}

double Trajectory1D::position(double t) const {
  if (count_ == 0 || t >= duration_) return final_position_;
  if (t <= 0.0) return phases_[0].s0;
  const Phase& p = phases_[phase_at(t)];
  const double dt = t - p.t0;
  return p.s0 + p.v0 * dt + 0.5 * p.acc * dt * dt;
}

void Trajectory1D::sample(const double* times, int n, double* out, int stride) const {
  for (int k = sample_motion(times, n, out, stride); k < n; ++k) {
    out[static_cast<std::ptrdiff_t>(k) * stride] = final_position_;
  }
}

int Trajectory1D::sample_motion(const double* times, int n, double* out, int stride) const {
  // As position() for each time, phase by phase: the times are sorted, so each phase takes the
  // run of them that falls before the next phase starts.
  const auto at = [&](int k) -> double& { return out[static_cast<std::ptrdiff_t>(k) * stride]; };
  int k = 0;
  if (count_ > 0) {
    // The duration is positive with a phase: the start for the times up to 0.
    for (; k < n && times[k] <= 0.0; ++k) at(k) = phases_[0].s0;
    for (int i = 0; i < count_; ++i) {
      const Phase& p = phases_[static_cast<std::size_t>(i)];
      const double end = i + 1 < count_ ? phases_[static_cast<std::size_t>(i) + 1].t0 : duration_;
      // position()'s arithmetic, with 0.5 a (its first product) once per phase.
      const double half_acc = 0.5 * p.acc;
      for (; k < n && times[k] < end; ++k) {
        const double dt = times[k] - p.t0;
        at(k) = p.s0 + p.v0 * dt + half_acc * dt * dt;
      }
    }
  }
  return k;
}

double Trajectory1D::velocity(double t) const {
  if (count_ == 0 || t >= duration_) return 0.0;
  if (t <= 0.0) return phases_[0].v0;
  const Phase& p = phases_[phase_at(t)];
  return p.v0 + p.acc * (t - p.t0);
}

double Trajectory1D::acceleration(double t) const {
  if (count_ == 0 || t >= duration_) return 0.0;
  return phases_[phase_at(std::max(t, 0.0))].acc;
}

}  // namespace susano::ai
