// The sub-destination search: the straight path, the previous detour, the robot's braking point,
// points beside the first obstacle, and a part of a ring around the robot, each judged by its
// duration and its first collision on the grid.
#include "ai/navigation/path_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Passes of free_target over the obstacles.
constexpr int kFreeTargetPasses = 3;
/// A switch this close [s] to the end of the way to the sub-destination is the arrival there.
constexpr double kSwitchAtArrival = 1e-3;
/// [m] a point this far beyond an obstacle's reach grown by a margin is farther than the margin
/// from it whatever the rounding of the exact distance (a nanometre).
constexpr double kReachSlack = 1e-9;

/// False when `p` is surely at least `margin` [m] from obstacle `i` of `set` at every grid
/// time, by its reach alone, so that the exact distance need not be computed.
bool may_be_within(const ObstacleSet& set, int i, const Vec2& p, double margin) {
  const Obstacle& o = set[i];
  // These two reach everywhere but a box, or have no box.
  if (o.shape == ObstacleShape::kOutsideRectangle || o.shape == ObstacleShape::kHalfPlane) {
    return true;
  }
  return set.total_reach(i).grown(margin + kReachSlack).contains(p);
}

}  // namespace

struct PathPlanner::Candidate {
  Path path;
  CollisionCheck collision;
  double cost = kInfinity;
  bool incumbent = false;
};

PathPlanner::PathPlanner(const PathPlannerParams& params) : params_(params) {
  const auto positive_or = [](double x, double fallback) { return x > 0.0 ? x : fallback; };
  grid_.fine_step =
      positive_or(params.collision_fine_step, PathPlannerParams{}.collision_fine_step);
  grid_.coarse_step =
      positive_or(params.collision_coarse_step, PathPlannerParams{}.collision_coarse_step);
  const double horizon = std::max(0.0, params.collision_horizon);
  const double fine = std::clamp(params.collision_fine_horizon, 0.0, horizon);
  grid_.fine_count =
      std::clamp(static_cast<int>(std::ceil(fine / grid_.fine_step - 1e-9)) + 1, 1, kMaxSamples);
  const double rest = std::max(0.0, horizon - grid_.time(grid_.fine_count - 1));
  grid_.count =
      std::clamp(grid_.fine_count + static_cast<int>(std::ceil(rest / grid_.coarse_step - 1e-9)), 1,
                 kMaxSamples);
  for (int k = 0; k < grid_.count; ++k) times_[static_cast<std::size_t>(k)] = grid_.time(k);
}

double PathPlanner::base_cost(const Path& path, bool incumbent) const {
  double cost = path.duration();
  if (incumbent) cost -= params_.hysteresis_time;
  if (previous_heading_) {
    const Vec2 ahead = path.position(params_.heading_lookahead) - position_;
    if (ahead.norm() >= params_.heading_min_displacement) {
      cost += params_.heading_change_cost *
              std::abs(angle_difference(angle_of(ahead), *previous_heading_));
    }
  }
  return cost;
}

void PathPlanner::evaluate(const Path& path, bool incumbent, Candidate& best) {
  // Penalties only add: a path that cannot beat the best even without a collision is not checked.
  double cost = base_cost(path, incumbent);
  if (cost >= best.cost) return;
  ++evaluated_;
  const int scratch = 1 - best_;
  std::array<Vec2, kMaxSamples>& samples = samples_[scratch];
  const int rests_from = path.sample(times_.data(), grid_.count, samples.data(), scratch_.data());
  rests_from_[static_cast<std::size_t>(scratch)] = rests_from;
  CollisionCheckParams check = params_.collision;
  if (!incumbent) check.extra_margin += params_.hysteresis_margin;
  const CollisionCheck collision =
      first_collision(std::span<const Vec2>(samples.data(), static_cast<std::size_t>(grid_.count)),
                      *obstacles_, check, rests_from);
  const double urgency = params_.urgent_collision_time - collision.time;
  if (collision.collides()) {
    cost += incumbent && urgency <= 0.0 ? params_.kept_late_collision_penalty
                                        : params_.collision_penalty;
    if (urgency > 0.0) {
      cost += params_.urgent_collision_penalty + params_.early_collision_penalty * urgency;
    }
  }
  // A late collision of the previous choice does not call for a new decision yet.
  if (incumbent) incumbent_free_ = incumbent_free_ || urgency <= 0.0;
  if (cost < best.cost) {
    best.path = path;
    best.collision = collision;
    best.cost = cost;
    best.incumbent = incumbent;
    best_ = scratch;
  }
}

