// The one place where the AI turns field-frame (SSL-Vision) coordinates into its team frame,
// where our goal is always at -x, and back for the commands and annotations it sends out.
#pragma once

#include <Eigen/Core>

namespace susano::ai {

/// Field frame <-> team frame. When our goal is at +x, the team frame is the field frame turned
/// by half a turn (x and y negated, angles plus pi); otherwise the two are the same.
class TeamFrame {
 public:
  explicit TeamFrame(bool own_goal_on_positive_x = false) : flip_(own_goal_on_positive_x) {}

  bool flipped() const { return flip_; }

  /// A position or a velocity.
  Eigen::Vector2d to_team(const Eigen::Vector2d& field) const { return flip_ ? -field : field; }
  Eigen::Vector2d to_field(const Eigen::Vector2d& team) const { return flip_ ? -team : team; }
  /// A heading [rad], normalised to (-pi, pi].
  double to_team(double field_angle) const;
  double to_field(double team_angle) const;

 private:
  bool flip_;
};

}  // namespace susano::ai
