// Time-aware obstacles for path checking: robots with their predicted motion (or a team mate's
// planned path), the ball, and the rules' forbidden areas, each with a signed distance at the
// times of a fixed grid. Fixed capacity, no allocation.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include "ai/navigation/navigation_geometry.h"

namespace susano::ai {

/// The times at which a path is checked: every fine_step from 0 for fine_count samples, then
/// every coarse_step (near collisions need precision, far ones only need to be seen).
struct CollisionGrid {
  double fine_step = 0.05;   // [s]
  int fine_count = 1;        // samples at fine_step, the start included
  double coarse_step = 0.1;  // [s] after the fine samples
  int count = 1;             // samples in all

  /// Time [s] of sample k.
  double time(int k) const {
    return k < fine_count ? k * fine_step
                          : (fine_count - 1) * fine_step + (k - fine_count + 1) * coarse_step;
  }
  /// The last sampled time [s].
  double horizon() const { return time(count - 1); }
  /// The sample nearest to `t` [s], within the grid.
  int index_at(double t) const;
};

/// The form of an obstacle: where a robot's centre must not be.
enum class ObstacleShape : std::uint8_t {
  kMovingCircle,      // centre a + b * min(t, motion_horizon), radius + radius_growth * min(t, growth_horizon)
  kSampledCircle,     // centre samples[k] at grid time k (the last one after), radius
  kRectangle,         // the axis rectangle from a to b, grown by radius
  kOutsideRectangle,  // everything outside the axis rectangle from a to b shrunk by radius
  kStadium,           // within radius of the segment from a to b
  kHalfPlane,         // where dot(p, a) > b.x() - radius; a is a unit normal
};

/// What an obstacle stands for (diagnostics, annotations, tests).
enum class ObstacleSource : std::uint8_t {
  kOurRobot,
  kTheirRobot,
  kBall,      // the ball itself (do not touch it)
  kBallZone,  // a distance to keep from the ball (STOP, free kicks)
  kOwnDefenseArea,
  kOpponentDefenseArea,
  kFieldBoundary,
  kKeepOffSegment,  // e.g. the ball placement corridor
  kHalfPlane,       // e.g. our own half at a kickoff
};

/// One obstacle. Build it with the make_* functions below.
struct Obstacle {
  ObstacleShape shape = ObstacleShape::kMovingCircle;
  ObstacleSource source = ObstacleSource::kTheirRobot;
  std::uint32_t id = 0;           // robot id for robot obstacles
  Vec2 a = Vec2::Zero();          // see ObstacleShape [m]
  Vec2 b = Vec2::Zero();          // see ObstacleShape [m] or [m/s]
  double radius = 0.0;            // [m] clearance the robot centre keeps
  double radius_growth = 0.0;     // [m/s] kMovingCircle: uncertainty added per second ahead
  double motion_horizon = 0.0;    // [s] kMovingCircle: the velocity is followed this long
  double growth_horizon = 0.0;    // [s] kMovingCircle: the uncertainty grows this long
  const Vec2* samples = nullptr;  // kSampledCircle: one centre per grid time
  int sample_count = 0;
  /// kSampledCircle: the samples from this index on are all the same (Path::sample's rest; the
  /// last sample's index at most counts).
  int samples_rest_from = std::numeric_limits<int>::max();
  /// [s] collisions later than this do not count (infinity: all count), e.g. for a team mate
  /// that plans after this robot and will keep out of its way itself.
  double relevance = std::numeric_limits<double>::infinity();
  AxisRectangle reach;  // [m] where a shape can matter (circles: per stretch, see ObstacleSet)
};

/// A robot (or ball) at `position` [m] moving at `velocity` [m/s] for `motion_horizon` [s], then
/// standing, kept `radius` [m] away (plus radius_growth [m/s] per second ahead, for at most
/// `growth_horizon` [s]), over `grid`.
Obstacle make_moving_circle(ObstacleSource source, std::uint32_t id, const Vec2& position,
                            const Vec2& velocity, double radius, double motion_horizon,
                            double radius_growth, const CollisionGrid& grid,
                            double growth_horizon = std::numeric_limits<double>::infinity());
/// A circle that follows `samples` (one centre per grid time, e.g. a planned path); `samples`
/// must outlive the obstacle.
Obstacle make_sampled_circle(ObstacleSource source, std::uint32_t id, std::span<const Vec2> samples,
                             double radius);
/// The rectangle grown by `margin` [m] is forbidden.
Obstacle make_rectangle(ObstacleSource source, const AxisRectangle& rectangle, double margin);
/// Everything outside the rectangle shrunk by `margin` [m] is forbidden.
Obstacle make_outside_rectangle(ObstacleSource source, const AxisRectangle& rectangle,
                                double margin);
/// Everything within `radius` [m] of the segment is forbidden.
Obstacle make_stadium(ObstacleSource source, const Segment& segment, double radius);
/// Where dot(p, normal) > offset - margin is forbidden (`normal` is normalised).
Obstacle make_half_plane(ObstacleSource source, const Vec2& normal, double offset, double margin);

/// Signed distance [m] from `p` to the forbidden region of `o` at grid time `k`: negative
/// inside.
double obstacle_distance(const Obstacle& o, const Vec2& p, int k, const CollisionGrid& grid);
/// The nearest point to `p` at which `o` at grid time `k` is at least `margin` [m] away (`p`
/// itself when it already is). For a shape that `p` is not near, `p`.
Vec2 push_out(const Obstacle& o, const Vec2& p, int k, const CollisionGrid& grid, double margin);
// Inline: the path checks call these for every sample.
/// True for robots and the ball: the obstacles that move or may move.
inline bool is_circle(const Obstacle& o) {
  return o.shape == ObstacleShape::kMovingCircle || o.shape == ObstacleShape::kSampledCircle;
}
/// A circle obstacle's centre [m] at grid time `k`, which is `t` [s] (`o.a` for other shapes).
inline Vec2 circle_centre_at(const Obstacle& o, int k, double t) {
  switch (o.shape) {
    case ObstacleShape::kSampledCircle:
      if (o.sample_count <= 0) return o.a;
      return o.samples[std::clamp(k, 0, o.sample_count - 1)];
    case ObstacleShape::kMovingCircle:
      return o.a + o.b * std::min(t, o.motion_horizon);
    default:
      return o.a;
  }
}
/// A circle obstacle's clearance [m] at `t` [s] (with its growth; `o.radius` for others).
inline double circle_radius_at(const Obstacle& o, double t) {
  return o.shape == ObstacleShape::kMovingCircle
             ? o.radius + o.radius_growth * std::min(t, o.growth_horizon)
             : o.radius;
}
/// A circle obstacle's centre [m] at grid time `k` (`o.a` for other shapes).
inline Vec2 circle_centre(const Obstacle& o, int k, const CollisionGrid& grid) {
  return o.shape == ObstacleShape::kMovingCircle ? circle_centre_at(o, k, grid.time(k))
                                                 : circle_centre_at(o, k, 0.0);
}
/// A circle obstacle's clearance [m] at grid time `k` (with its growth; `o.radius` for others).
inline double circle_radius(const Obstacle& o, int k, const CollisionGrid& grid) {
  return o.shape == ObstacleShape::kMovingCircle ? circle_radius_at(o, grid.time(k)) : o.radius;
}

/// How a path is judged against obstacles.
struct CollisionCheckParams {
  /// Added to every obstacle's clearance [m]: a hysteresis margin for candidates that would
  /// replace the previous choice.
  double extra_margin = 0.0;
  /// A robot that starts inside an obstacle may stay inside while it does not go deeper, for
  /// this long at least [s] (Susano's choice: a robot at rest moves about 0.1 m in 0.3 s) ...
  double min_escape_time = 0.3;
  /// ... plus the time to cover its depth at this speed [m/s] (deep inside takes longer).
  double escape_speed = 1.0;
  /// Going deeper by less than this [m] does not count (vision noise).
  double escape_tolerance = 0.005;
};

/// The first collision of a sampled path.
struct CollisionCheck {
  double time = std::numeric_limits<double>::infinity();  // [s] of the first collision
  int obstacle = -1;                                      // its index in the set, -1 for none

