// Where to pass: receive points sampled on a grid over the field and at our robots, the best
// improved by a local (compass) search, the best few returned; at once or spread over ticks.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "ai/evaluation/pass.h"

namespace susano::ai {

/// Most candidates one sampling rates before the local search.
inline constexpr int kMaxPassCandidates = 256;
/// Most passes one sampling returns.
inline constexpr int kMaxPassResults = 8;

/// How receive points are searched. Rationale and sources: docs/ai/evaluation.md.
struct PassSamplerParams {
  /// [m] Spacing of the grid of candidates (Susano's choice: 1 m gives 72 points in Division A).
  double grid_spacing = 1.0;
  /// The grid runs from this fraction of the half length (negative: our half) to their goal line.
  double grid_start_fraction = -0.2;
  /// Each of our robots' positions is a candidate too (the seed's receiver scan, Fig. 5).
  bool at_our_robots = true;
  /// Also try a chip to a candidate and keep the better of the two...
  bool try_chip = true;
  /// ...when the straight pass there risks more than this (a chip is slower; Susano's choice).
  double chip_above_risk = 0.1;
  /// How many of the best candidates get the local search.
  int refine_count = 3;
  /// [m] First step of the compass search, halved after each step without a gain, down to
  /// min_refine_step (Thunderbots use gradient steps; this needs no derivative).
  double refine_step = 0.4;
  double min_refine_step = 0.1;
  /// Most ratings one local search of sample() spends (four per step).
  int max_refine_ratings = 8;
  /// [m] Returned passes are at least this far apart (distinct options for the strategy).
  double min_separation = 0.6;
  /// How many passes to return (at most kMaxPassResults).
  int results = 3;
  /// Grid points one update() rates (round robin: Division A's 72 in four ticks).
  int grid_points_per_update = 18;
  /// update() searches on every this many calls and returns the passes of its last search on
  /// the calls between (Susano's choice for speed: ratings two ticks old are 30 ms old, which
  /// is far below the second a pass takes; the sampler was the largest part of the AI tick).
  /// A different passer, or a reset(), searches at once.
  int update_interval = 3;
  /// How each pass is rated.
  PassParams pass;
};

/// Receive points for a pass from the ball, each for our robot that gets there soonest (not
/// `passer`, not our keeper). Results: rating > 0, best first, valid until the next call.
/// Holds its buffers: allocation-free.
class PassSampler {
 public:
  explicit PassSampler(PassSamplerParams params = {}) : params_(params) {}

  /// The full search at once: our robots' spots, the whole grid, the local search around the
  /// best. Forgets what earlier calls found.
  std::span<const PassRating> sample(const WorldState& world, const BallModel& model,
                                     std::optional<std::uint32_t> passer);
  /// One tick of a search spread over ticks (as Thunderbots keep and improve their passes): last
  /// tick's passes re-rated and moved one search step, our robots' spots, the next grid points;
  /// on every update_interval-th call only, the last search's passes otherwise.
  std::span<const PassRating> update(const WorldState& world, const BallModel& model,
                                     std::optional<std::uint32_t> passer);
  /// Forget the passes kept for update() and restart its grid round.
  void reset();
  /// Ratings (points tried, chips counted apart) of the last call, for benchmarks.
  int ratings() const { return ratings_; }
  const PassSamplerParams& params() const { return params_; }

 private:
  /// The best pass to `point`: straight, and chip when enabled, for the quickest receiver; its
  /// rating stops (0) as soon as it cannot reach `threshold`.
  PassRating rate_point(const WorldState& world, const BallModel& model, const Vec2& point,
                        std::optional<std::uint32_t> passer, double threshold);
  /// Rates `point` as a new candidate, against the bar of the best ratings so far.
  void add_candidate(const WorldState& world, const BallModel& model, const Vec2& point,
                     std::optional<std::uint32_t> passer, double step);
  /// Rates our robots' spots as candidates.
  void add_robot_spots(const WorldState& world, const BallModel& model,
                       std::optional<std::uint32_t> passer);
  /// Grid point `index` (row by row from our side) of `world`'s field; the count is grid_size.
  Vec2 grid_point(const FieldGeometry& field, int index) const;
  int grid_size(const FieldGeometry& field) const;
  /// One compass step around candidate `k`: move to the best of four neighbours at its step,
  /// or halve the step; returns the ratings spent.
  int compass_step(const WorldState& world, const BallModel& model, int k,
                   std::optional<std::uint32_t> passer);
  /// The best distinct candidates into results_.
  std::span<const PassRating> select_results();
  void start_round();

  PassSamplerParams params_;
  std::array<PassRating, kMaxPassCandidates> candidates_;
  std::array<double, kMaxPassCandidates> steps_{};  // [m] each candidate's search step
  int count_ = 0;
  std::array<double, 2 * kMaxPassResults> top_{};  // best ratings of this call, best first
  int n_top_ = 0;
  std::array<PassRating, kMaxPassResults> results_;
  std::array<double, kMaxPassResults> result_steps_{};
  int n_results_ = 0;
  int grid_cursor_ = 0;   // next grid point of update()
  int since_search_ = 0;  // update() calls since its last search (0: search on the next)
  std::optional<std::uint32_t> searched_passer_;  // the passer of update()'s last search
  int ratings_ = 0;
};

}  // namespace susano::ai
