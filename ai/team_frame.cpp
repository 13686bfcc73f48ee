#include "ai/team_frame.h"

#include "common/geometry.h"

namespace susano::ai {

double TeamFrame::to_team(double field_angle) const {
  return normalize_angle(flip_ ? field_angle + kPi : field_angle);
}

double TeamFrame::to_field(double team_angle) const {
  return normalize_angle(flip_ ? team_angle + kPi : team_angle);
}

}  // namespace susano::ai
