// The one place where the AI turns field-frame (SSL-Vision) coordinates into its team frame,
// where our goal is always at -x, and back for the commands and annotations it sends out.
#pragma once

#include "common/geometry.h"

namespace susano::ai {

/// Field frame <-> team frame. When our goal is at +x, the team frame is the field frame turned
/// by half a turn (x and y negated, angles plus pi); otherwise the two are the same.
class TeamFrame {
 public:
  explicit TeamFrame(bool own_goal_on_positive_x = false) : flip_(own_goal_on_positive_x) {}

  bool flipped() const { return flip_; }

  /// A position or a velocity.
  Vec2 to_team(const Vec2& field) const { return flip_ ? -field : field; }
  Vec2 to_field(const Vec2& team) const { return flip_ ? -team : team; }
  /// A heading [rad], normalised to (-pi, pi].
  double to_team(double field_angle) const;
  double to_field(double team_angle) const;

 private:
  bool flip_;
};

}  // namespace susano::ai
