// Navigation cost: one robot's path search among 21 other robots (10 team mates with planned
// paths, 11 opponents) with its straight path blocked, as a fresh decision (the whole candidate
// set) and as the steady state that follows (the previous choice and a part of the ring); and a
// whole navigation tick of 11 robots crossing the Division A field through 11 standing opponents,
// with the robots moved by the onboard-controller model (no simulator), with its 99th percentile.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <vector>

#include "ai/navigation/navigator.h"
#include "ai/navigation/path_planner.h"
#include "ai/navigation/robot_model.h"

namespace susano::ai {
namespace {

constexpr int kRobots = 11;
constexpr double kTick = 0.015;        // [s] AI tick (66.7 Hz)
constexpr double kModelStep = 0.005;   // [s] physics step of the robot model
constexpr double kCrossingTime = 8.0;  // [s] before the targets swap back

/// Opponents standing in three rows across the middle (as the lock-step crossing test).
const std::vector<Vec2>& opponents() {
  static const std::vector<Vec2> p = {{-1.5, -2.4}, {-1.5, 0.0}, {-1.5, 2.4}, {0.0, -3.3},
                                      {0.0, -1.1},  {0.0, 1.1},  {0.0, 3.3},  {1.5, -2.4},
                                      {1.5, 0.0},   {1.5, 2.4},  {0.6, 0.0}};
  return p;
}

Vec2 start_of(int i) {
  return {-3.5, -4.0 + 0.8 * i};
}

/// Our robots cross to the mirrored points and back; navigation's commands move them through
/// the onboard-controller model.
class Crossing {
 public:
  Crossing() : nav_(RobotSpecs{}) {
    world_.field = FieldGeometry::division_a();
    world_.ball.position = Vec2(0.0, 4.2);
    for (int i = 0; i < kRobots; ++i) {
      TrackedRobot r;
      r.id = static_cast<std::uint32_t>(i);
      r.ours = true;
      r.position = start_of(i);
      world_.ours.push_back(r);
      targets_.push_back(-start_of(i));
    }
    for (std::size_t j = 0; j < opponents().size(); ++j) {
      TrackedRobot r;
      r.id = static_cast<std::uint32_t>(j);
      r.position = opponents()[j];
      r.orientation = kPi;
      world_.theirs.push_back(r);
    }
    commands_.resize(kRobots);
  }

  /// One tick: plan every robot, then move them for a tick. Returns the paths checked.
  int tick() {
    nav_.begin_tick(world_);
    int paths = 0;
    for (int i = 0; i < kRobots; ++i) {
      MoveRequest request;
      request.target = targets_[static_cast<std::size_t>(i)];
      commands_[static_cast<std::size_t>(i)] = nav_.move(static_cast<std::uint32_t>(i), request);
      paths += nav_.result(static_cast<std::uint32_t>(i)).candidates;
    }
    const RobotLimits limits;
    for (int i = 0; i < kRobots; ++i) {
      TrackedRobot& r = world_.ours[static_cast<std::size_t>(i)];
      for (double t = 0.0; t < kTick - 1e-9; t += kModelStep) {
        const Vec2 v = follow_velocity(r.velocity, commands_[static_cast<std::size_t>(i)].velocity,
                                       limits, kModelStep);
        r.position += 0.5 * (r.velocity + v) * kModelStep;
        r.velocity = v;
      }
    }
    world_.time += kTick;
    if (world_.time - swapped_ > kCrossingTime) {
      swapped_ = world_.time;
      for (Vec2& t : targets_) t = -t;
    }
    return paths;
  }

  Navigator& navigator() { return nav_; }
  const WorldState& world() const { return world_; }

