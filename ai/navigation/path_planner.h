// Heuristic obstacle avoidance (the seed's choice over RRT, done as Thunderbots' TrajectoryPlanner
// and TIGERs' path finder do): when the straight bang-bang path collides, sub-destinations around
// the robot and around the obstacle are tried, and the fastest path whose first collision comes
// late wins, with a hysteresis that keeps the previous choice unless a new one is clearly better.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "ai/navigation/obstacles.h"
#include "ai/navigation/path.h"

namespace susano::ai {

/// How paths are searched and judged.
struct PathPlannerParams {
  /// [s] between the times at which a path is checked up to collision_fine_horizon, and after
  /// it up to collision_horizon. Robots are checked continuously between samples, areas at the
  /// samples: at 3 m/s a robot moves 0.15 m per fine step.
  double collision_fine_step = 0.05;
  double collision_fine_horizon = 1.0;  // [s]
  double collision_coarse_step = 0.1;
  /// [s] how far ahead a path is checked: a whole path across a Division A field (5 s would be
  /// the diagonal at full speed; what lies beyond is checked on later ticks). A collision
  /// anywhere on the path counts: a planner that ignored collisions beyond a horizon would
  /// prefer paths that dawdle until the collision falls behind it, and never arrive.
  double collision_horizon = 4.0;
  /// [m] distances of the ring of sub-destinations around the robot.
  std::array<double, 3> ring_distances = {0.4, 0.9, 1.8};
  /// Directions of the ring, evenly spread and symmetric about the direction to the target.
  int ring_directions = 12;
  /// Ring sub-destinations tried per tick while the previous choice is still free: the ring is
  /// walked a part per tick (deterministic), so that the search costs little per tick and the
  /// previous choice carries the result. A new decision (nothing before, or the previous
  /// choice collides) walks the whole ring ...
  int ring_per_tick = 6;
  /// ... but at most once in this many ticks, so that a robot with no free way (boxed in, or
  /// its target taken) does not pay the whole search every tick.
  int full_search_interval = 4;
  /// [s] times at which a detour turns from its sub-destination to the target (shorter than the
  /// way to the sub-destination; otherwise the robot turns on arrival there).
  std::array<double, 2> switch_times = {0.25, 0.6};
  /// [m] clearances added around the first obstacle of the straight path for the
  /// sub-destinations beside it (tangents of a robot, corners of an area).
  std::array<double, 2> around_clearances = {0.1, 0.3};
  /// [s] cost of a path that collides at all (anywhere within the horizon), so that a
  /// collision-free path wins unless it takes this much longer. The same for every late
  /// collision: waiting for a collision to come later buys nothing.
  double collision_penalty = 1.0;
  /// [s] a late collision of the previous choice costs only this: a meeting two seconds ahead
  /// often resolves itself (team mates re-plan every tick), and turning away for it at once,
  /// then back when it is gone, makes robots swing (Susano's choice, tuned in the lock-step
  /// tests). Once it becomes urgent, it counts in full.
  double kept_late_collision_penalty = 0.3;
  /// [s] a collision sooner than this is urgent (the path must change now: at a closing speed
  /// of 6 m/s that is 6 m, and a robot needs about 0.5 s to sidestep by a robot width) ...
  double urgent_collision_time = 1.0;
  /// [s] ... and costs this much more ...
  double urgent_collision_penalty = 3.0;
  /// [s per s] ... plus this per second it comes sooner, so that among urgent collisions the
  /// latest wins.
  double early_collision_penalty = 5.0;
  /// [s] the previous choice is kept unless a new one is faster by this (about seven ticks).
  double hysteresis_time = 0.1;
  /// [s per rad] a path that heads elsewhere than the previous tick's (its direction to where it
  /// is heading_lookahead later) costs this per radian of the turn, so that paths of about the
  /// same cost do not make the robot swing back and forth; an urgent collision (3 s and more)
  /// outweighs any turn (at most 0.6 s).
  double heading_change_cost = 0.2;
  double heading_lookahead = 0.3;  // [s]
  /// [m] below this displacement over the lookahead a path has no heading that counts.
  double heading_min_displacement = 0.05;
  /// [m] a new choice must also be clear of every obstacle by this much more than the previous
  /// one, so that a path on the edge of a collision does not switch on noise.
  double hysteresis_margin = 0.02;
  /// [m] a sub-destination closer to the robot than this has been reached: it is dropped.
  double sub_destination_reached = 0.15;
  CollisionCheckParams collision;
};

/// What the planner remembers of one robot between ticks.
struct PlannerMemory {
  std::optional<Vec2> sub_destination;  // [m] of the chosen detour, if any
  bool had_plan = false;                // false before the first plan
  std::optional<double> heading;        // [rad] of the last plan (see heading_change_cost)
  int ring_offset = 0;                  // where the ring walk continues
  int full_search_wait = 0;             // ticks until the whole ring may be searched again
};

/// The chosen path and how it was judged.
struct PathPlan {
  Path path;
  CollisionCheck collision;   // its first collision (none when free within the horizon)
  CollisionCheck direct;      // the straight path's first collision (why it detours)
  double cost = 0.0;          // [s] duration plus penalties (minus the hysteresis bonus)
  int candidates = 0;         // paths checked for collisions (others were skipped as too slow)
  bool kept = false;          // the previous choice (direct or its sub-destination) won again
  bool searched_all = false;  // the whole ring was walked
};

class PathPlanner {
 public:
  /// Samples per path at most (the defaults use 51).
  static constexpr int kMaxSamples = 128;

