#include "ai/tactics/dribble_guard.h"

namespace susano::ai {

namespace {

/// The rules' dribbling limit counts while the ball is in play (not in STOP, HALT or placement).
bool ball_may_be_played(GameSituation s) {
  switch (s) {
    case GameSituation::kRunning:
    case GameSituation::kOurKickoff:
    case GameSituation::kOurFreeKick:
    case GameSituation::kOurPenalty:
      return true;
    default:
      return false;
  }
}

/// [m] tiny vectors have no direction.
constexpr double kMinDirection = 1e-6;

}  // namespace

void DribbleGuard::update(const WorldState& world, const RobotSpecs& specs) {
  std::array<bool, kSlots> touching{};
  const TrackedBall& ball = world.ball;
  ball_ = ball.position;
  if (ball.visible && !ball.flying) {
    const double reach = specs.radius + world.field.ball_radius + params_.contact_tolerance;
    for (const TrackedRobot& r : world.ours) {
      if (r.id >= kSlots) continue;
      touching[r.id] = (ball.position - r.position).norm() <= reach;
    }
  }
  for (std::size_t id = 0; id < kSlots; ++id) {
    if (!touching[id] || !ball_may_be_played(world.situation)) {
      start_[id].reset();
      releasing_[id] = false;
      continue;
    }
    if (!start_[id]) start_[id] = ball.position;
    if ((ball.position - *start_[id]).norm() > params_.release_distance) releasing_[id] = true;
  }
}

void DribbleGuard::apply(const WorldState& world, TeamPlan& plan) const {
  for (std::size_t i = 0; i < plan.count; ++i) {
    RobotPlan& p = plan.robots[i];
    if (p.id >= kSlots || !releasing_[p.id]) continue;
    // A kick on its way ends the contact itself, within the limit.
    if (p.command.kick_speed > 0.0) continue;
    const TrackedRobot* robot = nullptr;
    for (const TrackedRobot& r : world.ours) {
      if (r.id == p.id) robot = &r;
    }
    if (robot == nullptr) continue;
    const Vec2 to_ball = ball_ - robot->position;
    const Vec2 away = to_ball.norm() > kMinDirection ? Vec2(-to_ball.normalized())
                                                     : Vec2(-unit_vector(robot->orientation));
    PlayCommand& c = p.command;
    c.play = "Release";
    c.motion = PlayMotion::kMove;
    c.move.target = robot->position + params_.release_step * away;
    c.move.orientation = robot->orientation;
    c.move.arrival_velocity = Vec2::Zero();
    c.move.constraints.avoid_ball = true;
    c.move.constraints.contest_ball = false;
    c.kick_speed = 0.0;
    c.dribbler_speed = 0.0;
  }
}

double DribbleGuard::carried(std::uint32_t id) const {
  return id < kSlots && start_[id] ? (ball_ - *start_[id]).norm() : 0.0;
}

void DribbleGuard::reset() {
  start_.fill(std::nullopt);
  releasing_.fill(false);
}

}  // namespace susano::ai