 private:
  Navigator nav_;
  WorldState world_;
  std::vector<Vec2> targets_;
  std::vector<MotionCommand> commands_;
  double swapped_ = 0.0;
};

/// The obstacles of robot 5 one second into the crossing (its straight path runs into the
/// opponents in the middle), on the planner's grid: 10 team mates by their planned paths, 11
/// opponents, the defense areas and the field.
struct BlockedScene {
  BlockedScene() {
    for (int k = 0; k < 66; ++k) crossing.tick();  // 1 s
    Navigator& nav = crossing.navigator();
    nav.begin_tick(crossing.world());
    for (int i = 0; i < kRobots; ++i) {
      if (i == kPlanned) continue;
      MoveRequest request;
      request.target = -start_of(i);
      nav.move(static_cast<std::uint32_t>(i), request);
    }
    MoveRequest request;
    request.target = -start_of(kPlanned);
    nav.move(kPlanned, request);
    obstacles = nav.obstacles();  // the planned robot's, built last
    const NavigationResult& r = nav.result(kPlanned);
    position = r.start.position;
    velocity = r.start.velocity;
    target = r.target;
  }
  static constexpr std::uint32_t kPlanned = 5;
  Crossing crossing;
  ObstacleSet obstacles;
  Vec2 position, velocity, target;
};

void plan_one_robot(benchmark::State& state, bool fresh) {
  BlockedScene scene;
  PathPlanner planner;
  const BangBangLimits limits = planning_limits(RobotLimits{}, MotionControlParams{}, 1e9);
  const double brake = emergency_brake(RobotLimits{}, MotionControlParams{});
  PlannerMemory memory;
  int candidates = 0;
  bool collides = false;
  for (auto _ : state) {
    if (fresh) memory = PlannerMemory{};
    const PathPlan plan = planner.plan(scene.position, scene.velocity, scene.target, limits, brake,
                                       scene.obstacles, memory);
    candidates = plan.candidates;
    collides = plan.direct.collides();
    benchmark::DoNotOptimize(plan.cost);
  }
  state.counters["obstacles"] = scene.obstacles.size();
  state.counters["paths"] = candidates;
  state.counters["straight_blocked"] = collides ? 1 : 0;
}

void BM_PlanOneRobotAmong21_FreshDecision(benchmark::State& state) {
  plan_one_robot(state, true);
}
BENCHMARK(BM_PlanOneRobotAmong21_FreshDecision)->Unit(benchmark::kMicrosecond);

void BM_PlanOneRobotAmong21_KeepingItsChoice(benchmark::State& state) {
  plan_one_robot(state, false);
}
BENCHMARK(BM_PlanOneRobotAmong21_KeepingItsChoice)->Unit(benchmark::kMicrosecond);

void BM_PlanOneRobot_StraightPathFree(benchmark::State& state) {
  // A corner of the field away from everyone, among the 11 standing opponents and the areas.
  PathPlanner planner;
  ObstacleSet obstacles(planner.grid());
  for (std::size_t j = 0; j < opponents().size(); ++j) {
    obstacles.add(make_moving_circle(ObstacleSource::kTheirRobot, static_cast<std::uint32_t>(j),
                                     opponents()[j], Vec2::Zero(), 0.24, 0.5, 0.1, planner.grid()));
  }
  const FieldGeometry field = FieldGeometry::division_a();
  obstacles.add(make_rectangle(ObstacleSource::kOwnDefenseArea, defense_area(field, -1), 0.14));
  obstacles.add(make_rectangle(ObstacleSource::kOpponentDefenseArea, defense_area(field, 1), 0.14));
  obstacles.add(make_outside_rectangle(ObstacleSource::kFieldBoundary, carpet_area(field), 0.11));
  const BangBangLimits limits = planning_limits(RobotLimits{}, MotionControlParams{}, 1e9);
  PlannerMemory memory;
  int candidates = 0;
  bool collides = false;
  for (auto _ : state) {
    const PathPlan plan = planner.plan(Vec2(-4.0, -4.0), Vec2::Zero(), Vec2(-2.5, -3.5), limits,
                                       0.0, obstacles, memory);
    candidates = plan.candidates;
    collides = plan.direct.collides();
    benchmark::DoNotOptimize(plan.cost);
  }
  state.counters["obstacles"] = obstacles.size();
  state.counters["paths"] = candidates;
  state.counters["straight_blocked"] = collides ? 1 : 0;
}
BENCHMARK(BM_PlanOneRobot_StraightPathFree)->Unit(benchmark::kMicrosecond);

void BM_Trajectory2D_FromMotion(benchmark::State& state) {
  const BangBangLimits limits = planning_limits(RobotLimits{}, MotionControlParams{}, 1e9);
  const double brake = emergency_brake(RobotLimits{}, MotionControlParams{});
  double x = 0.0;
  for (auto _ : state) {
    x += 1e-6;
    const Trajectory2D t =
        Trajectory2D::plan(Vec2(x, 0.0), Vec2(1.5, -1.0), Vec2(3.0, 2.0), limits, brake);
    benchmark::DoNotOptimize(t.duration());
  }
}
BENCHMARK(BM_Trajectory2D_FromMotion)->Unit(benchmark::kNanosecond);

void BM_FirstCollisionAmong26(benchmark::State& state) {
  BlockedScene scene;
  const CollisionGrid& grid = scene.obstacles.grid();
  const BangBangLimits limits = planning_limits(RobotLimits{}, MotionControlParams{}, 1e9);
  // A free path: sideways away from the crowd.
  const Path path = Path::direct(
      Trajectory2D::plan(scene.position, scene.velocity, scene.position + Vec2(-0.8, 0.0), limits));
  std::vector<Vec2> samples(static_cast<std::size_t>(grid.count));
  for (int k = 0; k < grid.count; ++k)
    samples[static_cast<std::size_t>(k)] = path.position(grid.time(k));
  int hit = 0;
  for (auto _ : state) {
    const CollisionCheck c = first_collision(samples, scene.obstacles, CollisionCheckParams{});
    hit = c.obstacle;
    benchmark::DoNotOptimize(c.time);
  }
  state.counters["hit"] = hit;
}
BENCHMARK(BM_FirstCollisionAmong26)->Unit(benchmark::kNanosecond);

/// This thread's CPU time [us]: per-tick figures that a loaded machine does not inflate by
/// preemption.
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

/// Whole ticks of the crossing, cycling back and forth; reports the mean (Google Benchmark's
/// time) and, from per-tick CPU time, the 99th percentile and the worst tick.
void BM_NavigationTick_11Robots_DivisionA(benchmark::State& state) {
  Crossing crossing;
  std::vector<double> ticks;
  ticks.reserve(1 << 20);
  double paths = 0.0;
  int most_paths = 0;
  for (auto _ : state) {
    const double begin = thread_cpu_us();
    const int n = crossing.tick();
    const double end = thread_cpu_us();
    if (ticks.size() < ticks.capacity()) ticks.push_back(end - begin);
    paths += n;
    most_paths = std::max(most_paths, n);
  }
  state.counters["paths_per_tick"] =
      paths / static_cast<double>(std::max<std::size_t>(1, ticks.size()));
  state.counters["most_paths"] = most_paths;
  std::sort(ticks.begin(), ticks.end());
  if (!ticks.empty()) {
    state.counters["p50_cpu_us"] = ticks[ticks.size() / 2];
    state.counters["p99_cpu_us"] = ticks[ticks.size() * 99 / 100];
    state.counters["max_cpu_us"] = ticks.back();
  }
}
BENCHMARK(BM_NavigationTick_11Robots_DivisionA)->Unit(benchmark::kMicrosecond)->Iterations(5000);

}  // namespace
}  // namespace susano::ai

BENCHMARK_MAIN();
