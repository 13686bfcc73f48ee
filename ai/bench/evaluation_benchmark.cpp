// Microseconds per call of the evaluation building blocks in an 11 v 11 Division A scene: the
// open angles and the shot from the ball, one pass rating, the pass sampler, the threat rating,
// and role assignment (costs and the Hungarian) for 11 robots.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ai/evaluation/pass.h"
#include "ai/evaluation/pass_sampler.h"
#include "ai/evaluation/shot.h"
#include "ai/evaluation/threat.h"
#include "ai/roles/role_assignment.h"
#include "ai/roles/time_cost.h"

namespace susano::ai {
namespace {

constexpr int kRobotsPerTeam = 11;

/// A midfield attack: the ball near the centre with our robot 1 on it; both teams spread over
/// the field (a fixed, irregular pattern), opponents moving, their keeper in goal.
WorldState scene() {
  WorldState w;
  w.field = FieldGeometry::division_a();
  w.ball.position = Vec2(0.8, 0.4);
  w.ball.visible = true;
  w.our_keeper = 0;
  w.their_keeper = 0;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    TrackedRobot ours;
    ours.id = static_cast<std::uint32_t>(i);
    ours.ours = true;
    ours.position = Vec2(-4.0 + 0.85 * i, 3.6 * std::sin(1.7 * i + 0.3));
    ours.velocity = Vec2(0.4 * std::cos(i), 0.3 * std::sin(2.0 * i));
    TrackedRobot theirs;
    theirs.id = static_cast<std::uint32_t>(i);
    theirs.position = Vec2(5.0 - 0.8 * i, 3.8 * std::cos(1.3 * i + 0.5));
    theirs.velocity = Vec2(-0.5 * std::sin(i), 0.6 * std::cos(3.0 * i));
    w.ours.push_back(ours);
    w.theirs.push_back(theirs);
  }
  w.ours[0].position = Vec2(-5.8, 0.0);    // our keeper
  w.ours[1].position = Vec2(0.69, 0.4);    // on the ball
  w.theirs[0].position = Vec2(5.85, 0.1);  // their keeper
  return w;
}

const BallModel& model() {
  static const BallModel m;
  return m;
}

void BM_OpenAnglesOfTheGoal(benchmark::State& state) {
  const WorldState w = scene();
  std::vector<Circle> obstacles;
  for (const TrackedRobot& r : w.theirs) obstacles.push_back({r.position, 0.1115});
  for (const TrackedRobot& r : w.ours) obstacles.push_back({r.position, 0.1115});
  const Segment mouth = goal_mouth(w.field, 1, 0.04);
  for (auto _ : state) benchmark::DoNotOptimize(open_angles(w.ball.position, mouth, obstacles));
}
BENCHMARK(BM_OpenAnglesOfTheGoal)->Unit(benchmark::kMicrosecond);

void BM_ShotFromTheBall(benchmark::State& state) {
  const WorldState w = scene();
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluate_shot(w, model(), w.ball.position, 1u));
  }
}
BENCHMARK(BM_ShotFromTheBall)->Unit(benchmark::kMicrosecond);

void BM_RateOnePass(benchmark::State& state) {
  const WorldState w = scene();
  for (auto _ : state) {
    benchmark::DoNotOptimize(rate_pass(w, model(), w.ball.position, w.ours[7].position, &w.ours[7],
                                       PassKind::kStraight));
  }
}
BENCHMARK(BM_RateOnePass)->Unit(benchmark::kMicrosecond);

/// The full search (sample) with its defaults (chips where the straight pass is at risk), or
/// straight passes only.
void BM_PassSampler(benchmark::State& state) {
  const WorldState w = scene();
  PassSamplerParams params;
  params.try_chip = state.range(0) != 0;
  PassSampler sampler(params);
  for (auto _ : state) benchmark::DoNotOptimize(sampler.sample(w, model(), 1u));
  state.counters["ratings"] = sampler.ratings();
}
BENCHMARK(BM_PassSampler)->Arg(1)->Arg(0)->ArgName("chip")->Unit(benchmark::kMicrosecond);

/// One tick of the search spread over ticks (update), in its steady state.
void BM_PassSamplerUpdate(benchmark::State& state) {
  const WorldState w = scene();
  PassSampler sampler;
  for (int i = 0; i < 8; ++i) (void)sampler.update(w, model(), 1u);
  for (auto _ : state) benchmark::DoNotOptimize(sampler.update(w, model(), 1u));
  state.counters["ratings"] = sampler.ratings();
}
BENCHMARK(BM_PassSamplerUpdate)->Unit(benchmark::kMicrosecond);

void BM_ThreatRating(benchmark::State& state) {
  const WorldState w = scene();
  for (auto _ : state) benchmark::DoNotOptimize(rate_threats(w, model()));
}
BENCHMARK(BM_ThreatRating)->Unit(benchmark::kMicrosecond);

/// 11 robots (the keeper fixed), 10 roles in three tiers: time costs (bang_bang_time_2d, 110
/// pairs) and the assignment with its hysteresis.
void BM_RoleAssignment(benchmark::State& state) {
  const WorldState w = scene();
  std::vector<Vec2> targets;
  std::vector<Role> roles;
  for (int j = 0; j < kRobotsPerTeam - 1; ++j) {
    targets.emplace_back(-3.0 + 0.7 * j, 2.5 * std::cos(0.9 * j));
    roles.push_back({static_cast<std::uint32_t>(j), j < 2 ? 0 : (j < 5 ? 1 : 2)});
  }
  std::vector<std::uint32_t> ids;
  for (const TrackedRobot& r : w.ours) ids.push_back(r.id);
  std::vector<double> costs(w.ours.size() * targets.size());
  RoleAssigner assigner;
  const bool with_costs = state.range(0) != 0;
  fill_time_costs(w.ours, targets, RobotLimits{}, costs);
  for (auto _ : state) {
    if (with_costs) fill_time_costs(w.ours, targets, RobotLimits{}, costs);
    benchmark::DoNotOptimize(assigner.assign(ids, w.our_keeper, roles, costs));
  }
}
BENCHMARK(BM_RoleAssignment)->Arg(1)->Arg(0)->ArgName("costs")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace susano::ai
