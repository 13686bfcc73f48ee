// Placement positions per event (ssl-game-controller's BallPlacementPosDeterminer, re-derived
// from the rules) and the rules' test for whether a placement is needed.
#include "sim/referee/ball_placement.h"

#include <cmath>

#include "sim/referee/game_events.h"

namespace susano::sim {

namespace {

constexpr int kPositiveSide = 1;
constexpr int kNegativeSide = -1;

double sign_of(double v) {
  return v < 0.0 ? -1.0 : 1.0;
}

/// Clamps into the field, free_kick_line_offset inside the lines.
Vec2 inside_field(Vec2 p, const FieldGeometry& g, const RuleParams& r) {
  const double max_x = g.half_length() - r.free_kick_line_offset;
  const double max_y = g.half_width() - r.free_kick_line_offset;
  if (std::abs(p.x()) > max_x) p.x() = std::copysign(max_x, p.x());
  if (std::abs(p.y()) > max_y) p.y() = std::copysign(max_y, p.y());
  return p;
}

/// Moves out of the defense areas grown by free_kick_defense_area_offset, along the axis that
/// needs the shorter move.
Vec2 out_of_defense_areas(Vec2 p, const FieldGeometry& g, const RuleParams& r) {
  const double max_x = g.half_length() - g.defense_area_depth - r.free_kick_defense_area_offset;
  const double min_y = g.defense_area_width / 2.0 + r.free_kick_defense_area_offset;
  if (std::abs(p.x()) > max_x && std::abs(p.y()) < min_y) {
    const double dx = std::abs(std::abs(p.x()) - max_x);
    const double dy = std::abs(min_y - std::abs(p.y()));
    if (dx < dy) {
      p.x() = std::copysign(max_x, p.x());
    } else {
      p.y() = sign_of(p.y()) * min_y;
    }
  }
  return p;
}

bool on_positive_half(TeamColor team, bool blue_on_positive_half) {
  return (team == TeamColor::kBlue) == blue_on_positive_half;
}

}  // namespace

Vec2 valid_free_kick_position(const Vec2& p, const FieldGeometry& g, const RuleParams& r) {
  return out_of_defense_areas(inside_field(p, g, r), g, r);
}

Vec2 throw_in_position(const Vec2& location, const FieldGeometry& g, const RuleParams& r) {
  Vec2 p = location;
  const double max_x = g.half_length() - r.free_kick_line_offset;
  if (std::abs(p.x()) > max_x) p.x() = std::copysign(max_x, p.x());
  p.y() = sign_of(location.y()) * (g.half_width() - r.throw_in_offset);
  return valid_free_kick_position(p, g, r);
}

Vec2 goal_line_restart_position(const Vec2& location, bool goal_kick, const FieldGeometry& g,
                                const RuleParams& r) {
  const double x =
      g.half_length() - (goal_kick ? r.goal_kick_goal_line_offset : r.corner_kick_goal_line_offset);
  const double y = g.half_width() - r.corner_kick_touch_line_offset;
  return valid_free_kick_position({sign_of(location.x()) * x, sign_of(location.y()) * y}, g, r);
}

bool is_goal_kick(TeamColor in_favour, double exit_x, bool blue_on_positive_half) {
  const bool positive = on_positive_half(in_favour, blue_on_positive_half);
  return positive ? exit_x > 0.0 : exit_x < 0.0;
}

Vec2 penalty_kick_position(TeamColor in_favour, bool blue_on_positive_half,
                           const FieldGeometry& g) {
  // The team on the positive half attacks the goal at -x.
  const int attacked_side =
      on_positive_half(in_favour, blue_on_positive_half) ? kNegativeSide : kPositiveSide;
  return g.penalty_mark(attacked_side);
}

std::optional<Vec2> placement_position_for_event(const GameEvent& event,
                                                 const std::optional<Vec2>& current,
                                                 const FieldGeometry& g, const RuleParams& r,
                                                 bool blue_on_positive_half) {
  const auto validated = [&](std::string_view field) -> std::optional<Vec2> {
    const auto p = event_vector(event, field);
    if (!p) return current;
    return valid_free_kick_position(*p, g, r);
  };
  // A shot on goal that did not count restarts with a goal kick (rules 5.3.5, 7).
  const auto goal_kick_at = [&](std::string_view field) -> std::optional<Vec2> {
    const auto p = event_vector(event, field);
    if (!p) return current;
    return goal_line_restart_position(*p, true, g, r);
  };
  switch (event.type()) {
    case GameEvent::BALL_LEFT_FIELD_TOUCH_LINE: {
      const auto p = event_vector(event, "location");
      if (!p) return current;
      return throw_in_position(*p, g, r);
    }
    case GameEvent::BALL_LEFT_FIELD_GOAL_LINE: {
      const auto p = event_vector(event, "location");
      const auto by_team = event_team(event);
      if (!p || !by_team) return current;
      const bool goal_kick = is_goal_kick(opponent(*by_team), p->x(), blue_on_positive_half);
      return goal_line_restart_position(*p, goal_kick, g, r);
    }
    case GameEvent::AIMLESS_KICK:
      return validated("kick_location");
    case GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA:
    case GameEvent::BOT_TIPPED_OVER:
    case GameEvent::BOT_DROPPED_PARTS:
    case GameEvent::TOO_MANY_ROBOTS:
      return validated("ball_location");
    case GameEvent::DEFENDER_IN_DEFENSE_AREA: {
      const auto by_team = event_team(event);
      if (!by_team) return current;
      return penalty_kick_position(opponent(*by_team), blue_on_positive_half, g);
    }
    case GameEvent::BOUNDARY_CROSSING:
    case GameEvent::KEEPER_HELD_BALL:
    case GameEvent::BOT_PUSHED_BOT:
    case GameEvent::BOT_HELD_BALL_DELIBERATELY:
    case GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL:
    case GameEvent::NO_PROGRESS_IN_GAME:
      return validated("location");
    case GameEvent::BOT_DRIBBLED_BALL_TOO_FAR:
      return validated("start");
    case GameEvent::GOAL:
      return Vec2::Zero();
    // The GC keeps the position POSSIBLE_GOAL set; Susano reports no POSSIBLE_GOAL, so an
    // invalid goal places the ball for the goal kick itself (rules 7).
    case GameEvent::POSSIBLE_GOAL:
    case GameEvent::INVALID_GOAL:
    case GameEvent::PENALTY_KICK_FAILED:
      return goal_kick_at("location");
    default:
      // Non-stopping fouls, fouls while the ball is out of play, placement results, cards.
      return current;
  }
}

bool ball_in_field(const Vec2& ball, const FieldGeometry& g) {
  return g.in_field(ball);
}

bool placement_required(const BallState& ball, const Vec2& target, const FieldGeometry& g,
                        const RuleParams& r, double steady_speed) {
  if (ball.velocity.norm() >= steady_speed) return true;
  if ((ball.position - target).norm() > r.placement_not_required_distance) return true;
  if (!ball_in_field(ball.position, g)) return true;
  for (const int side : {kPositiveSide, kNegativeSide}) {
    if (g.in_defense_area(side, ball.position, r.placement_not_required_defense_distance)) {
      return true;
    }
  }
  return false;
}

}  // namespace susano::sim
