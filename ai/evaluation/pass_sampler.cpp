// Pass sampling: a fixed grid plus our robots' positions, rated in a fixed order; the best few
// improved by a compass search (try +-x, +-y at a step, move to the best gain, else halve the
// step); then the best distinct ones.
#include "ai/evaluation/pass_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

namespace {

/// Smallest grid spacing and search step [m] whatever the parameters say (bounded work).
constexpr double kMinStep = 0.05;

/// Indices of `ratings` ordered best first, ties by index.
template <std::size_t N>
void best_first(const std::array<PassRating, N>& ratings, int count, std::array<int, N>& order) {
  for (int i = 0; i < count; ++i) order[i] = i;
  // A strict total order (std::stable_sort could allocate a buffer).
  std::sort(order.begin(), order.begin() + count, [&](int a, int b) {
    if (ratings[a].rating != ratings[b].rating) return ratings[a].rating > ratings[b].rating;
    return a < b;
  });
}

}  // namespace

PassRating PassSampler::rate_point(const WorldState& world, const BallModel& model,
                                   const Vec2& point, std::optional<std::uint32_t> passer,
                                   double threshold) {
  // Only a rating at or above `threshold` matters: the rating stops below it.
  PassParams pass = params_.pass;
  pass.min_rating = std::max(pass.min_rating, threshold);
  // The receiver: ours that gets there soonest (not the passer, not the keeper). The nearest
  // first; then distance over top speed, a lower bound of a robot's time, skips most others.
  const auto eligible = [&](const TrackedRobot& r) {
    return !(passer && r.id == *passer) && r.id != world.our_keeper;
  };
  const TrackedRobot* receiver = nullptr;
  double nearest = std::numeric_limits<double>::infinity();
  for (const TrackedRobot& r : world.ours) {
    const double d2 = (point - r.position).squaredNorm();
    if (eligible(r) && d2 < nearest) {
      nearest = d2;
      receiver = &r;
    }
  }
  if (receiver) {
    double best_time =
        arrival_time(receiver->position, receiver->velocity, point, pass.receiver_limits);
    const double max_speed = pass.receiver_limits.vel_absolute_max;
    for (const TrackedRobot& r : world.ours) {
      if (&r == receiver || !eligible(r)) continue;
      if ((point - r.position).norm() >= best_time * max_speed) continue;
      const double t = arrival_time(r.position, r.velocity, point, pass.receiver_limits);
      if (t < best_time) {
        best_time = t;
        receiver = &r;
      }
    }
  }
  const Vec2& from = world.ball.position;
  ++ratings_;
  // Cheap terms, then the shot (once per point, for either kind), then the risk.
  PassRating best = plan_pass(world, model, from, point, receiver, PassKind::kStraight, pass);
  if (best.rating <= 0.0) return best;
  const Shot shot = evaluate_shot(world, model, point, best.receiver, pass.shot);
  add_shot_term(best, shot, pass);
  add_risk_term(best, world, model, pass);
  // A chip is slower and lands short: worth trying only over an opponent who threatens the
  // straight pass.
  if (params_.try_chip && best.risk_rated && best.risk.risk > params_.chip_above_risk) {
    ++ratings_;
    PassRating chip = plan_pass(world, model, from, point, receiver, PassKind::kChip, pass);
    add_shot_term(chip, shot, pass);
    add_risk_term(chip, world, model, pass);
    if (chip.rating > best.rating) best = chip;
  }
  return best;
}

void PassSampler::start_round() {
  ratings_ = 0;
  count_ = 0;
  n_top_ = 0;
}

void PassSampler::reset() {
  n_results_ = 0;
  grid_cursor_ = 0;
  since_search_ = 0;
}

void PassSampler::add_candidate(const WorldState& world, const BallModel& model, const Vec2& point,
                                std::optional<std::uint32_t> passer, double step) {
  if (count_ == kMaxPassCandidates) return;
  // The best `kept` ratings so far: a candidate below the last of them cannot be searched
  // locally or returned (unless returned ones crowd together), so its rating stops early.
  const int kept =
      std::clamp(params_.refine_count + params_.results, 1, static_cast<int>(top_.size()));
  const double bar = n_top_ < kept ? 0.0 : top_[kept - 1];
  const PassRating& r = candidates_[count_] = rate_point(world, model, point, passer, bar);
  steps_[count_++] = step;
  if (r.rating <= 0.0 || (n_top_ == kept && r.rating <= top_[kept - 1])) return;
  int i = std::min(n_top_, kept - 1);
  for (; i > 0 && top_[i - 1] < r.rating; --i) top_[i] = top_[i - 1];
  top_[i] = r.rating;
  n_top_ = std::min(n_top_ + 1, kept);
}

void PassSampler::add_robot_spots(const WorldState& world, const BallModel& model,
                                  std::optional<std::uint32_t> passer) {
  if (!params_.at_our_robots) return;
  for (const TrackedRobot& r : world.ours) {
    if ((passer && r.id == *passer) || r.id == world.our_keeper) continue;
    add_candidate(world, model, r.position, passer, params_.refine_step);
  }
}