void PathPlanner::try_sub_destination(const Vec2& sub_destination, bool incumbent,
                                      Candidate& best) {
  // A sub-destination inside an area stays there: no detour through it.
  for (int i = 0; i < obstacles_->size(); ++i) {
    const Obstacle& o = (*obstacles_)[i];
    if (!is_circle(o) && may_be_within(*obstacles_, i, sub_destination, 0.0) &&
        obstacle_distance(o, sub_destination, 0, grid_) < 0.0) {
      return;
    }
  }
  const Trajectory2D to_sub =
      Trajectory2D::plan(position_, velocity_, sub_destination, limits_, emergency_brake_);
  const double arrival = to_sub.duration();
  bool turned_early = false;
  for (double switch_time : params_.switch_times) {
    if (!(switch_time > 0.0) || switch_time >= arrival - kSwitchAtArrival) continue;
    turned_early = true;
    // No faster than the straight line at top speed from the switch on: skip the rest when even
    // that cannot beat the best.
    const Vec2 from = to_sub.position(switch_time);
    const double top = std::max(limits_.max_speed, to_sub.velocity(switch_time).norm());
    const double bonus = incumbent ? params_.hysteresis_time : 0.0;
    if (top > 0.0 && switch_time + (target_ - from).norm() / top - bonus >= best.cost) continue;
    // Nor when a lower bound on the way from the switch cannot (the cost only adds to it).
    const Vec2 at_switch = to_sub.velocity(switch_time);
    if (switch_time +
            Trajectory2D::duration_bound(from, at_switch, target_, limits_, emergency_brake_) -
            bonus >=
        best.cost) {
      continue;
    }
    const Trajectory2D to_target =
        Trajectory2D::plan(from, at_switch, target_, limits_, emergency_brake_);
    evaluate(Path::detour(to_sub, switch_time, to_target), incumbent, best);
  }
  if (!turned_early) {
    const Trajectory2D to_target = Trajectory2D::plan(to_sub.final_position(), Vec2::Zero(),
                                                      target_, limits_, emergency_brake_);
    evaluate(Path::detour(to_sub, arrival, to_target), incumbent, best);
  }
}

void PathPlanner::try_around(const Obstacle& o, int k, Candidate& best) {
  for (double clearance : params_.around_clearances) {
    switch (o.shape) {
      case ObstacleShape::kMovingCircle:
      case ObstacleShape::kSampledCircle: {
        const Vec2 c = circle_centre(o, k, grid_);
        const double r = circle_radius(o, k, grid_) + clearance;
        const Vec2 to_c = c - position_;
        const double d = to_c.norm();
        if (d > r) {
          // Past the tangent points on either side.
          const double half = std::asin(r / d);
          const double length = std::sqrt(d * d - r * r) + r;
          const double base = angle_of(to_c);
          try_sub_destination(position_ + unit_vector(base + half) * length, false, best);
          try_sub_destination(position_ + unit_vector(base - half) * length, false, best);
        } else {
          // Too close for tangents: sideways, on either side.
          const Vec2 side = d > 0.0 ? Vec2(perpendicular(to_c) / d) : Vec2(0.0, 1.0);
          try_sub_destination(position_ + side * r, false, best);
          try_sub_destination(position_ - side * r, false, best);
        }
        break;
      }
      case ObstacleShape::kRectangle: {
        const AxisRectangle r = AxisRectangle{o.a, o.b}.grown(o.radius + clearance);
        try_sub_destination(r.min, false, best);
        try_sub_destination(r.max, false, best);
        try_sub_destination(Vec2(r.min.x(), r.max.y()), false, best);
        try_sub_destination(Vec2(r.max.x(), r.min.y()), false, best);
        break;
      }
      case ObstacleShape::kStadium: {
        // Beyond either end, on either side.
        const Segment s{o.a, o.b};
        const Vec2 along = s.length() > 0.0 ? s.direction() : Vec2(1.0, 0.0);
        const Vec2 across = perpendicular(along);
        const double out = o.radius + clearance;
        const std::array<Vec2, 2> ends = {Vec2(s.b + along * out), Vec2(s.a - along * out)};
        for (const Vec2& end : ends) {
          try_sub_destination(end + across * out, false, best);
          try_sub_destination(end - across * out, false, best);
        }
        break;
      }
      case ObstacleShape::kOutsideRectangle:
      case ObstacleShape::kHalfPlane:
        return;  // the ring covers them
    }
  }
}

