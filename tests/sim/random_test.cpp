// The seeded random numbers: reproducible, in range, with the right moments.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/random.h"

namespace susano::sim {
namespace {

TEST(Random, SameSeedSameNumbersDifferentSeedDifferentNumbers) {
  Random a(42), b(42), c(43);
  int differences = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differences += x != c.normal() ? 1 : 0;
  }
  EXPECT_GT(differences, 90);
}

TEST(Random, UniformAndBelowStayInRange) {
  Random r(1);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_LT(r.below(7), 7u);
  }
  EXPECT_EQ(r.below(1), 0u);
  EXPECT_EQ(r.below(0), 0u);
}

TEST(Random, NormalHasMeanZeroAndUnitVariance) {
  Random r(7);
  constexpr int kSamples = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = r.normal();
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / kSamples;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum_sq / kSamples - mean * mean), 1.0, 0.01);
}

TEST(Random, DisabledEffectsDrawNothing) {
  Random a(5), b(5);
  EXPECT_FALSE(a.bernoulli(0.0));
  EXPECT_EQ(a.normal(0.0), 0.0);
  EXPECT_EQ(a.uniform(), b.uniform());
}

TEST(Random, BernoulliMatchesItsProbability) {
  Random r(11);
  constexpr int kSamples = 100000;
  int hits = 0;
  for (int i = 0; i < kSamples; ++i) hits += r.bernoulli(0.3) ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(hits) / kSamples, 0.3, 0.01);
  EXPECT_TRUE(r.bernoulli(1.0));
}

}  // namespace
}  // namespace susano::sim
