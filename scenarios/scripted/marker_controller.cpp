#include "scenarios/scripted/marker_controller.h"

#include <algorithm>
#include <limits>

#include "common/geometry.h"

namespace susano::scenarios {

MarkerController::MarkerController(TeamColor team, MarkerParams params)
    : ScriptedTeam(team, params.team), params_(params) {}

void MarkerController::plan(std::span<const SeenRobot* const> field_robots) {
  const std::array<std::uint32_t, kMaxRobotId + 1> previous = marked_;
  marked_.fill(kNobody);
  ball_winner_ = kNobody;
  const FieldGeometry& field = world().field();
  const int their_side = -world().own_side();
  const auto markable = [&](const SeenRobot& opponent) {
    return !field.in_defense_area(their_side, opponent.position);
  };

  // Every marker keeps its opponent while it can (swapping while two opponents cross would
  // leave both unmarked for a moment).
  std::array<bool, kMaxRobotId + 1> taken{};
  std::array<bool, kMaxRobotId + 1> busy{};
  for (const SeenRobot* own : field_robots) {
    const std::uint32_t was = previous[own->id.id];
    if (was == kNobody || taken[was]) continue;
    for (const SeenRobot& opponent : world().opponents()) {
      if (opponent.id.id != was || !markable(opponent)) continue;
      busy[own->id.id] = true;
      taken[was] = true;
      marked_[own->id.id] = was;
    }
  }

  // ... unless two markers would be much nearer to each other's opponents: then they swap.
  const auto opponent_position = [&](std::uint32_t id) -> const Eigen::Vector2d* {
    for (const SeenRobot& r : world().opponents()) {
      if (r.id.id == id) return &r.position;
    }
    return nullptr;
  };
  for (const SeenRobot* a : field_robots) {
    for (const SeenRobot* b : field_robots) {
      if (a->id.id >= b->id.id || !busy[a->id.id] || !busy[b->id.id]) continue;
      const Eigen::Vector2d* pa = opponent_position(marked_[a->id.id]);
      const Eigen::Vector2d* pb = opponent_position(marked_[b->id.id]);
      if (pa == nullptr || pb == nullptr) continue;
      const double now = (a->position - *pa).norm() + (b->position - *pb).norm();
      const double swapped = (a->position - *pb).norm() + (b->position - *pa).norm();
      if (swapped + params_.swap_gain < now) std::swap(marked_[a->id.id], marked_[b->id.id]);
    }
  }

  // The others: greedy, closest pair first (deterministic, and nobody runs across the field
  // while a nearer marker is free). Opponents in their own defense area (the keeper) are left.
  while (true) {
    double best = std::numeric_limits<double>::infinity();
    const SeenRobot* best_own = nullptr;
    const SeenRobot* best_opponent = nullptr;
    for (const SeenRobot* own : field_robots) {
      if (busy[own->id.id]) continue;
      for (const SeenRobot& opponent : world().opponents()) {
        if (taken[opponent.id.id] || !markable(opponent)) continue;
        const double d = (own->position - opponent.position).norm();
        if (d < best) {
          best = d;
          best_own = own;
          best_opponent = &opponent;
        }
      }
    }
    if (best_own == nullptr) break;
    busy[best_own->id.id] = true;
    taken[best_opponent->id.id] = true;
    marked_[best_own->id.id] = best_opponent->id.id;
  }

  // The marker nearest the ball goes for it when it gets there clearly first.
  if (!world().ball()) return;
  const Eigen::Vector2d ball = world().ball()->position;
  double own_best = std::numeric_limits<double>::infinity();
  for (const SeenRobot* own : field_robots) {
    const double d = (own->position - ball).norm();
    if (d < own_best) {
      own_best = d;
      ball_winner_ = own->id.id;
    }
  }
  double their_best = std::numeric_limits<double>::infinity();
  for (const SeenRobot& opponent : world().opponents()) {
    their_best = std::min(their_best, (opponent.position - ball).norm());
  }
  const bool free_marker = ball_winner_ != kNobody && marked_[ball_winner_] == kNobody;
  if (!free_marker && own_best + params_.ball_margin > their_best) ball_winner_ = kNobody;
}

RobotCommand MarkerController::play_robot(const SeenRobot& robot) {
  const Eigen::Vector2d ball = world().ball()->position;
  if (robot.id.id == ball_winner_) {
    return kick_ball_towards(robot, ball, world().opponent_goal(), team_params().kick_speed);
  }
  const std::uint32_t marked = marked_[robot.id.id];
  const auto opponent = std::find_if(world().opponents().begin(), world().opponents().end(),
                                     [&](const SeenRobot& r) { return r.id.id == marked; });
  if (opponent == world().opponents().end()) {
    // Nobody to mark: stand between the ball and our goal.
    const Eigen::Vector2d goal = world().own_goal();
    const Eigen::Vector2d spot = goal + (ball - goal) / 2.0;
    return go_to(robot, spot, angle_of(ball - robot.position));
  }
  const Eigen::Vector2d ahead = opponent->position + opponent->velocity * params_.lookahead;
  const Eigen::Vector2d to_goal = world().own_goal() - ahead;
  const Eigen::Vector2d spot =
      ahead +
      (to_goal.norm() > 1e-6 ? Eigen::Vector2d(to_goal.normalized()) : to_goal) * params_.distance;
  return go_to(robot, spot, angle_of(ball - robot.position));
}

}  // namespace susano::scenarios
