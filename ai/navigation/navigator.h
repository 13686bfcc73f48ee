// Navigation for our team: each tick a strategy asks robots to go somewhere under motion
// constraints, and gets velocity commands that avoid robots of both teams (team mates by the
// paths planned for them), the ball and the rules' areas. Plans earlier in a tick take
// precedence: robots planned later avoid their paths.
#pragma once

#include <array>
#include <cstdint>

#include "ai/navigation/approach_speed_limit.h"
#include "ai/navigation/motion_constraints.h"
#include "ai/navigation/motion_control.h"
#include "ai/navigation/obstacles.h"
#include "ai/navigation/path_planner.h"
#include "ai/world_state.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// How other robots, the ball and the rules' areas become obstacles.
struct ObstacleParams {
  /// [m] kept between two robots' sides, beyond touching: the tracker's and the controller's
  /// errors (a few millimetres each) and some room for the opponent's (Susano's choice).
  double robot_margin = 0.06;
  /// [s] an opponent is predicted to keep its velocity this long, then to stand (robots turn
  /// within about half a second; Susano's choice) ...
  double their_motion_horizon = 0.5;
  /// [m/s] ... and its place grows this uncertain per second ahead ...
  double their_radius_growth = 0.1;
  /// [s] ... for this long, then stays as uncertain (a circle that went on growing over the
  /// 4 s horizon would be 0.4 m wider and push every target within 0.64 m of a standing
  /// opponent away from it: no robot could play a ball or mark next to one; Susano's choice).
  double their_growth_horizon = 1.0;
  /// [m] with MotionConstraints::contest_ball, an opponent whose centre is this close to the
  /// ball is kept at touching distance only (about a robot's width between it and the ball:
  /// the opponents that stand where our robot has to go to play it; Susano's choice).
  double contest_radius = 0.4;
  /// [m/s] a robot slower than this (by the tracker) is predicted to stand: a standing robot's
  /// tracked velocity is noise (a few cm/s), which would move its predicted place from tick to
  /// tick and with it the planner's choice.
  double standing_speed = 0.15;
  /// [s] the same horizon for a robot of ours that navigation does not move.
  double our_motion_horizon = 0.3;
  /// [m] kept between a robot's side and the ball when it must not touch it.
  double ball_margin = 0.03;
  /// [s] the ball is predicted to keep its velocity this long.
  double ball_motion_horizon = 0.5;
  /// [m] kept beyond every distance the rules ask (defense areas, ball in STOP, corridor, half
  /// line): the tracker's noise and the controller's error stay inside it.
  double rule_margin = 0.05;
  /// [m] kept from the walls (or the field lines with FieldBound::kField) beyond the radius.
  double boundary_margin = 0.02;
  /// [s] a team mate planned later in the tick keeps out of this robot's way itself (it sees
  /// this robot's new path); its last path counts only for collisions sooner than this, so that
  /// two robots do not both swerve for a meeting that one of them will avoid. About the
  /// planner's urgent collision time.
  double later_team_mate_relevance = 1.0;
  /// [s] a team mate's path older than this is not its plan any more (about three ticks); it is
  /// then predicted like a robot navigation does not move.
  double path_stale_time = 0.05;
};

/// Every parameter of navigation.
struct NavigationParams {
  MotionControlParams motion;
  PathPlannerParams planner;
  ObstacleParams obstacles;
  ApproachParams approach;
  /// Robots per tick whose path search may walk the whole ring (a fresh decision costs about
  /// three times a steady tick's search); the others keep their choice a tick longer. Bounds
  /// the worst tick when many robots are blocked at once.
  int full_searches_per_tick = 1;
};

/// What a strategy asks of one robot for one tick (team frame).
struct MoveRequest {
  Vec2 target = Vec2::Zero();  // [m] where to go
  double orientation = 0.0;    // [rad] heading to turn to on the way
  /// [m/s] the velocity to pass the target with (0: stop there). The plan then brakes towards a
  /// point beyond the target, at which it would stop, so that it passes the target at this
  /// velocity when it comes along it.
  Vec2 arrival_velocity = Vec2::Zero();
  MotionConstraints constraints;  // the rules and tactics' constraints
};

