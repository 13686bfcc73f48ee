// Seeded random numbers for the realism (vision, radio, robots): a std::mt19937_64 with
// distributions written here, so that a seed always gives the same numbers, and one independent
// stream per effect.
#pragma once

#include <cstdint>
#include <random>

namespace susano::sim {

/// The random streams of a match, one per effect, so that turning one effect on or off leaves the
/// draws of every other unchanged.
enum class RandomStream : std::uint64_t {
  kVision,               // vision noise, missed and false detections (the match seed itself)
  kBallArea,             // noise on the ball's image area
  kCameraPositionError,  // the direction of each camera's calibration error
  kKickSpeed,            // kick speed errors
  kKickDirection,        // kick direction errors
  kChipAngle,            // chip angle errors
  kDribblerPull,         // the dribbler's pull limit at each capture
  kCommandLoss,          // lost robot commands
  kResponseLoss,         // lost robot reports
};

/// The seed of `stream` in a match seeded with `seed`: for kVision the seed itself (so the vision
/// draws what it drew before streams existed), else a SplitMix64 mix of seed and stream.
std::uint64_t stream_seed(std::uint64_t seed, RandomStream stream);

/// Deterministic random numbers from one seed.
///
/// std::mt19937_64's output sequence is fixed by the C++ standard, but the standard library's
/// distributions (std::uniform_real_distribution, std::normal_distribution, ...) are not: libstdc++
/// and libc++ turn the same engine output into different numbers, and an implementation may change
/// between releases. The distributions are therefore implemented here on the raw engine output.
/// The normal variates use std::log, std::sqrt, std::cos and std::sin; glibc's are deterministic,
/// so a seed gives bit-identical results on one platform (compiler, libm), and may differ in the
/// last bits on another.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), from the top 53 bits of one engine output.
  double uniform();
  /// True with probability `p`. Draws nothing (and returns false) when p <= 0, so that a
  /// disabled effect leaves the sequence of the others unchanged.
  bool bernoulli(double p);
  /// Standard normal variate (Box-Muller; the second value of each pair is kept for the next call).
  double normal();
  /// Normal variate with mean 0 and standard deviation `stddev`; draws nothing when stddev <= 0.
  double normal(double stddev) { return stddev > 0.0 ? stddev * normal() : 0.0; }
  /// Uniform integer in [0, n) for n >= 1 (rejection sampling, no modulo bias); 0 for n = 0.
  std::uint64_t below(std::uint64_t n);

 private:
  std::mt19937_64 engine_;
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

}  // namespace susano::sim
