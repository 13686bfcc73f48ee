#include "ai/strategies/formation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

#include "ai/navigation/navigation_geometry.h"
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

/// [m] spots out of a corridor lie this far beyond its clearance (beyond the planner's
/// hysteresis margin of 0.02, so that the navigation does not move them again).
constexpr double kCorridorExitExtra = 0.04;
/// [m] between the spots tried along the corridor's sides.
constexpr double kCorridorExitStep = 0.05;
/// Spots tried on each half circle around the corridor's ends.
constexpr int kCorridorEndSpots = 16;
/// A robot inside the corridor weighs the way to its role's spot this much against the way
/// out (the way out first: 2 s inside are a foul).
constexpr double kCorridorRoleWeight = 0.25;
/// [m] added to the cost of a spot whose straight way from the robot crosses the corridor.
constexpr double kCorridorCrossingCost = 10.0;

/// True where the navigation lets a field robot's centre stand: inside the walls, off both
/// goals and both defense areas (ours allowed to the keeper), with the navigation's margins.
bool standable(const StrategyContext& context, const Vec2& p, bool keeper) {
  const FieldGeometry& field = context.world.field;
  const ObstacleParams& op = context.params.navigation.obstacles;
  const double r = context.params.robot.radius;
  const double wall = r + op.boundary_margin;
  const AxisRectangle carpet = carpet_area(field);
  if (!carpet.grown(-wall).contains(p)) return false;
  for (int side : {-1, 1}) {
    if (goal_area(field, side).grown(wall).contains(p)) return false;
    if (keeper && side < 0) continue;
    if (defense_area(field, side).grown(r + op.rule_margin).contains(p)) return false;
  }
  return true;
}

/// [m] a robot in a goal first aims this far beyond the defense area in front of it.
constexpr double kGoalExitGap = 0.3;

/// For a robot whose centre is in a goal (chasing the ball, or pushed there): the spot straight
/// out of the goal mouth, in front of that goal's defense area. The navigation keeps robots off
/// the goals and, starting inside one, found no way out: the robot stayed there.
std::optional<Vec2> goal_exit(const StrategyContext& context, const Vec2& robot) {
  const FieldGeometry& field = context.world.field;
  for (int side : {-1, 1}) {
    if (!goal_area(field, side).contains(robot)) continue;
    const double x = side * (field.half_length() - field.defense_area_depth - kGoalExitGap);
    const double y_max = field.goal_width / 2.0 - context.params.robot.radius;
    return Vec2(x, std::clamp(robot.y(), -y_max, y_max));
  }
  return std::nullopt;
}

/// Distance [m] between the segment from p to q and `s` (zero when they cross).
double segment_segment_distance(const Vec2& p, const Vec2& q, const Segment& s) {
  const auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const Vec2 d1 = q - p, d2 = s.b - s.a;
  const double c1 = cross(d1, s.a - p), c2 = cross(d1, s.b - p);
  const double c3 = cross(d2, p - s.a), c4 = cross(d2, q - s.a);
  if (((c1 > 0.0) != (c2 > 0.0)) && ((c3 > 0.0) != (c4 > 0.0))) return 0.0;
  const Segment pq{p, q};
  return std::min({s.distance_to(p), s.distance_to(q), pq.distance_to(s.a), pq.distance_to(s.b)});
}

/// A supporter's spot as the rules of this tick's situation let it stand: kickoff_depth behind
/// the line a kickoff or penalty holds the robots behind, and, while the ball is not in play,
/// no nearer the ball than a wall robot (the rules' 0.5 m in STOP and their set pieces; at ours
/// it is the kicker's ball: a robot on its way past would push it, a touch the referee counts).
Vec2 legal_supporter_spot(const StrategyContext& context, const Vec2& spot) {
  const WorldState& world = context.world;
  const FormationParams& fp = context.params.strategies.formation;
  const MotionConstraints c = rule_constraints(world.situation, false, world, context.params.rules);
  Vec2 p = spot;
  if (c.max_x) p.x() = std::min(p.x(), *c.max_x - fp.kickoff_depth);
  if (c.min_x) p.x() = std::max(p.x(), *c.min_x + fp.kickoff_depth);
  if (world.situation == GameSituation::kRunning || !world.ball.visible) return p;
  const Vec2 off = p - world.ball.position;
  if (off.norm() >= fp.wall_distance) return p;
  // Out along the line from the ball (towards our goal when the spot is on the ball).
  const Vec2 goal = world.field.goal_center(-1) - world.ball.position;
  const Vec2 dir = off.norm() > 1e-6 ? Vec2(off.normalized())
                   : goal.norm() > 1e-6 ? Vec2(goal.normalized())
                                        : Vec2(-1.0, 0.0);
  return world.ball.position + fp.wall_distance * dir;
}

}  // namespace

Vec2 inside_field(const FieldGeometry& field, const Vec2& p, double margin) {
  return field.field_area().clamp_inside(p, margin);
}

namespace {

/// The radii of defender_spot's march, kArcStep summed up until kArcMaxRadius is reached (the
/// last one at or beyond it), worked out once.
std::span<const double> arc_radii() {
  static constexpr std::size_t kMax = static_cast<std::size_t>(kArcMaxRadius / kArcStep) + 2;
  static const auto table = [] {
    std::pair<std::array<double, kMax>, std::size_t> t{};
    double r = kArcStep;
    std::size_t n = 0;
    while (n < kMax) {
      t.first[n++] = r;
      if (r >= kArcMaxRadius) break;
      r += kArcStep;
    }
    t.second = n;
    return t;
  }();
  return {table.first.data(), table.second};
}

}  // namespace

