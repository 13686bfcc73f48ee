#include "scenarios/bench/significance.h"

#include <cmath>
#include <limits>

namespace susano::scenarios {

namespace {

/// Continued-fraction iterations and tolerance of the incomplete beta function (Numerical
/// Recipes' betacf: converges in O(sqrt(max(a, b))) iterations).
constexpr int kBetaIterations = 300;
constexpr double kBetaEpsilon = 1e-15;
constexpr double kTiny = 1e-300;  // keeps the Lentz recurrences away from division by zero

double beta_continued_fraction(double x, double a, double b) {
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kBetaIterations; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kBetaEpsilon) break;
  }
  return h;
}

}  // namespace

Interval wilson_interval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::fmax(0.0, centre - half), std::fmin(1.0, centre + half)};
}

double normal_two_sided_p(double z) {
  return std::erfc(std::fabs(z) / std::sqrt(2.0));
}

double regularized_incomplete_beta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  // The continued fraction converges fast for x < (a + 1) / (a + b + 2); use the symmetry
  // I_x(a, b) = 1 - I_{1-x}(b, a) otherwise.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(x, a, b) / a;
  return 1.0 - front * beta_continued_fraction(1.0 - x, b, a) / b;
}

double student_t_two_sided_p(double t, double dof) {
  if (!std::isfinite(t)) return 0.0;
  return regularized_incomplete_beta(dof / (dof + t * t), dof / 2.0, 0.5);
}

TestResult two_proportion_z_test(int successes1, int trials1, int successes2, int trials2) {
  TestResult r;
  if (trials1 <= 0 || trials2 <= 0) return r;
  const double p1 = static_cast<double>(successes1) / trials1;
  const double p2 = static_cast<double>(successes2) / trials2;
  const double pooled = static_cast<double>(successes1 + successes2) / (trials1 + trials2);
  const double variance = pooled * (1.0 - pooled) * (1.0 / trials1 + 1.0 / trials2);
  if (!(variance > 0.0)) return r;
  r.statistic = (p2 - p1) / std::sqrt(variance);
  r.p_value = normal_two_sided_p(r.statistic);
  r.valid = true;
  return r;
}

TestResult paired_t_test(std::span<const double> differences) {
  TestResult r;
  const std::size_t n = differences.size();
  if (n < 2) return r;
  double sum = 0.0;
  for (double d : differences) sum += d;
  const double mean = sum / static_cast<double>(n);
  double squares = 0.0;
  for (double d : differences) squares += (d - mean) * (d - mean);
  const double variance = squares / static_cast<double>(n - 1);
  if (!(variance > 0.0)) {
    r.p_value = mean == 0.0 ? 1.0 : 0.0;
    r.statistic = mean == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), mean);
    return r;
  }
  r.statistic = mean / std::sqrt(variance / static_cast<double>(n));
  r.p_value = student_t_two_sided_p(r.statistic, static_cast<double>(n - 1));
  r.valid = true;
  return r;
}

}  // namespace susano::scenarios