  bool collides() const { return obstacle >= 0; }
};

/// A fixed-capacity set of obstacles on one grid. For each obstacle it keeps where it can
/// matter in each stretch of kChunkSamples grid times, so that a path check can skip the pairs
/// of stretch and obstacle that are far apart.
class ObstacleSet {
 public:
  static constexpr int kCapacity = 64;
  static constexpr int kChunkSamples = 8;
  static constexpr int kMaxChunks = 16;  // up to 128 grid samples

  explicit ObstacleSet(const CollisionGrid& grid = {}) { set_grid(grid); }

  /// The grid the obstacles are built on (and paths must be sampled on); clears the set.
  void set_grid(const CollisionGrid& grid) {
    grid_ = grid;
    for (int k = 0; k < kMaxChunks * kChunkSamples; ++k) {
      times_[static_cast<std::size_t>(k)] = grid.time(k);
    }
    last_still_time_ = -1.0;
    clear();
  }
  const CollisionGrid& grid() const { return grid_; }
  /// grid().time(k) for 0 <= k < kMaxChunks * kChunkSamples, looked up (every moving circle
  /// added asks for two a stretch).
  double time(int k) const { return times_[static_cast<std::size_t>(k)]; }
  void clear() {
    size_ = 0;
    dropped_ = 0;
  }
  /// Adds `o` (built on grid()); when the set is full it is dropped and counted.
  void add(const Obstacle& o);
  /// Adds a kSampledCircle whose samples' boxes per stretch (chunk_boxes(), without the radius)
  /// are known already: the same as add(o), without going over the samples again.
  void add(const Obstacle& o, std::span<const AxisRectangle> sample_boxes);
  /// Adds obstacle `i` of `other` (built on the same grid) with its reach, as add() made it.
  void add_from(const ObstacleSet& other, int i);
  /// Counts in again the obstacle stored just past the end, as it was left there by an earlier
  /// fill of the set since the last set_grid() (the caller knows it is the one it would add):
  /// add() without copying it. When the set is full it is dropped and counted.
  void keep_next();
  std::span<const Obstacle> obstacles() const { return {items_.data(), size_}; }
  const Obstacle& operator[](int i) const { return items_[static_cast<std::size_t>(i)]; }
  int size() const { return static_cast<int>(size_); }
  /// Obstacles that did not fit since the last clear().
  int dropped() const { return dropped_; }
  /// Where obstacle `i` can matter during stretch `chunk` (its samples and the one before).
  const AxisRectangle& chunk_reach(int i, int chunk) const {
    return reach_[static_cast<std::size_t>(i)][static_cast<std::size_t>(chunk)];
  }
  /// Where obstacle `i` can matter at all: the union of its stretches' reach.
  const AxisRectangle& total_reach(int i) const {
    return total_reach_[static_cast<std::size_t>(i)];
  }
  /// The grid index from which on obstacle `i` no longer changes (centre and clearance).
  int static_from(int i) const { return static_from_[static_cast<std::size_t>(i)]; }
  /// The number of stretches of the grid.
  int chunks() const;

