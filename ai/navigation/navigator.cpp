// One tick of navigation: obstacles for the robot being planned, its target moved out of
// forbidden places, the path search, the command, and the path kept for the robots after it.
#include "ai/navigation/navigator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// [m] a target moved out of a forbidden place keeps this beyond the planner's hysteresis
/// margin (a millimetre: rounding).
constexpr double kTargetClearance = 1e-3;
}  // namespace

Navigator::Navigator(const RobotSpecs& specs, const NavigationParams& params)
    : specs_(specs), params_(params), planner_(params.planner) {
  for (Slot& s : slots_) s.motion = MotionController(params.motion);
  obstacles_.set_grid(planner_.grid());
  theirs_.set_grid(planner_.grid());
}

const TrackedRobot* Navigator::find_ours(std::uint32_t id) const {
  if (world_ == nullptr) return nullptr;
  for (const TrackedRobot& r : world_->ours) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

void Navigator::begin_tick(const WorldState& world) {
  world_ = &world;
  full_searches_ = 0;
  grid_start_ = world.time + std::max(0.0, params_.motion.command_latency);
  const CollisionGrid& grid = planner_.grid();
  for (std::uint32_t id = 0; id < kSlots; ++id) {
    Slot& s = slots_[id];
    s.planned_this_tick = false;
    s.result.valid = false;
    if (find_ours(id) == nullptr) {
      // Off the field: start afresh when it comes back.
      s.motion.reset();
      s.memory = PlannerMemory{};
      s.has_path = false;
      continue;
    }
    const double age = grid_start_ - s.path_start;
    if (!s.has_path || age < 0.0 || age > params_.obstacles.path_stale_time) {
      s.has_path = false;
      continue;
    }
    // The grid's times on the path: position() at each, with the phases walked once.
    for (int k = 0; k < grid.count; ++k) times_[static_cast<std::size_t>(k)] = age + grid.time(k);
    box_samples(s, s.path.sample(times_.data(), grid.count, s.samples.data(), scratch_.data()));
  }
  build_their_obstacles();
}

void Navigator::build_their_obstacles() {
  theirs_.clear();
  theirs_block_ = -1;
  const WorldState& w = *world_;
  const ObstacleParams& p = params_.obstacles;
  // The world state is at w.time; the grid starts a command latency later.
  const double lead = grid_start_ - w.time;
  for (const TrackedRobot& o : w.theirs) {
    const Vec2 v = moving_velocity(o.velocity);
    theirs_.add(make_moving_circle(ObstacleSource::kTheirRobot, o.id, o.position + v * lead, v,
                                   specs_.radius + w.field.max_robot_radius + p.robot_margin,
                                   p.their_motion_horizon, p.their_radius_growth, planner_.grid(),
                                   p.their_growth_horizon));
  }
}

Vec2 Navigator::moving_velocity(const Vec2& v) const {
  return v.allFinite() && v.norm() >= params_.obstacles.standing_speed ? v : Vec2(Vec2::Zero());
}

void Navigator::box_samples(Slot& slot, int rests_from) {
  const std::span<const Vec2> samples(slot.samples.data(),
                                      static_cast<std::size_t>(planner_.grid().count));
  slot.rests_from = rests_from;
  chunk_boxes(samples, slot.boxes, rests_from);
}

void Navigator::keep_path(Slot& slot, const Path& path, double start) {
  slot.path = path;
  slot.path_start = start;
  slot.has_path = true;
  slot.planned_this_tick = true;
}

void Navigator::build_obstacles(std::uint32_t self, const MotionConstraints& c) {
  obstacles_.clear();
  const WorldState& w = *world_;
  const ObstacleParams& p = params_.obstacles;
  const CollisionGrid& grid = planner_.grid();
  const double r = specs_.radius;
  // The world state is at w.time; the grid starts a command latency later.
  const double lead = grid_start_ - w.time;

  for (const TrackedRobot& o : w.ours) {
    if (o.id == self || o.id >= kSlots) continue;
    const Slot& s = slots_[o.id];
    const double clearance = 2.0 * r + p.robot_margin;
    if (s.has_path) {
      Obstacle mate = make_sampled_circle(
          ObstacleSource::kOurRobot, o.id,
          std::span<const Vec2>(s.samples.data(), static_cast<std::size_t>(grid.count)), clearance);
      if (!s.planned_this_tick) mate.relevance = p.later_team_mate_relevance;
      mate.samples_rest_from = s.rests_from;
      obstacles_.add(mate, s.boxes);
    } else {
      const Vec2 v = moving_velocity(o.velocity);
      obstacles_.add(make_moving_circle(ObstacleSource::kOurRobot, o.id, o.position + v * lead, v,
                                        clearance, p.our_motion_horizon, 0.0, grid));
    }
  }
  const TrackedBall& ball = w.ball;
  const Vec2 ball_now = ball.position + ball.velocity * lead;
  // theirs_ holds one obstacle per opponent, in the order of w.theirs.
  const bool contest = c.contest_ball && theirs_.size() == static_cast<int>(w.theirs.size());
  const int block = obstacles_.size();
  const bool same_block = block == theirs_block_;
  for (int i = 0; i < theirs_.size(); ++i) {
    const TrackedRobot& o = w.theirs[static_cast<std::size_t>(i)];
    bool& in_place = theirs_in_place_[static_cast<std::size_t>(i)];
    if (contest && (o.position - ball.position).norm() < p.contest_radius) {
      const Vec2 v = moving_velocity(o.velocity);
      obstacles_.add(make_moving_circle(ObstacleSource::kTheirRobot, o.id, o.position + v * lead, v,
                                        r + w.field.max_robot_radius, p.their_motion_horizon, 0.0,
                                        grid));
      in_place = false;
    } else if (same_block && in_place) {
      obstacles_.keep_next();  // the copy the last robot's build left there
    } else {
      const int before = obstacles_.size();
      obstacles_.add_from(theirs_, i);
      in_place = obstacles_.size() > before;
    }
  }
  theirs_block_ = block;
  if (c.ball_distance) {
    obstacles_.add(make_moving_circle(ObstacleSource::kBallZone, 0, ball_now, ball.velocity,
                                      *c.ball_distance + r + p.rule_margin, p.ball_motion_horizon,
                                      0.0, grid));
  } else if (c.avoid_ball) {
    obstacles_.add(make_moving_circle(ObstacleSource::kBall, 0, ball_now, ball.velocity,
                                      w.field.ball_radius + r + p.ball_margin,
                                      p.ball_motion_horizon, 0.0, grid));
  }

  if (c.avoid_own_defense_area) {
    obstacles_.add(make_rectangle(ObstacleSource::kOwnDefenseArea, defense_area(w.field, -1),
                                  c.own_defense_area_distance + r + p.rule_margin));
  }
  if (c.avoid_opponent_defense_area) {
    obstacles_.add(make_rectangle(ObstacleSource::kOpponentDefenseArea, defense_area(w.field, 1),
                                  c.opponent_defense_area_distance + r + p.rule_margin));
  }
  if (c.field_bound != FieldBound::kNone) {
    const AxisRectangle area =
        c.field_bound == FieldBound::kField ? field_area(w.field) : carpet_area(w.field);
    obstacles_.add(
        make_outside_rectangle(ObstacleSource::kFieldBoundary, area, r + p.boundary_margin));
    for (int side : {-1, 1}) {
      obstacles_.add(make_rectangle(ObstacleSource::kFieldBoundary, goal_area(w.field, side),
                                    r + p.boundary_margin));
    }
  }
  if (c.keep_off) {
    obstacles_.add(make_stadium(ObstacleSource::kKeepOffSegment, c.keep_off->segment,
                                c.keep_off->distance + r + p.rule_margin));
  }
  if (c.max_x) {
    obstacles_.add(
        make_half_plane(ObstacleSource::kHalfPlane, Vec2(1.0, 0.0), *c.max_x, r + p.rule_margin));
  }
  if (c.min_x) {
    obstacles_.add(
        make_half_plane(ObstacleSource::kHalfPlane, Vec2(-1.0, 0.0), -*c.min_x, r + p.rule_margin));
  }
}

MotionCommand Navigator::move(std::uint32_t id, const MoveRequest& request) {
  const TrackedRobot* robot = id < kSlots ? find_ours(id) : nullptr;
  if (robot == nullptr) return {};
  Slot& slot = slots_[id];
  const WorldState& w = *world_;
  const MotionConstraints& c = request.constraints;

  const double cap = c.max_speed ? *c.max_speed : kInfinity;
  const BangBangLimits limits = planning_limits(specs_.limits, params_.motion, cap);
  const MotionState start = slot.motion.start_state(*robot, w.time, specs_.limits);
  build_obstacles(id, c);

  const CollisionGrid& grid = planner_.grid();
  const Vec2 wanted = request.target.allFinite() ? request.target : start.position;
  // Out of forbidden places by more than the hysteresis margin, so that paths that end there
  // are free for every candidate.
  const Vec2 target =
      free_target(wanted, obstacles_, grid, params_.planner.hysteresis_margin + kTargetClearance);
  // Passing the target at a velocity: plan to stop beyond it, where braking from that
  // velocity ends.
  Vec2 goal = target;
  const double arrival_speed =
      request.arrival_velocity.allFinite() ? request.arrival_velocity.norm() : 0.0;
  if (arrival_speed > 0.0 && limits.acc_brake > 0.0) {
    goal = target + request.arrival_velocity * (arrival_speed / (2.0 * limits.acc_brake));
  }
  const PathPlan plan = planner_.plan(start.position, start.velocity, goal, limits,
                                      emergency_brake(specs_.limits, params_.motion), obstacles_,
                                      slot.memory, full_searches_ < params_.full_searches_per_tick);
  full_searches_ += plan.searched_all ? 1 : 0;
  // Rules 8.4.2: never the faster robot in a crash (approach_speed_limit.h).
  approach_limits(start.position, start.velocity, w.theirs, start.time - w.time,
                  specs_.radius + w.field.max_robot_radius, params_.approach, approach_);
  const MotionCommand command = slot.motion.follow(
      start, plan.path, request.orientation, planning_angular_limits(specs_.limits, params_.motion),
      emergency_angular_brake(specs_.limits, params_.motion), limits.max_speed,
      arrival_speed == 0.0, &approach_);

  keep_path(slot, plan.path, start.time);
  const std::span<const Vec2> samples = planner_.samples();
  std::copy(samples.begin(), samples.end(), slot.samples.begin());
  box_samples(slot);

  NavigationResult& r = slot.result;
  r.valid = true;
  r.command = command;
  r.start = start;
  r.path = plan.path;
  r.target = target;
  r.collision = plan.collision;
  r.direct = plan.direct;
  r.candidates = plan.candidates;
  r.kept = plan.kept;
  r.searched_all = plan.searched_all;
  r.cost = plan.cost;
  r.dropped_obstacles = obstacles_.dropped();
  return command;
}

MotionCommand Navigator::stop(std::uint32_t id) {
  const TrackedRobot* robot = id < kSlots ? find_ours(id) : nullptr;
  if (robot == nullptr) return {};
  Slot& slot = slots_[id];
  const MotionState start = slot.motion.start_state(*robot, world_->time, specs_.limits);
  const MotionCommand command = slot.motion.brake(start);
  // Where it will stand: the robot brakes with its full limit.
  const BangBangLimits full = bang_bang_limits(specs_.limits);
  const double speed = start.velocity.norm();
  const Vec2 rest = start.position + start.velocity * (speed / (2.0 * full.acc_brake));
  const Path path = Path::direct(Trajectory2D::plan(start.position, start.velocity, rest, full));
  keep_path(slot, path, start.time);
  const CollisionGrid& grid = planner_.grid();
  // The grid's times on the path, the phases walked once (as position() at each).
  for (int k = 0; k < grid.count; ++k) times_[static_cast<std::size_t>(k)] = grid.time(k);
  box_samples(slot, path.sample(times_.data(), grid.count, slot.samples.data(), scratch_.data()));
  slot.memory = PlannerMemory{};

  NavigationResult& r = slot.result;
  r = NavigationResult{};
  r.valid = true;
  r.command = command;
  r.start = start;
  r.path = path;
  r.target = rest;
  return command;
}

const NavigationResult& Navigator::result(std::uint32_t id) const {
  return id < kSlots ? slots_[id].result : empty_;
}

}  // namespace susano::ai
