#include "ai/tactics/goalie.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ai/bang_bang.h"

#include "ai/evaluation/goalie_position.h"
#include "ai/plays/move_play.h"

namespace susano::ai {

namespace {

/// Fraction of the half width at which a clearance lands, on the ball's side (Susano's choice:
/// wide, away from the middle where the opponents' attack runs).
constexpr double kClearWidthFraction = 0.6;
/// [m/s] a clearance arrives this fast where it first comes down (a chip; Susano's choice).
constexpr double kClearArrivalSpeed = 2.0;
/// [rad] the clearance directions tried, this far apart either side of the one to
/// clear_target, up to square to our goal line (Susano's choice: 15 degrees).
constexpr double kClearAngleStep = kPi / 12.0;
/// [m] the keeper's centre lines up at least this far from our goal (in front of its line or
/// beside its posts) and from the walls: its radius and 1 cm (it cannot go through them).
constexpr double kClearLineClearance = 0.1;
/// [m] the chip comes down at least this far inside the field's lines.
constexpr double kClearFieldMargin = 0.3;
/// [m] a lining-up point is taken when an opponent's centre is nearer than two robot radii,
/// the navigation's robot margin and this (the navigation would keep the keeper off it, so
/// that it never gets there; Susano's choice).
constexpr double kClearOpponentExtra = 0.04;
/// [s] the keeper goes for the ball when it gets behind it no later than this after the first
/// opponent gets to the ball (its kick then leaves first, the opponent still turning); once
/// going, it goes on within twice this.
constexpr double kClearTimeMargin = 0.2;
/// Fraction of the rules' time for a ball in the defense area (8.4.1: 5 s in Division A, 10 s
/// in B) after which the keeper clears even when an opponent is nearer: a free kick for them
/// in our area is worse than a contested clearance.
constexpr double kClearPatienceFraction = 0.5;
constexpr double kKeeperHeldTimeA = 5.0;   // [s] rules 8.4.1, Division A
constexpr double kKeeperHeldTimeB = 10.0;  // [s] Division B

/// [m] the keeper's spot lies this far beyond the navigation's clearance from a ball it must
/// keep off (beyond the planner's hysteresis margin, so that the spot is not moved again).
constexpr double kBallZoneExtra = 0.04;

/// `spot` [m], or, when nearer `ball` [m] than `clearance` [m], the point that far out from the
/// ball on the same side; one behind our goal line slides along it instead (a ball rolled into
/// our defense area in STOP: the keeper's usual spot between it and the goal is next to it, and
/// the navigation, keeping off the ball, sent the keeper round in circles).
Vec2 away_from_ball(const FieldGeometry& field, const Vec2& ball, const Vec2& spot,
                    double clearance, double radius) {
  const Vec2 off = spot - ball;
  if (off.norm() >= clearance) return spot;
  const Vec2 to_goal = field.goal_center(-1) - ball;
  const Vec2 dir = off.norm() > 1e-6       ? Vec2(off.normalized())
                   : to_goal.norm() > 1e-6 ? Vec2(to_goal.normalized())
                                           : Vec2(-1.0, 0.0);
  Vec2 p = ball + clearance * dir;
  const double line = -field.half_length() + radius;
  if (p.x() < line) {
    const double dx = std::max(ball.x() - line, 0.0);
    const double dy = std::sqrt(std::max(clearance * clearance - dx * dx, 0.0));
    p = Vec2(line, ball.y() + (ball.y() > 0.0 ? -dy : dy));
  }
  return p;
}

/// The direction [unit] from `ball` [m] to `to` [m] (+x when they coincide).
Vec2 direction(const Vec2& ball, const Vec2& to) {
  const Vec2 d = to - ball;
  const double n = d.norm();
  return n > 1e-6 ? Vec2(d / n) : Vec2(1.0, 0.0);
}

/// [m] how far from `from` along `d` (unit) the point stays inside `rect` (0 when outside).
double room_along(const Rect& rect, const Vec2& from, const Vec2& d) {
  if (!rect.contains(from)) return 0.0;
  double t = std::numeric_limits<double>::infinity();
  if (d.x() > 0.0) t = std::min(t, (rect.max.x() - from.x()) / d.x());
  if (d.x() < 0.0) t = std::min(t, (rect.min.x() - from.x()) / d.x());
  if (d.y() > 0.0) t = std::min(t, (rect.max.y() - from.y()) / d.y());
  if (d.y() < 0.0) t = std::min(t, (rect.min.y() - from.y()) / d.y());
  return t;
}

/// [s] the earliest time an opponent gets its front to `ball` [m] (infinity without opponents).
double opponent_time(std::span<const TrackedRobot> opponents, const Vec2& ball,
                     const RobotSpecs& specs, double ball_radius) {
  double best = std::numeric_limits<double>::infinity();
  for (const TrackedRobot& o : opponents) {
    const Vec2 at = ball - (specs.radius + ball_radius) * direction(o.position, ball);
    best = std::min(best, bang_bang_time_2d(o.position, at, o.velocity, specs.limits));
  }
  return best;
}

}  // namespace

Vec2 clear_target(const FieldGeometry& field, const Vec2& ball) {
  const double side = ball.y() >= 0.0 ? 1.0 : -1.0;
  return {0.0, side * kClearWidthFraction * field.half_width()};
}

ClearAim clear_aim(const FieldGeometry& field, const Vec2& ball,
                   std::span<const TrackedRobot> opponents, double behind_distance,
                   double opponent_clearance, const Vec2* held) {
  const Vec2 target = clear_target(field, ball);
  const double length = (target - ball).norm();
  const Rect landing = field.field_area().grown(-kClearFieldMargin);
  const Rect lining_up =
      Rect::centered(Vec2::Zero(), field.carpet_half_length() - kClearLineClearance,
                     field.carpet_half_width() - kClearLineClearance);
  const double post = field.goal_width / 2.0 + field.goal_wall_thickness + kClearLineClearance;
  const auto make = [&](const Vec2& d) {
    ClearAim c;
    c.behind = ball - behind_distance * d;
    const double room = room_along(landing, ball, d);
    c.aim = ball + (room > 0.0 ? std::min(length, room) : length) * d;
    const bool in_goal =
        c.behind.x() < -field.half_length() + kClearLineClearance && std::abs(c.behind.y()) < post;
    bool free = d.x() >= 0.0 && !in_goal && lining_up.contains(c.behind);
    for (const TrackedRobot& o : opponents) {
      if ((o.position - c.behind).norm() < opponent_clearance) free = false;
    }
    c.free = free;
    return c;
  };
  if (held != nullptr) {
    const ClearAim c = make(*held);
    if (c.free) return c;
  }
  const double preferred = angle_of(direction(ball, target));
  const int steps = static_cast<int>(std::ceil(kPi / kClearAngleStep));
  for (int k = 0; k <= steps; ++k) {
    for (const double sign : {1.0, -1.0}) {
      if (k == 0 && sign < 0.0) continue;
      const double a = preferred + sign * k * kClearAngleStep;
      const Vec2 d = unit_vector(a);
      if (d.x() < 0.0) continue;  // never towards our goal line
      const ClearAim c = make(d);
      if (c.free) return c;
    }
  }
  return make(direction(ball, target));
}

GoalieDecision goalie(StrategyContext& context, const TrackedRobot& keeper, bool may_clear) {
  const WorldState& world = context.world;
  const GoalieParams& gp = context.params.goalie;
  MotionConstraints constraints = context.rules_for(keeper);
  const bool banned = context.memory.banned(keeper.id);
  if (banned) {
    // It cleared our free kick: no second touch before another robot's (rules 8.2).
    constraints.ball_distance = context.params.strategies.attack.banned_ball_distance;
    may_clear = false;
  }
  const PlayContext pc = context.play_context(keeper, constraints);
  GoalieDecision d;

  if (!world.ball.visible) {
    RobotSkills& s = context.skills.begin(keeper.id, "Goalie");
    (void)s;
    const Vec2 home = goalie_position(world.field, world.opponent_goal(), gp).position;
    d.command = move_play(pc, home, 0.0);
    return d;
  }
  const Vec2& ball = world.ball.position;
  if (auto crossing = shot_on_goal(context.ball, world.field, gp)) {
    context.skills.begin(keeper.id, "Goalie");
    const Vec2 block = shot_block_point(context.ball, *crossing, keeper.position, world.field, gp);
    d.command = move_facing_ball(pc, block);
    d.blocking = true;
    return d;
  }
  const ClearDecision cd = ball_to_clear(world.field, world.ball, gp);
  RobotSkills& own = context.skills.of(keeper.id);
  if (!may_clear || !cd.in_area) {
    own.area_since = -1.0;
  } else if (own.area_since < 0.0) {
    own.area_since = world.time;
  }
  if (may_clear && cd.clear) {
    // Line up where no opponent stands, the goal line behind it; go only when the keeper gets
    // there before an opponent gets to the ball (else it would open the goal for a ball the
    // opponent plays first), or when the ball has lain in the area too long (rules 8.4.1).
    const RobotSpecs& specs = context.params.robot;
    const double behind_distance =
        specs.center_to_dribbler + world.field.ball_radius + context.params.kick.approach_distance;
    const bool clearing = own.tactic == "GoalieClear";
    Vec2 held_direction = Vec2::UnitX();
    const bool have_held = clearing && own.held.valid;
    if (have_held) held_direction = direction(ball, own.held.goal.aim);
    const double clearance =
        2.0 * specs.radius + context.params.navigation.obstacles.robot_margin + kClearOpponentExtra;
    const ClearAim c = clear_aim(world.field, ball, world.theirs, behind_distance, clearance,
                                 have_held ? &held_direction : nullptr);
    const double t_keeper =
        bang_bang_time_2d(keeper.position, c.behind, keeper.velocity, specs.limits);
    const double t_opponent = opponent_time(world.theirs, ball, specs, world.field.ball_radius);
    const double margin = clearing ? 2.0 * kClearTimeMargin : kClearTimeMargin;
    const double held_time =
        world.field.division == Division::kA ? kKeeperHeldTimeA : kKeeperHeldTimeB;
    const bool late = world.time - own.area_since >= kClearPatienceFraction * held_time;
    if (t_keeper <= t_opponent + margin || late || (clearing && own.kick.striking())) {
      RobotSkills& s = context.skills.begin(keeper.id, "GoalieClear");
      KickGoal goal;
      goal.aim = c.aim;
      goal.arrival_speed = kClearArrivalSpeed;
      goal.chip = true;
      s.held = HeldKick{true, goal, "GoalieClear", 0, false, world.time};
      d.command = s.kick.update(pc, goal);
      d.tactic = "GoalieClear";
      d.clearing = true;
      return d;
    }
  }
  context.skills.begin(keeper.id, "Goalie");
  const GoaliePosition gpos = goalie_position(world.field, ball, gp);
  Vec2 spot = gpos.position;
  if (constraints.ball_distance) {
    const double clearance = *constraints.ball_distance + context.params.robot.radius +
                             context.params.navigation.obstacles.rule_margin + kBallZoneExtra;
    // From where a ball still rolling comes to rest too, so that the keeper is not in its way.
    const Vec2 rest = context.ball.at(context.ball.stop_time()).position;
    spot = away_from_ball(world.field, rest, spot, clearance, context.params.robot.radius);
    spot = away_from_ball(world.field, ball, spot, clearance, context.params.robot.radius);
  }
  d.command = move_facing_ball(pc, spot);
  return d;
}

}  // namespace susano::ai
