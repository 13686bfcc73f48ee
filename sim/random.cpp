// Distributions on std::mt19937_64 output: uniform from 53 bits, Box-Muller normals, unbiased
// integers by rejection.
#include "sim/random.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace susano::sim {

namespace {
// A double has 53 significant bits; the top 53 of 64 engine bits fill them exactly.
constexpr int kDiscardedBits = 64 - std::numeric_limits<double>::digits;
constexpr double kTwoToMinus53 = 1.0 / static_cast<double>(std::uint64_t{1} << 53);
// SplitMix64 (Steele, Lea, Flood 2014): the golden-ratio increment and the two mixing multipliers.
constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ull;
constexpr std::uint64_t kMixMultiplier1 = 0xbf58476d1ce4e5b9ull;
constexpr std::uint64_t kMixMultiplier2 = 0x94d049bb133111ebull;
constexpr int kMixShift1 = 30;
constexpr int kMixShift2 = 27;
constexpr int kMixShift3 = 31;
}  // namespace

std::uint64_t stream_seed(std::uint64_t seed, RandomStream stream) {
  if (stream == RandomStream::kVision) return seed;
  std::uint64_t z = seed + (static_cast<std::uint64_t>(stream) + 1) * kGoldenGamma;
  z = (z ^ (z >> kMixShift1)) * kMixMultiplier1;
  z = (z ^ (z >> kMixShift2)) * kMixMultiplier2;
  return z ^ (z >> kMixShift3);
}

double Random::uniform() {
  return static_cast<double>(engine_() >> kDiscardedBits) * kTwoToMinus53;
}

bool Random::bernoulli(double p) {
  if (!(p > 0.0)) return false;
  return uniform() < p;
}

double Random::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  // u1 in (0, 1] so that the logarithm is finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_normal_ = radius * std::sin(angle);
  has_spare_normal_ = true;
  return radius * std::cos(angle);
}

std::uint64_t Random::below(std::uint64_t n) {
  if (n == 0) return 0;
  // Accept only values below the largest multiple of n that fits, so every residue is equally
  // likely.
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = max - (max % n + 1) % n;
  std::uint64_t value = engine_();
  while (value > limit) value = engine_();
  return value % n;
}

}  // namespace susano::sim
