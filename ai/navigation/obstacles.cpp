// Signed distances of each obstacle shape at grid times, and the sampled collision check with a
// bounding-box pre-test (obstacles whose reach does not meet the path's box are skipped).
#include "ai/navigation/obstacles.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Squared distance [m^2] from the origin to the segment from `p` to `q`.
double origin_segment_distance2(const Vec2& p, const Vec2& q) {
  const Vec2 d = q - p;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp(-p.dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p + t * d).squaredNorm();
}

bool overlap(const AxisRectangle& a, const AxisRectangle& b) {
  return a.min.x() <= b.max.x() && b.min.x() <= a.max.x() && a.min.y() <= b.max.y() &&
         b.min.y() <= a.max.y();
}

/// False when no point of `box` can be within `margin` of the obstacle's forbidden region.
bool may_touch(const Obstacle& o, const AxisRectangle& box, double margin) {
  switch (o.shape) {
    case ObstacleShape::kOutsideRectangle: {
      // The path's box within the allowed rectangle (shrunk by the margin) never touches.
      const AxisRectangle allowed = AxisRectangle{o.a, o.b}.grown(-(o.radius + margin));
      return !(allowed.contains(box.min) && allowed.contains(box.max));
    }
    case ObstacleShape::kHalfPlane: {
      // The box corner furthest along the normal.
      const Vec2 far(o.a.x() >= 0.0 ? box.max.x() : box.min.x(),
                     o.a.y() >= 0.0 ? box.max.y() : box.min.y());
      return far.dot(o.a) > o.b.x() - o.radius - margin;
    }
    default:
      return overlap(o.reach.grown(margin), box);
  }
}

}  // namespace

int CollisionGrid::index_at(double t) const {
  if (!(t > 0.0)) return 0;
  const double fine_end = (fine_count - 1) * fine_step;
  const double k = t <= fine_end ? t / fine_step : (fine_count - 1) + (t - fine_end) / coarse_step;
  return std::clamp(static_cast<int>(std::lround(std::min(k, 1e9))), 0, count - 1);
}

Obstacle make_moving_circle(ObstacleSource source, std::uint32_t id, const Vec2& position,
                            const Vec2& velocity, double radius, double motion_horizon,
                            double radius_growth, const CollisionGrid& grid,
                            double growth_horizon) {
  Obstacle o;
  o.shape = ObstacleShape::kMovingCircle;
  o.source = source;
  o.id = id;
  o.a = position;
  o.b = velocity;
  o.radius = radius;
  o.radius_growth = std::max(0.0, radius_growth);
  o.motion_horizon = std::clamp(motion_horizon, 0.0, grid.horizon());
  const Vec2 end = position + velocity * o.motion_horizon;
  o.growth_horizon = std::clamp(growth_horizon, 0.0, grid.horizon());
  const double r = radius + o.radius_growth * o.growth_horizon;
  o.reach = AxisRectangle{position.cwiseMin(end), position.cwiseMax(end)}.grown(r);
  return o;
}

Obstacle make_sampled_circle(ObstacleSource source, std::uint32_t id, std::span<const Vec2> samples,
                             double radius) {
  Obstacle o;
  o.shape = ObstacleShape::kSampledCircle;
  o.source = source;
  o.id = id;
  o.radius = radius;
  o.samples = samples.data();
  o.sample_count = static_cast<int>(samples.size());
  if (!samples.empty()) o.a = samples.front();
  // Where it can matter is kept per stretch of the grid by the set.
  o.reach = AxisRectangle{o.a, o.a}.grown(radius);
  return o;
}

Obstacle make_rectangle(ObstacleSource source, const AxisRectangle& rectangle, double margin) {
  Obstacle o;
  o.shape = ObstacleShape::kRectangle;
  o.source = source;
  o.a = rectangle.min;
  o.b = rectangle.max;
  o.radius = margin;
  o.reach = rectangle.grown(margin);
  return o;
}

Obstacle make_outside_rectangle(ObstacleSource source, const AxisRectangle& rectangle,
                                double margin) {
  Obstacle o;
  o.shape = ObstacleShape::kOutsideRectangle;
  o.source = source;
  o.a = rectangle.min;
  o.b = rectangle.max;
  o.radius = margin;
  o.reach = rectangle;
  return o;
}

Obstacle make_stadium(ObstacleSource source, const Segment& segment, double radius) {
  Obstacle o;
  o.shape = ObstacleShape::kStadium;
  o.source = source;
  o.a = segment.a;
  o.b = segment.b;
  o.radius = radius;
  o.reach =
      AxisRectangle{segment.a.cwiseMin(segment.b), segment.a.cwiseMax(segment.b)}.grown(radius);
  return o;
}

