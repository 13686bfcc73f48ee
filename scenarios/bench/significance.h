// The statistics the benchmark states its confidence with: the Wilson score interval of a rate,
// a two-proportion z-test on two win rates, and a paired t-test on per-seed differences.
#pragma once

#include <cstddef>
#include <span>

namespace susano::scenarios {

/// z of a two-sided 95% interval: the 97.5% quantile of the standard normal distribution.
inline constexpr double kZ95 = 1.959963984540054;

/// A rate's confidence interval, both ends in [0, 1].
struct Interval {
  double low = 0.0;
  double high = 1.0;
};

/// The Wilson score interval of `successes` out of `trials` at normal quantile `z` (Wilson
/// 1927): (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n). [0, 1] for no trials.
Interval wilson_interval(int successes, int trials, double z = kZ95);

/// A two-sided test's statistic and p-value.
struct TestResult {
  double statistic = 0.0;  // z or t
  double p_value = 1.0;    // two-sided
  bool valid = false;      // false when the test cannot be computed (too few data, no variance)
};

/// Two-sided p-value of a standard normal statistic: P(|Z| >= |z|) = erfc(|z| / sqrt 2).
double normal_two_sided_p(double z);

/// Two-sided p-value of Student's t with `dof` degrees of freedom: I_{dof/(dof+t^2)}(dof/2, 1/2),
/// the regularized incomplete beta function.
double student_t_two_sided_p(double t, double dof);

/// The regularized incomplete beta function I_x(a, b) for a, b > 0, x in [0, 1] (continued
/// fraction, Numerical Recipes 3rd ed. section 6.4).
double regularized_incomplete_beta(double x, double a, double b);

/// Two-proportion z-test of H0 "both rates are equal", with the pooled rate:
/// z = (p2 - p1) / sqrt(p (1 - p) (1/n1 + 1/n2)), p = (x1 + x2) / (n1 + n2). Invalid when a
/// sample is empty or the pooled rate is 0 or 1 (then both samples agree exactly; p-value 1).
TestResult two_proportion_z_test(int successes1, int trials1, int successes2, int trials2);

/// Paired t-test of H0 "the mean difference is 0" on `differences` (new minus base, one per
/// pair): t = mean / (sd / sqrt n), n - 1 degrees of freedom. Invalid with fewer than 2 pairs
/// or zero variance (then p-value 1 if the mean is 0, else 0).
TestResult paired_t_test(std::span<const double> differences);

}  // namespace susano::scenarios
