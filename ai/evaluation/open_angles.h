// The parts of a target segment (a goal mouth, a line to clear to) that can be seen from a point
// past round obstacles: the open angular intervals a shot or a clearance can take.
#pragma once

#include <array>
#include <span>

#include "common/geometry.h"

namespace susano::ai {

/// Most obstacles one evaluation considers (both teams of Division A fit).
inline constexpr int kMaxOpenAngleObstacles = 32;

/// A range of directions, as angles [rad] relative to OpenAngles::reference (counter-clockwise
/// positive), with the points where its edges meet the target.
struct AngleInterval {
  double from = 0.0;               // [rad] clockwise edge
  double to = 0.0;                 // [rad] counter-clockwise edge, >= from
  Vec2 from_point = Vec2::Zero();  // [m] on the target
  Vec2 to_point = Vec2::Zero();    // [m] on the target

  double width() const { return to - from; }           // [rad]
  double middle() const { return 0.5 * (from + to); }  // [rad]
};

/// What is open of a target.
struct OpenAngles {
  double reference = 0.0;  // [rad] absolute direction from the point to the target's middle
  AngleInterval visible;   // the whole target, as if nothing blocked it
  std::array<AngleInterval, kMaxOpenAngleObstacles + 1> intervals{};  // open, counter-clockwise
  int count = 0;  // valid entries of `intervals`

  /// [rad] Sum of the open widths.
  double total_open() const;
  /// The widest open interval (the first of equal ones), nullptr when nothing is open.
  const AngleInterval* widest() const;
  /// [rad] Absolute direction of a relative angle.
  double absolute(double relative) const { return normalize_angle(reference + relative); }
};

/// The directions from a point to a target segment, and which discs can block any of them; for
/// skipping work on obstacles that cannot matter.
class ViewCone {
 public:
  ViewCone(const Vec2& from, const Segment& target);
  /// False when `from` is on the target's line or the target is a point: nothing is visible.
  bool valid() const { return valid_; }
  /// The disc at `center` [m] with `radius` [m] blocks some direction: it reaches into the cone,
  /// is centred ahead of the point and is not wholly behind the target's line.
  bool may_block(const Vec2& center, double radius) const;
  /// Unit vectors from the point to the target's clockwise and counter-clockwise ends.
  const Vec2& clockwise_edge() const { return edge_lo_; }
  const Vec2& counter_clockwise_edge() const { return edge_hi_; }
  /// The target's ends in that order.
  const Vec2& clockwise_end() const { return end_lo_; }
  const Vec2& counter_clockwise_end() const { return end_hi_; }

 private:
  Vec2 from_;
  Vec2 normal_ = Vec2::UnitX();  // of the target's line, pointing away from `from`
  double depth_ = 0.0;           // [m] of the target's line from `from`
  Vec2 edge_lo_ = Vec2::UnitX();
  Vec2 edge_hi_ = Vec2::UnitX();
  Vec2 end_lo_ = Vec2::Zero();
  Vec2 end_hi_ = Vec2::Zero();
  bool valid_ = false;
};

/// The intervals of `target` open from `from` past the first kMaxOpenAngleObstacles discs
/// (which block as ViewCone::may_block says; one ahead around `from` blocks all). Allocation-free.
OpenAngles open_angles(const Vec2& from, const Segment& target, std::span<const Circle> obstacles);

/// [m] Where the direction `relative` [rad] of `angles` (seen from `from`) meets `target`'s line;
/// `from` when they do not meet.
Vec2 target_point(const OpenAngles& angles, const Vec2& from, const Segment& target,
                  double relative);

}  // namespace susano::ai