Obstacle make_half_plane(ObstacleSource source, const Vec2& normal, double offset, double margin) {
  Obstacle o;
  o.shape = ObstacleShape::kHalfPlane;
  o.source = source;
  const double n = normal.norm();
  o.a = n > 0.0 ? Vec2(normal / n) : Vec2(1.0, 0.0);
  o.b = Vec2(n > 0.0 ? offset / n : offset, 0.0);
  o.radius = margin;
  return o;
}

double obstacle_distance(const Obstacle& o, const Vec2& p, int k, const CollisionGrid& grid) {
  switch (o.shape) {
    case ObstacleShape::kMovingCircle:
    case ObstacleShape::kSampledCircle:
      return (p - circle_centre(o, k, grid)).norm() - circle_radius(o, k, grid);
    case ObstacleShape::kRectangle:
      return AxisRectangle{o.a, o.b}.signed_distance(p) - o.radius;
    case ObstacleShape::kOutsideRectangle:
      return -AxisRectangle{o.a, o.b}.signed_distance(p) - o.radius;
    case ObstacleShape::kStadium:
      return point_segment_distance(p, Segment{o.a, o.b}) - o.radius;
    case ObstacleShape::kHalfPlane:
      return o.b.x() - o.radius - p.dot(o.a);
  }
  return kInfinity;
}

Vec2 push_out(const Obstacle& o, const Vec2& p, int k, const CollisionGrid& grid, double margin) {
  const double d = obstacle_distance(o, p, k, grid);
  if (d >= margin) return p;
  const double need = margin - d;  // how far to move away from the region
  switch (o.shape) {
    case ObstacleShape::kMovingCircle:
    case ObstacleShape::kSampledCircle: {
      const Vec2 c = circle_centre(o, k, grid);
      const Vec2 away = p - c;
      const double n = away.norm();
      const Vec2 dir = n > 0.0 ? Vec2(away / n) : Vec2(1.0, 0.0);
      return c + dir * (circle_radius(o, k, grid) + margin);
    }
    case ObstacleShape::kRectangle: {
      const AxisRectangle r{o.a, o.b};
      const double out = o.radius + margin;
      if (r.contains(p)) {
        // Out through the nearest side.
        const double left = p.x() - r.min.x(), right = r.max.x() - p.x();
        const double down = p.y() - r.min.y(), up = r.max.y() - p.y();
        const double best = std::min({left, right, down, up});
        if (best == left) return {r.min.x() - out, p.y()};
        if (best == right) return {r.max.x() + out, p.y()};
        if (best == down) return {p.x(), r.min.y() - out};
        return {p.x(), r.max.y() + out};
      }
      // Outside but too close: away from the nearest point of the rectangle.
      const Vec2 nearest = p.cwiseMax(r.min).cwiseMin(r.max);
      const Vec2 away = p - nearest;
      return nearest + away.normalized() * out;
    }
    case ObstacleShape::kOutsideRectangle: {
      const AxisRectangle allowed = AxisRectangle{o.a, o.b}.grown(-(o.radius + margin));
      if (allowed.min.x() > allowed.max.x() || allowed.min.y() > allowed.max.y()) {
        return 0.5 * (o.a + o.b);
      }
      return p.cwiseMax(allowed.min).cwiseMin(allowed.max);
    }
    case ObstacleShape::kStadium: {
      const Segment s{o.a, o.b};
      const Vec2 c = s.closest_point(p);
      const Vec2 away = p - c;
      const double n = away.norm();
      const Vec2 dir = n > 0.0 ? Vec2(away / n) : perpendicular(s.direction()).normalized();
      const Vec2 fallback = dir.allFinite() && dir.squaredNorm() > 0.0 ? dir : Vec2(0.0, 1.0);
      return c + fallback * (o.radius + margin);
    }
    case ObstacleShape::kHalfPlane:
      return p - o.a * need;
  }
  return p;
}

int ObstacleSet::chunks() const {
  return std::min(kMaxChunks, (grid_.count + kChunkSamples - 1) / kChunkSamples);
}

int chunk_boxes(std::span<const Vec2> samples, std::span<AxisRectangle> out, int rests_from) {
  constexpr int kChunk = ObstacleSet::kChunkSamples;
  const int count = static_cast<int>(samples.size());
  const int chunks = std::min(static_cast<int>(out.size()), (count + kChunk - 1) / kChunk);
  for (int c = 0; c < chunks; ++c) {
    const int first = std::max(0, c * kChunk - 1);
    const int last = std::min(count - 1, (c + 1) * kChunk - 1);
    AxisRectangle box{samples[static_cast<std::size_t>(first)],
                      samples[static_cast<std::size_t>(first)]};
    // The samples after the first resting one add nothing to the box: they equal it.
    const int scanned = std::min(last, std::max(rests_from, first));
    for (int k = first + 1; k <= scanned; ++k) {
      box.min = box.min.cwiseMin(samples[static_cast<std::size_t>(k)]);
      box.max = box.max.cwiseMax(samples[static_cast<std::size_t>(k)]);
    }
    out[static_cast<std::size_t>(c)] = box;
  }
  return chunks;
}