Vec2 defender_spot(const FieldGeometry& field, const Vec2& threat, int index, int count,
                   const FormationParams& params) {
  const Vec2 goal = field.goal_center(-1);
  const double centre = std::clamp(angle_of(threat - goal), -kMaxArcAngle, kMaxArcAngle);
  const double offset = (index - 0.5 * (count - 1)) * params.defender_spacing_angle;
  const double angle = std::clamp(centre + offset, -kMaxArcAngle, kMaxArcAngle);
  const Vec2 dir = unit_vector(angle);
  const Rect area = field.defense_area_with_lines(-1);
  // The first radius of the march kArcStep, 2 kArcStep, ... (summed as the march sums them)
  // whose point is out of the area: a ray from a point in a rectangle leaves it once, so the
  // radii in it are a prefix of the march and a bisection finds the end (this runs for every
  // defender role every tick).
  const std::span<const double> radii = arc_radii();
  const auto outside = [&](std::size_t k) {
    return !(radii[k] < kArcMaxRadius && area.contains(goal + radii[k] * dir, params.defender_area_margin));
  };
  std::size_t lo = 0, hi = radii.size() - 1;  // outside(hi) holds: radii.back() >= kArcMaxRadius
  if (outside(lo)) hi = lo;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (outside(mid) ? hi : lo) = mid;
  }
  const double r = radii[hi];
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

Vec2 outside_corridor(const StrategyContext& context, const Segment& corridor, double clearance,
                      const Vec2& wanted, const Vec2& robot, bool keeper) {
  const double radius = clearance + kCorridorExitExtra;
  const bool robot_inside = corridor.distance_to(robot) < clearance;
  if (!robot_inside && corridor.distance_to(wanted) >= clearance) return wanted;
  const double length = corridor.length();
  const Vec2 along = length > 1e-6 ? Vec2(corridor.direction()) : Vec2(1.0, 0.0);
  const Vec2 across = perpendicular(along);
  Vec2 best = wanted;
  double best_cost = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec2& c) {
    if (!standable(context, c, keeper)) return;
    double cost;
    if (robot_inside) {
      cost = (c - robot).norm() + kCorridorRoleWeight * (c - wanted).norm();
    } else {
      cost = (c - wanted).norm();
      if (segment_segment_distance(robot, c, corridor) < clearance) cost += kCorridorCrossingCost;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  };
  const int steps = static_cast<int>(length / kCorridorExitStep);
  for (int k = 0; k <= steps; ++k) {
    const Vec2 on = corridor.a + std::min(k * kCorridorExitStep, length) * along;
    consider(on + radius * across);
    consider(on - radius * across);
  }
  // Around the ends: the half circles beyond a and beyond b.
  for (int k = 1; k < kCorridorEndSpots; ++k) {
    const double angle = kPi * k / kCorridorEndSpots;
    const Vec2 out = std::cos(angle) * across + std::sin(angle) * along;
    consider(corridor.b + radius * out);
    consider(corridor.a - radius * out);
  }
  return best;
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
              legal_supporter_spot(context, supporter_spot(field, ball, i, shape.attacking, fp)));
  }
}

void plan_formation(const StrategyContext& context, const RoleTable& table, TeamPlan& plan,
                    const std::optional<KeepOffSegment>& keep_off) {
  const auto& ours = context.world.ours;
  // Where the ball comes to rest, the same for every robot below.
  const Vec2 rest = context.ball.at(context.ball.stop_time()).position;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const TrackedRobot& robot = ours[i];
    if (context.is_keeper(robot) || plan.find(robot.id) != nullptr) continue;
    MotionConstraints c = context.rules_for(robot);
    if (keep_off) c.keep_off = keep_off;
    // Not in play, the ball is nobody's to touch but the kicker's or the placer's (a push by a
    // robot on its way is a touch: the kicker's next one is a double touch, rules 8.2).
    if (context.world.situation != GameSituation::kRunning) c.avoid_ball = true;
    if (context.memory.banned(robot.id)) {
      // The kicker of our set piece must not touch the ball again (rules 8.2).
      c.ball_distance = std::max(c.ball_distance.value_or(0.0),
                                 context.params.strategies.attack.banned_ball_distance);
    }
    const int role = table.role_of(static_cast<int>(i));
    Vec2 target = role >= 0 ? table.target(role) : robot.position;
    if (keep_off && context.world.situation == GameSituation::kTheirPlacement) {
      // Their placement: more than 2 s inside the corridor is a foul (rules 8.4.3); the
      // navigation's clearance from the corridor to the robot's centre.
      const double clearance = keep_off->distance + context.params.robot.radius +
                               context.params.navigation.obstacles.rule_margin;
      target = outside_corridor(context, keep_off->segment, clearance, target, robot.position);
    }
    if (c.ball_distance && context.world.ball.visible) {
      // Inside the ball's circle (the ball was put down next to the robot, or rolls on in
      // STOP), the navigation would take the straight way to a spot beyond the ball, through
      // it: the nearest way out first. Measured along the ball's path to where it comes to
      // rest, so that a robot standing in its way steps aside before it arrives.
      const double clearance = *c.ball_distance + context.params.robot.radius +
                               context.params.navigation.obstacles.rule_margin;
      target = outside_corridor(context, Segment{context.world.ball.position, rest}, clearance,
                                target, robot.position);
    }
    if (const std::optional<Vec2> exit = goal_exit(context, robot.position)) {
      // Straight out across the defense area in front of the goal: kept off it, the robot
      // would find no way out (it must cross it; in STOP it is too close to it already).
      target = *exit;
      c.avoid_opponent_defense_area = false;
      c.opponent_defense_area_distance = 0.0;
    }
    const PlayContext pc = context.play_context(robot, c);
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