PathPlan PathPlanner::plan(const Vec2& position, const Vec2& velocity, const Vec2& target,
                           const BangBangLimits& limits, double emergency_brake,
                           const ObstacleSet& obstacles, PlannerMemory& memory,
                           bool may_search_all) {
  position_ = position;
  emergency_brake_ = emergency_brake;
  velocity_ = velocity;
  target_ = target;
  limits_ = limits;
  obstacles_ = &obstacles;
  evaluated_ = 0;

  // The previous choice, unless its sub-destination has been reached.
  incumbent_ = memory.sub_destination;
  if (incumbent_ && (*incumbent_ - position).norm() < params_.sub_destination_reached) {
    incumbent_.reset();
  }
  incumbent_direct_ = memory.had_plan && !memory.sub_destination;
  previous_heading_ = memory.heading;
  incumbent_free_ = false;

  Candidate best;
  bool full = false;
  const Trajectory2D direct_trajectory =
      Trajectory2D::plan(position, velocity, target, limits, emergency_brake);
  evaluate(Path::direct(direct_trajectory), incumbent_direct_, best);
  const CollisionCheck direct = best.collision;
  if (incumbent_) try_sub_destination(*incumbent_, true, best);

  if (direct.collides()) {
    if (!incumbent_free_) {
      // A decision to make: braking to rest where the robot is, then going on; beside the
      // obstacle in the way.
      const double speed = velocity.norm();
      if (speed > 0.0 && limits.acc_brake > 0.0) {
        try_sub_destination(position + velocity * (speed / (2.0 * limits.acc_brake)), false, best);
      }
      try_around(obstacles[direct.obstacle], grid_.index_at(direct.time), best);
    }
    // The ring, symmetric about the direction to the target, the directions nearest to it
    // first (their paths are the fastest, so that slower ones are skipped unchecked). All of it
    // when the previous choice no longer works (a fresh decision should be a good one), but at
    // most every full_search_interval ticks; a part otherwise (looking for something clearly
    // better).
    const int directions = std::max(1, params_.ring_directions);
    const int ring = directions * static_cast<int>(params_.ring_distances.size());
    const Vec2 to_target = target - position;
    const double base = to_target.squaredNorm() > 0.0 ? angle_of(to_target) : 0.0;
    const bool wanted = !incumbent_free_ && memory.full_search_wait <= 0;
    full = wanted && may_search_all;
    const int walk = full ? ring : std::clamp(params_.ring_per_tick, 0, ring);
    if (full) {
      memory.full_search_wait = params_.full_search_interval;
    } else if (!wanted) {
      --memory.full_search_wait;
    }
    for (int i = 0; i < walk; ++i) {
      const int index = (memory.ring_offset + i) % ring;
      const int rank = index % directions;
      const double side = rank % 2 == 0 ? 1.0 : -1.0;
      const double angle = base + side * (rank / 2 + 0.5) * (kTwoPi / directions);
      const double distance = params_.ring_distances[static_cast<std::size_t>(index / directions)];
      try_sub_destination(position + unit_vector(angle) * distance, false, best);
    }
    if (!full) memory.ring_offset = (memory.ring_offset + walk) % std::max(1, ring);
  }

  memory.had_plan = true;
  memory.sub_destination.reset();
  if (best.path.is_detour()) memory.sub_destination = best.path.sub_destination();
  memory.heading.reset();
  const Vec2 ahead = best.path.position(params_.heading_lookahead) - position;
  if (ahead.norm() >= params_.heading_min_displacement) memory.heading = angle_of(ahead);

  PathPlan plan;
  plan.path = best.path;
  plan.collision = best.collision;
  plan.direct = direct;
  plan.cost = best.cost;
  plan.candidates = evaluated_;
  plan.kept = best.incumbent;
  plan.searched_all = full;
  return plan;
}

Vec2 free_target(const Vec2& target, const ObstacleSet& obstacles, const CollisionGrid& grid,
                 double margin) {
  Vec2 p = target;
  const int last = grid.count - 1;
  // The reach of the obstacles is on their own grid.
  const CollisionGrid& own = obstacles.grid();
  const bool same_grid = own.count == grid.count && own.fine_count == grid.fine_count &&
                         own.fine_step == grid.fine_step && own.coarse_step == grid.coarse_step;
  for (int pass = 0; pass < kFreeTargetPasses; ++pass) {
    bool moved = false;
    for (int i = 0; i < obstacles.size(); ++i) {
      const Obstacle& o = obstacles[i];
      const int k = is_circle(o) ? last : 0;
      if ((same_grid && !may_be_within(obstacles, i, p, margin)) ||
          obstacle_distance(o, p, k, grid) >= margin) {
        continue;
      }
      p = push_out(o, p, k, grid, margin);
      moved = true;
    }
    if (!moved) break;
  }
  return p;
}

}  // namespace susano::ai