void ObstacleSet::add(const Obstacle& o) {
  if (size_ == items_.size()) {
    ++dropped_;
    return;
  }
  items_[size_] = o;
  auto& reach = reach_[size_];
  const int n = chunks();
  if (!is_circle(o)) {
    std::fill_n(reach.begin(), n, o.reach);
    finish_add();
    return;
  }
  // A stretch starts at the sample that ended the one before: its centre is known by then.
  Vec2 previous_end = circle_centre_at(o, 0, time(0));
  for (int c = 0; c < n; ++c) {
    // The centres over the stretch and the sample before it (segments reach back to it).
    const int first = std::max(0, c * kChunkSamples - 1);
    const int last = std::min(grid_.count - 1, (c + 1) * kChunkSamples - 1);
    const Vec2 start = previous_end;  // circle_centre(o, first, grid_)
    AxisRectangle box{start, start};
    if (o.shape == ObstacleShape::kMovingCircle) {
      // The centre moves along a line, each coordinate monotonically in time (and so in
      // rounded arithmetic): its extremes are the stretch's ends.
      const Vec2 p = circle_centre_at(o, last, time(last));
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
      previous_end = p;
    } else {
      for (int k = first + 1; k <= last; ++k) {
        const Vec2 p = circle_centre(o, k, grid_);
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
      }
      previous_end = circle_centre(o, last, grid_);
    }
    reach[static_cast<std::size_t>(c)] = box.grown(circle_radius_at(o, time(last)));
  }
  finish_add();
}

int ObstacleSet::find_static_from(const Obstacle& o) {
  switch (o.shape) {
    case ObstacleShape::kMovingCircle: {
      // The centre stands from the motion horizon on, the clearance from the growth horizon.
      const double still = std::max(o.motion_horizon, o.growth_horizon);
      // Robots and the ball share a few horizons: the last answer is usually the one.
      if (still == last_still_time_) return last_still_index_;
      int k = 0;
      while (k < grid_.count && time(k) < still) ++k;
      last_still_time_ = still;
      last_still_index_ = k;
      return k;
    }
    case ObstacleShape::kSampledCircle:
      return std::max(0, std::min(o.sample_count - 1, o.samples_rest_from));
    default:
      return 0;
  }
}

void ObstacleSet::finish_add() {
  static_from_[size_] = find_static_from(items_[size_]);
  const auto& reach = reach_[size_];
  AxisRectangle total = reach[0];
  // Only circles' stretches differ.
  if (is_circle(items_[size_])) {
    const int n = chunks();
    for (int c = 1; c < n; ++c) {
      total.min = total.min.cwiseMin(reach[static_cast<std::size_t>(c)].min);
      total.max = total.max.cwiseMax(reach[static_cast<std::size_t>(c)].max);
    }
  }
  total_reach_[size_] = total;
  ++size_;
}

void ObstacleSet::add(const Obstacle& o, std::span<const AxisRectangle> sample_boxes) {
  const int n = chunks();
  if (o.shape != ObstacleShape::kSampledCircle || static_cast<int>(sample_boxes.size()) < n) {
    add(o);
    return;
  }
  if (size_ == items_.size()) {
    ++dropped_;
    return;
  }
  items_[size_] = o;
  for (int c = 0; c < n; ++c) {
    reach_[size_][static_cast<std::size_t>(c)] =
        sample_boxes[static_cast<std::size_t>(c)].grown(o.radius);
  }
  finish_add();
}

void ObstacleSet::add_from(const ObstacleSet& other, int i) {
  if (size_ == items_.size()) {
    ++dropped_;
    return;
  }
  items_[size_] = other.items_[static_cast<std::size_t>(i)];
  // The grid's stretches only (the same grid).
  std::copy_n(other.reach_[static_cast<std::size_t>(i)].begin(), chunks(), reach_[size_].begin());
  total_reach_[size_] = other.total_reach_[static_cast<std::size_t>(i)];
  static_from_[size_] = other.static_from_[static_cast<std::size_t>(i)];
  ++size_;
}

void ObstacleSet::keep_next() {
  if (size_ == items_.size()) {
    ++dropped_;
    return;
  }
  ++size_;
}