/// What navigation did with one robot in its last plan (annotations, tests).
struct NavigationResult {
  bool valid = false;          // a plan was made this tick
  MotionCommand command;       // what the robot was told (team frame)
  MotionState start;           // the state the plan started from
  Path path;                   // the plan, from start.time
  Vec2 target = Vec2::Zero();  // [m] the target after moving it out of forbidden places
  CollisionCheck collision;    // the plan's first collision within the horizon, if any
  CollisionCheck direct;       // the straight path's first collision (why it detours)
  int candidates = 0;          // paths evaluated
  bool kept = false;           // the previous choice of path won again
  bool searched_all = false;   // the whole ring of sub-destinations was tried
  double cost = 0.0;           // [s] the plan's cost (duration and penalties)
  int dropped_obstacles = 0;   // obstacles that did not fit the set (should be 0)
};

/// Navigation of our robots. Owns per-robot state (commands sent, the last path, the choice of
/// detour); allocation-free after construction.
class Navigator {
 public:
  explicit Navigator(const RobotSpecs& specs = {}, const NavigationParams& params = {});

  /// Starts a tick: `world` must stay valid until the tick's last move(). Paths of the last tick
  /// become this tick's obstacles until the robots are planned again.
  void begin_tick(const WorldState& world);

  /// Plans robot `id` of ours and returns its command (zero if `id` is not in the world).
  MotionCommand move(std::uint32_t id, const MoveRequest& request);

  /// Brakes robot `id` to rest as hard as it can (HALT); other robots avoid where it stops.
  MotionCommand stop(std::uint32_t id);

  /// The last plan of robot `id` (valid only when planned this tick).
  const NavigationResult& result(std::uint32_t id) const;
  /// The obstacles of the last move() (tests, annotations).
  const ObstacleSet& obstacles() const { return obstacles_; }
  const NavigationParams& params() const { return params_; }
  /// The approach limits of the last move() (tests, annotations).
  const ApproachLimits& last_approach_limits() const { return approach_; }
  const PathPlanner& planner() const { return planner_; }

 private:
  static constexpr std::size_t kSlots = 16;  // robot ids 0..15

  struct Slot {
    MotionController motion;
    PlannerMemory memory;
    NavigationResult result;
    Path path;                // the last plan
    double path_start = 0.0;  // [s] when it started
    bool has_path = false;
    bool planned_this_tick = false;
    std::array<Vec2, PathPlanner::kMaxSamples> samples{};        // the path on this tick's grid
    std::array<AxisRectangle, ObstacleSet::kMaxChunks> boxes{};  // around them, per stretch
    int rests_from = 0;  // the index from which on the samples are the same (Path::sample)
  };

  const TrackedRobot* find_ours(std::uint32_t id) const;
  void build_obstacles(std::uint32_t self, const MotionConstraints& constraints);
  /// The opponents' obstacles of this tick into theirs_.
  void build_their_obstacles();
  /// `v` [m/s], or zero for a robot predicted to stand (ObstacleParams::standing_speed).
  Vec2 moving_velocity(const Vec2& v) const;
  void keep_path(Slot& slot, const Path& path, double start);
  /// The boxes around the slot's samples, which rest from index `rests_from` on (Path::sample).
  void box_samples(Slot& slot, int rests_from);
  /// The same for samples copied from the planner's last plan (move()).
  void box_samples(Slot& slot) { box_samples(slot, planner_.samples_rest_from()); }

  RobotSpecs specs_;
  NavigationParams params_;
  PathPlanner planner_;
  std::array<Slot, kSlots> slots_;
  ObstacleSet obstacles_;
  ObstacleSet theirs_;  // the opponents, the same for every robot: built once per tick
  ApproachLimits approach_;
  // Where the opponents' block starts in obstacles_ as the last build of this tick left it (-1:
  // none), and which of its entries are plain copies of theirs_: the next robot has as many
  // team mates before them, so that those entries are already in place.
  int theirs_block_ = -1;
  std::array<bool, ObstacleSet::kCapacity> theirs_in_place_{};
  std::array<double, PathPlanner::kMaxSamples> times_{};    // [s] for sampling kept paths
  std::array<double, PathPlanner::kMaxSamples> scratch_{};  // for Path::sample
  const WorldState* world_ = nullptr;
  double grid_start_ = 0.0;  // [s] time of grid sample 0 this tick
  int full_searches_ = 0;    // this tick's
  NavigationResult empty_;
};

}  // namespace susano::ai