 private:
  CollisionGrid grid_;
  std::array<double, kMaxChunks * kChunkSamples> times_{};  // [s] of the grid's samples
  std::array<Obstacle, kCapacity> items_{};
  std::array<std::array<AxisRectangle, kMaxChunks>, kCapacity> reach_{};
  std::array<AxisRectangle, kCapacity> total_reach_{};
  std::array<int, kCapacity> static_from_{};
  void finish_add();  // total_reach_ and static_from_ of the obstacle just added, then counts it
  int find_static_from(const Obstacle& o);
  // find_static_from's last moving circle: the time [s] it stands still from, and its index.
  double last_still_time_ = -1.0;
  int last_still_index_ = 0;
  std::size_t size_ = 0;
  int dropped_ = 0;
};

/// Where a sampled path is known to rest: the samples from this index on are all the same.
inline constexpr int kRestUnknown = std::numeric_limits<int>::max();

/// The boxes around `samples` (one per grid time) for each stretch of kChunkSamples samples and
/// the sample before it, into `out` (at least ObstacleSet::kMaxChunks long); returns how many.
/// The samples from `rests_from` on are all the same, which saves going over them.
int chunk_boxes(std::span<const Vec2> samples, std::span<AxisRectangle> out,
                int rests_from = kRestUnknown);

/// The first time a path, sampled at the grid's times (`path[k]` at t_k of obstacles.grid(); as
/// many samples as the grid), comes closer than clearance + extra_margin to an obstacle,
/// checking circles continuously between samples (relative motion taken as straight) and shapes
/// at the samples. An obstacle that contains the start may be left: it counts only when the path
/// goes deeper than at the start, or is still inside after the escape time.
/// `rests_from`: as chunk_boxes.
CollisionCheck first_collision(std::span<const Vec2> path, const ObstacleSet& obstacles,
                               const CollisionCheckParams& params, int rests_from = kRestUnknown);

}  // namespace susano::ai