int PassSampler::grid_size(const FieldGeometry& field) const {
  const double spacing = std::max(params_.grid_spacing, kMinStep);
  const double x0 = params_.grid_start_fraction * field.half_length();
  const int rows = static_cast<int>(std::floor((field.half_length() - x0) / spacing)) + 1;
  const int columns = static_cast<int>(std::floor(field.field_width / spacing));
  return std::clamp(rows, 0, kMaxPassCandidates) * std::clamp(columns, 0, kMaxPassCandidates);
}

Vec2 PassSampler::grid_point(const FieldGeometry& field, int index) const {
  // Row by row from our side, centred across the field.
  const double spacing = std::max(params_.grid_spacing, kMinStep);
  const double x0 = params_.grid_start_fraction * field.half_length();
  const int columns = std::max(1, static_cast<int>(std::floor(field.field_width / spacing)));
  const double y0 = -0.5 * (columns - 1) * spacing;
  return {x0 + (index / columns) * spacing, y0 + (index % columns) * spacing};
}

int PassSampler::compass_step(const WorldState& world, const BallModel& model, int k,
                              std::optional<std::uint32_t> passer) {
  PassRating& c = candidates_[k];
  const double step = steps_[k];
  const Vec2 centre = c.to;
  const Vec2 moves[] = {{step, 0.0}, {-step, 0.0}, {0.0, step}, {0.0, -step}};
  bool moved = false;
  for (const Vec2& move : moves) {
    // Only a better neighbour matters: its rating stops below the present one.
    const PassRating n = rate_point(world, model, centre + move, passer, c.rating);
    if (n.rating > c.rating) {
      c = n;
      moved = true;
    }
  }
  if (!moved) steps_[k] = std::max(step / 2.0, std::max(params_.min_refine_step, kMinStep));
  return 4;
}

std::span<const PassRating> PassSampler::select_results() {
  std::array<int, kMaxPassCandidates> order;
  best_first(candidates_, count_, order);
  const int wanted = std::clamp(params_.results, 0, kMaxPassResults);
  const double separation2 = params_.min_separation * params_.min_separation;
  n_results_ = 0;
  for (int i = 0; i < count_ && n_results_ < wanted; ++i) {
    const PassRating& c = candidates_[order[i]];
    if (c.rating <= 0.0) break;
    bool distinct = true;
    for (int j = 0; j < n_results_; ++j) {
      if ((results_[j].to - c.to).squaredNorm() < separation2) distinct = false;
    }
    if (!distinct) continue;
    result_steps_[n_results_] = steps_[order[i]];
    results_[n_results_++] = c;
  }
  return std::span(results_).first(static_cast<std::size_t>(n_results_));
}

std::span<const PassRating> PassSampler::sample(const WorldState& world, const BallModel& model,
                                                std::optional<std::uint32_t> passer) {
  reset();
  start_round();
  // Our robots' spots first (the seed's receiver scan): often good, they raise the bar early.
  add_robot_spots(world, model, passer);
  const int n_grid = grid_size(world.field);
  for (int i = 0; i < n_grid; ++i) {
    add_candidate(world, model, grid_point(world.field, i), passer, params_.refine_step);
  }

  // The local search around the best few, until its steps are small or its budget spent.
  std::array<int, kMaxPassCandidates> order;
  best_first(candidates_, count_, order);
  const int refined = std::min(std::max(params_.refine_count, 0), count_);
  const double min_step = std::max(params_.min_refine_step, kMinStep);
  for (int k = 0; k < refined; ++k) {
    if (candidates_[order[k]].rating <= 0.0) break;
    int spent = 0;
    while (steps_[order[k]] > min_step && spent < params_.max_refine_ratings) {
      spent += compass_step(world, model, order[k], passer);
    }
  }
  return select_results();
}

std::span<const PassRating> PassSampler::update(const WorldState& world, const BallModel& model,
                                                std::optional<std::uint32_t> passer) {
  // Between searches: the last one's passes, for the same passer.
  if (since_search_ > 0 && since_search_ < params_.update_interval && passer == searched_passer_) {
    ++since_search_;
    ratings_ = 0;
    return std::span(results_).first(static_cast<std::size_t>(n_results_));
  }
  since_search_ = 1;
  searched_passer_ = passer;
  // Last tick's passes where they are now, then one local-search step each.
  std::array<PassRating, kMaxPassResults> kept;
  std::array<double, kMaxPassResults> kept_steps;
  const int n_kept = n_results_;
  std::copy_n(results_.begin(), n_kept, kept.begin());
  std::copy_n(result_steps_.begin(), n_kept, kept_steps.begin());
  start_round();
  for (int i = 0; i < n_kept; ++i) {
    add_candidate(world, model, kept[i].to, passer, kept_steps[i]);
    if (candidates_[count_ - 1].rating > 0.0) compass_step(world, model, count_ - 1, passer);
  }
  add_robot_spots(world, model, passer);
  const int n_grid = grid_size(world.field);
  const int slice = std::min(std::max(params_.grid_points_per_update, 0), n_grid);
  for (int i = 0; i < slice; ++i) {
    grid_cursor_ = grid_cursor_ % n_grid;
    add_candidate(world, model, grid_point(world.field, grid_cursor_++), passer,
                  params_.refine_step);
  }
  return select_results();
}

}  // namespace susano::ai
