// How fast a robot of ours may close in on an opponent. Rules 8.4.2 (crashing): when robots of
// the two teams collide and their speeds along the line between their centres add up to more
// than 1.5 m/s, the faster one commits a foul, unless the two speeds differ by less than 0.3 m/s
// (then both do). A robot that meets an opponent at v <= (1.5 + 0.3) / 2 = 0.9 m/s along that
// line is never the one at fault, whatever the opponent does: a crash needs the opponent's w
// above 1.5 - v, and then v - w < 2v - 1.5 <= 0.3. So near an opponent, the part of our
// velocity towards it is held to what still brakes down to a safe contact speed before the
// robots could touch (as the rules leave the speed across the line free, so does the limit).
#pragma once

#include <array>
#include <span>

#include "ai/world_state.h"
#include "common/geometry.h"

namespace susano::ai {

/// When and how much the approach to an opponent is slowed.
struct ApproachParams {
  /// [m/s] the highest speed of ours along the line of centres at contact: under the 0.9 m/s of
  /// the rule above by the tracker's and the controller's errors (Susano's choice).
  double contact_speed = 0.6;
  /// [m/s] the highest closing speed (ours plus the opponent's) at contact: under the rule's
  /// 1.5 m/s, below which a collision is no crash at all. Lets a robot follow an opponent that
  /// moves away from it as closely as one that stands (Susano's choice).
  double closing_speed = 1.2;
  /// [m/s^2] the deceleration the limit counts on: well inside the robot's brake limit, so that
  /// a robot that turns late or an opponent that changes its speed still leaves room (Susano's
  /// choice).
  double deceleration = 3.0;
  /// [s] until a cut command shows in the robot's motion (the command's tick, the radio and the
  /// wheels' response): the gap is counted as closing at the present speeds this long first.
  double reaction_time = 0.05;
  /// [m] opponents whose hull is farther than this from ours are not considered: from 3 m/s the
  /// limit brakes within 1.5 m, but by then the planner has long steered around them.
  double range = 1.0;
};

/// One limit: the velocity's part along `direction` (unit, from our robot towards an opponent)
/// at most `max_speed`.
struct ApproachLimit {
  Vec2 direction = Vec2::UnitX();
  double max_speed = 0.0;  // [m/s]
};

/// The limits of one robot for one tick (fixed capacity: no allocation).
class ApproachLimits {
 public:
  static constexpr int kMaxLimits = 16;

  void clear() { count_ = 0; }
  /// Adds a limit; beyond the capacity the tightest ones are kept.
  void add(const ApproachLimit& limit);
  int size() const { return count_; }
  const ApproachLimit& operator[](int i) const { return limits_[static_cast<std::size_t>(i)]; }

  /// `velocity` with its part towards each opponent cut to that limit (the part across the
  /// line is kept: the robot may still pass beside the opponent at speed).
  Vec2 apply(const Vec2& velocity) const;

 private:
  std::array<ApproachLimit, kMaxLimits> limits_{};
  int count_ = 0;
};

/// [m/s] the fastest approach along the line of centres, `gap` [m] between the hulls, with the
/// opponent closing in at `their_approach` [m/s] (negative: moving away). Either of two keeps
/// us out of a crash foul, braking at a = `deceleration`: our own speed down to c =
/// `contact_speed` whatever the opponent does, while it closes in at w >= 0 (braking from v to
/// c covers (v^2 - c^2) / (2a) of our way and w (v - c) / a of its way; with u = v - c:
/// u^2 + 2u(c + w) - 2a gap = 0), or the closing speed down to s = `closing_speed`:
/// (v + w)^2 = s^2 + 2a gap towards a robot that comes closer, and v^2 = w^2 + s^2 + 2a gap
/// behind one that moves away and may brake as hard as ours.
double max_approach_speed(double gap, double their_approach, const ApproachParams& params);

/// The limits of a robot of ours at `position` [m] moving at `velocity` [m/s] from the opponents
/// `theirs`, whose tracked states are `lead` [s] older (they are moved on at their velocity);
/// `contact_distance` [m] is the distance of centres at which two hulls touch.
void approach_limits(const Vec2& position, const Vec2& velocity,
                     std::span<const TrackedRobot> theirs, double lead, double contact_distance,
                     const ApproachParams& params, ApproachLimits& out);

}  // namespace susano::ai
