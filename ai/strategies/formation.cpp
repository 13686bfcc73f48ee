#include "ai/strategies/formation.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "ai/plays/move_play.h"

namespace susano::ai {

namespace {

/// [m] radius steps of the search for the arc outside our defense area.
constexpr double kArcStep = 0.02;
/// [m] farthest the arc is searched from our goal centre.
constexpr double kArcMaxRadius = 4.0;
/// [rad] the arc's directions stay this far inside the goal line (no defender behind it).
constexpr double kMaxArcAngle = 1.4;

/// Supporter spots as fractions of the half length (x) and half width (y), most important
/// first. Attacking: wide and forward, for passes; defending: in our half, covering the lanes.
constexpr std::array<std::array<double, 2>, 9> kAttackSpots = {{{0.45, 0.55},
                                                                {0.45, -0.55},
                                                                {0.15, 0.7},
                                                                {0.15, -0.7},
                                                                {0.65, 0.0},
                                                                {-0.15, 0.35},
                                                                {-0.15, -0.35},
                                                                {0.3, 0.0},
                                                                {-0.35, 0.0}}};
constexpr std::array<std::array<double, 2>, 9> kDefendSpots = {{{-0.3, 0.55},
                                                                {-0.3, -0.55},
                                                                {-0.05, 0.65},
                                                                {-0.05, -0.65},
                                                                {0.15, 0.0},
                                                                {-0.5, 0.8},
                                                                {-0.5, -0.8},
                                                                {0.1, 0.4},
                                                                {0.1, -0.4}}};
/// How much a supporter spot follows the ball along x (Susano's choice: a third).
constexpr double kFollowBall = 0.33;
/// [m] a supporter spot's centre keeps this far from a defense area: the rules' 0.2 m in STOP
/// and free kicks, the robot's radius and a margin.
constexpr double kSupporterAreaGap = 0.4;

}  // namespace

Vec2 inside_field(const FieldGeometry& field, const Vec2& p, double margin) {
  return field.field_area().clamp_inside(p, margin);
}

Vec2 defender_spot(const FieldGeometry& field, const Vec2& threat, int index, int count,
                   const FormationParams& params) {
  const Vec2 goal = field.goal_center(-1);
  const double centre = std::clamp(angle_of(threat - goal), -kMaxArcAngle, kMaxArcAngle);
  const double offset = (index - 0.5 * (count - 1)) * params.defender_spacing_angle;
  const double angle = std::clamp(centre + offset, -kMaxArcAngle, kMaxArcAngle);
  const Vec2 dir = unit_vector(angle);
  const Rect area = field.defense_area_with_lines(-1);
  double r = kArcStep;
  while (r < kArcMaxRadius && area.contains(goal + r * dir, params.defender_area_margin)) {
    r += kArcStep;
  }
  return inside_field(field, goal + r * dir, params.field_margin);
}

Vec2 wall_spot(const FieldGeometry& field, const Vec2& ball, int index, int count,
               const FormationParams& params) {
  const Vec2 to_goal = field.goal_center(-1) - ball;
  const double d = to_goal.norm();
  const Vec2 dir = d > 1e-6 ? Vec2(to_goal / d) : Vec2(-1.0, 0.0);
  const double across = (index - 0.5 * (count - 1)) * params.wall_spacing;
  return ball + params.wall_distance * dir + across * perpendicular(dir);
}

Vec2 supporter_spot(const FieldGeometry& field, const Vec2& ball, int index, bool attacking,
                    const FormationParams& params) {
  const auto& spots = attacking ? kAttackSpots : kDefendSpots;
  const auto& s = spots[static_cast<std::size_t>(index) % spots.size()];
  Vec2 p(s[0] * field.half_length() + kFollowBall * ball.x(), s[1] * field.half_width());
  // Following the ball, a spot on the centre line can reach into a defense area; it stays in
  // front of it (the navigation would move it out by the nearest side, which can be the goal
  // line, and the robot would end behind it or in the goal).
  for (int side : {-1, 1}) {
    const Rect area = field.defense_area_with_lines(side);
    if (!area.contains(p, kSupporterAreaGap)) continue;
    p.x() = side > 0 ? area.min.x() - kSupporterAreaGap : area.max.x() + kSupporterAreaGap;
  }
  return inside_field(field, p, params.field_margin);
}

void add_formation_roles(RoleTable& table, const StrategyContext& context, const Vec2& ball,
                         int robots, const FormationShape& shape, int tier) {
  const FieldGeometry& field = context.world.field;
  const FormationParams& fp = context.params.strategies.formation;
  const int walls = std::min(shape.walls, robots);
  const int defenders = std::min(shape.defenders, robots - walls);
  const int supporters = robots - walls - defenders;
  for (int i = 0; i < walls; ++i) {
    table.add(kWallRoleKey + static_cast<std::uint32_t>(i), tier,
              wall_spot(field, ball, i, walls, fp));
  }
  for (int i = 0; i < defenders; ++i) {
    table.add(kDefenderRoleKey + static_cast<std::uint32_t>(i), tier,
              defender_spot(field, ball, i, defenders, fp));
  }
  for (int i = 0; i < supporters; ++i) {
    table.add(kSupporterRoleKey + static_cast<std::uint32_t>(i), tier + 1,
              supporter_spot(field, ball, i, shape.attacking, fp));
  }
}

void plan_formation(const StrategyContext& context, const RoleTable& table, TeamPlan& plan,
                    const std::optional<KeepOffSegment>& keep_off) {
  const auto& ours = context.world.ours;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const TrackedRobot& robot = ours[i];
    if (context.is_keeper(robot) || plan.find(robot.id) != nullptr) continue;
    MotionConstraints c = context.rules_for(robot);
    if (keep_off) c.keep_off = keep_off;
    if (context.memory.banned(robot.id)) {
      // The kicker of our set piece must not touch the ball again (rules 8.2).
      c.ball_distance = std::max(c.ball_distance.value_or(0.0),
                                 context.params.strategies.attack.banned_ball_distance);
    }
    const PlayContext pc = context.play_context(robot, c);
    const int role = table.role_of(static_cast<int>(i));
    const Vec2 target = role >= 0 ? table.target(role) : robot.position;
    context.skills.begin(robot.id, "MovePos");
    plan.add(robot.id, "MovePos", move_facing_ball(pc, target));
  }
}

int field_robot_count(const StrategyContext& context) {
  int n = 0;
  for (const TrackedRobot& r : context.world.ours) {
    if (!context.is_keeper(r)) ++n;
  }
  return n;
}

}  // namespace susano::ai