CollisionCheck first_collision(std::span<const Vec2> path, const ObstacleSet& obstacles,
                               const CollisionCheckParams& params, int rests_from) {
  CollisionCheck result;
  const CollisionGrid& grid = obstacles.grid();
  const int count = std::min(static_cast<int>(path.size()), grid.count);
  if (count <= 0) return result;
  constexpr int kChunk = ObstacleSet::kChunkSamples;
  // The path's box per stretch (with the sample before it), grown by the extra margin so that
  // it can be compared with the obstacles' reach as it is.
  std::array<AxisRectangle, ObstacleSet::kMaxChunks> boxes;
  const int chunks =
      std::min(obstacles.chunks(),
               chunk_boxes(path.first(static_cast<std::size_t>(count)), boxes, rests_from));
  const double m = params.extra_margin;
  for (int c = 0; c < chunks; ++c) boxes[static_cast<std::size_t>(c)] = boxes[c].grown(m);
  // The whole path's box: an obstacle whose reach misses it meets no stretch (a speed-up only).
  AxisRectangle path_box = boxes[0];
  for (int c = 1; c < chunks; ++c) {
    path_box.min = path_box.min.cwiseMin(boxes[static_cast<std::size_t>(c)].min);
    path_box.max = path_box.max.cwiseMax(boxes[static_cast<std::size_t>(c)].max);
  }
  // Only samples before the best collision so far can improve it.
  int limit = count;
  for (int i = 0; i < obstacles.size() && limit > 0; ++i) {
    const Obstacle& o = obstacles[i];
    const bool outside_shape =
        o.shape == ObstacleShape::kOutsideRectangle || o.shape == ObstacleShape::kHalfPlane;
    if (!outside_shape && !overlap(obstacles.total_reach(i), path_box)) continue;
    // Far from the start (outside its first stretch's reach), the path does not start inside.
    const bool near_start =
        o.shape == ObstacleShape::kOutsideRectangle || o.shape == ObstacleShape::kHalfPlane ||
        overlap(obstacles.chunk_reach(i, 0), AxisRectangle{path[0], path[0]}.grown(m));
    const double d0 = near_start ? obstacle_distance(o, path[0], 0, grid) - m : kInfinity;
    const bool escaping = d0 < 0.0;
    const double escape_deadline =
        escaping ? params.min_escape_time +
                       (params.escape_speed > 0.0 ? -d0 / params.escape_speed : kInfinity)
                 : 0.0;
    const bool circle = is_circle(o);
    // Samples after the obstacle's relevance do not count.
    int own_limit =
        std::isfinite(o.relevance) ? std::min(limit, grid.index_at(o.relevance) + 1) : limit;
    // From where both the path and the obstacle stand still, every sample gives the same answer
    // (for a circle, from the sample after, whose segment back is the first of zero length): the
    // first of them tells for all. Not while escaping, whose deadline depends on the time.
    if (!escaping) {
      const int still = std::max(std::max(rests_from, 0), obstacles.static_from(i));
      if (still < kRestUnknown - 2) own_limit = std::min(own_limit, still + (circle ? 2 : 1));
    }
    for (int c = 0; c < chunks && c * kChunk < own_limit; ++c) {
      const AxisRectangle& box = boxes[static_cast<std::size_t>(c)];
      const bool near =
          o.shape == ObstacleShape::kOutsideRectangle || o.shape == ObstacleShape::kHalfPlane
              ? may_touch(o, box, 0.0)
              : overlap(obstacles.chunk_reach(i, c), box);
      if (!near) continue;
      const int first = std::max(c * kChunk, escaping ? 1 : 0);
      const int last = std::min(own_limit, (c + 1) * kChunk);
      Vec2 previous = circle && first > 0
                          ? Vec2(path[first - 1] - circle_centre(o, first - 1, grid))
                          : Vec2::Zero();
      for (int k = first; k < last; ++k) {
        bool hit;
        if (circle && !escaping) {
          // Squared distances: no square root unless the path comes close.
          const Vec2 relative = path[k] - circle_centre(o, k, grid);
          const double r = circle_radius(o, k, grid) + m;
          const double closest2 =
              k == 0 ? relative.squaredNorm() : origin_segment_distance2(previous, relative);
          hit = r > 0.0 && closest2 < r * r;
          previous = relative;
        } else {
          double d;
          if (circle) {
            const Vec2 relative = path[k] - circle_centre(o, k, grid);
            d = std::sqrt(origin_segment_distance2(previous, relative)) -
                circle_radius(o, k, grid) - m;
            previous = relative;
          } else {
            d = obstacle_distance(o, path[k], k, grid) - m;
          }
          hit = escaping ? (d < d0 - params.escape_tolerance ||
                            (grid.time(k) >= escape_deadline && d < 0.0))
                         : d < 0.0;
        }
        if (hit) {
          result.time = grid.time(k);
          result.obstacle = i;
          limit = k;
          own_limit = k;
          break;
        }
      }
    }
  }
  return result;
}

}  // namespace susano::ai
