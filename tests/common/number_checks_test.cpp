// Tests of common/number_checks: exact number texts, the positive / non-negative checks, and
// limits that allow for the rounding of a value computed from parts.
#include "common/number_checks.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace susano {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(NumberText, ShortestTextThatReadsBack) {
  EXPECT_EQ(number_text(50.0), "50");
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(-12.0), "-12");
  EXPECT_EQ(number_text(1e-7), "1e-07");  // std::to_string would say 0.000000
  EXPECT_EQ(number_text(kInf), "inf");
  EXPECT_EQ(number_text(-kInf), "-inf");
  EXPECT_EQ(number_text(kNaN), "nan");
  for (const double x : {0.123456789012345, 4.7999999999999998, 1.0 / 3.0, 6.02e23, -2.5e-300}) {
    EXPECT_EQ(std::stod(number_text(x)), x) << number_text(x);
  }
}

TEST(NumberChecks, PositiveAndNonNegative) {
  EXPECT_TRUE(is_positive(1e-300));
  EXPECT_FALSE(is_positive(0.0));
  EXPECT_FALSE(is_positive(kInf));
  EXPECT_FALSE(is_positive(kNaN));
  EXPECT_TRUE(is_non_negative(0.0));
  EXPECT_FALSE(is_non_negative(-1e-300));
  EXPECT_FALSE(is_non_negative(kNaN));
  EXPECT_FALSE(positive_problem("dt", 0.005));
  EXPECT_EQ(*positive_problem("dt", -1e-7), "dt must be positive and finite, got -1e-07");
  EXPECT_FALSE(non_negative_problem("gap", 0.0));
  EXPECT_EQ(*non_negative_problem("gap", kNaN), "gap must be non-negative and finite, got nan");
}

TEST(NumberChecks, ExceedsLimitAllowsForRoundingOnly) {
  // A 20 m/s kick at 20 degrees, split into components and put back together, comes out a few
  // units in the last place above 20: that is 20.
  const double direction = 20.0 * std::acos(-1.0) / 180.0;
  const double speed = std::hypot(20.0 * std::cos(direction), 20.0 * std::sin(direction));
  EXPECT_FALSE(exceeds_limit(speed, 20.0));
  EXPECT_FALSE(exceeds_limit(20.0, 20.0));
  EXPECT_TRUE(exceeds_limit(20.0 + 1e-9, 20.0));  // a real excess, however small
  EXPECT_TRUE(exceeds_limit(kNaN, 20.0));
  EXPECT_TRUE(exceeds_limit(kInf, 20.0));
  EXPECT_FALSE(exceeds_limit(-1.0, 0.0));
}

}  // namespace
}  // namespace susano