  explicit PathPlanner(const PathPlannerParams& params = {});

  /// The path for a robot at `position` [m] moving at `velocity` [m/s] to rest at `target` [m]
  /// under `limits` (braking up to `emergency_brake` [m/s^2] rather than overshooting, see
  /// Trajectory1D::plan) among `obstacles` (built on grid(): obstacles.grid() must equal it),
  /// with `memory` from the last tick (updated).
  /// Without `may_search_all`, the ring is walked a part only even when a fresh decision would
  /// walk all of it (a budget for the tick: see NavigationParams); the memory then asks for the
  /// whole walk again on the next plan.
  PathPlan plan(const Vec2& position, const Vec2& velocity, const Vec2& target,
                const BangBangLimits& limits, double emergency_brake, const ObstacleSet& obstacles,
                PlannerMemory& memory, bool may_search_all = true);

  /// The grid the obstacles must be built on.
  const CollisionGrid& grid() const { return grid_; }
  const PathPlannerParams& params() const { return params_; }
  /// The last plan's path at the grid's times.
  std::span<const Vec2> samples() const {
    return {samples_[best_].data(), static_cast<std::size_t>(grid_.count)};
  }
  /// The index from which on samples() are all the same (the path rests; Path::sample).
  int samples_rest_from() const { return rests_from_[static_cast<std::size_t>(best_)]; }

 private:
  struct Candidate;
  void try_sub_destination(const Vec2& sub_destination, bool incumbent, Candidate& best);
  void evaluate(const Path& path, bool incumbent, Candidate& best);
  /// The cost of `path` without collisions: duration, hysteresis bonus, turn.
  double base_cost(const Path& path, bool incumbent) const;
  void try_around(const Obstacle& o, int k, Candidate& best);

  PathPlannerParams params_;
  CollisionGrid grid_;
  // Two sample buffers: the best so far and the one being evaluated.
  std::array<std::array<Vec2, kMaxSamples>, 2> samples_{};
  std::array<int, 2> rests_from_{};  // where each buffer's samples rest
  int best_ = 0;
  std::array<double, kMaxSamples> times_{};    // the grid's times
  std::array<double, kMaxSamples> scratch_{};  // for Path::sample
  // This plan's inputs.
  Vec2 position_ = Vec2::Zero();
  Vec2 velocity_ = Vec2::Zero();
  Vec2 target_ = Vec2::Zero();
  BangBangLimits limits_;
  double emergency_brake_ = 0.0;
  const ObstacleSet* obstacles_ = nullptr;
  std::optional<Vec2> incumbent_;
  std::optional<double> previous_heading_;
  bool incumbent_free_ = false;  // the previous choice is still collision-free
  bool incumbent_direct_ = false;
  int evaluated_ = 0;
};

/// `target` [m] moved out of the obstacles that forbid it at rest: the rules' areas (all
/// obstacles that are not robots or the ball), and robots or the ball still there at the
/// horizon. A few passes, so that a push out of one area into another is undone; the result
/// may still be forbidden where areas leave no room.
Vec2 free_target(const Vec2& target, const ObstacleSet& obstacles, const CollisionGrid& grid,
                 double margin);

}  // namespace susano::ai
