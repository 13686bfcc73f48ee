// Navigation in lock-step with the simulator (through its vision and a test-only detection
// adapter): arrival without overshoot, 11 robots crossing through 11 standing opponents without
// contact, STOP's speed and ball distance, stability of the chosen paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "ai/navigation/navigation_geometry.h"
#include "ai/navigation/navigator.h"
#include "lockstep.h"

namespace susano::ai {
namespace {

using testing::Lockstep;
using testing::LockstepSetup;

/// Smallest distance [m] between two robot centres on the field now.
double min_robot_distance(const sim::Simulator& sim) {
  double best = std::numeric_limits<double>::infinity();
  const auto robots = sim.robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      best = std::min(best, (robots[i].position - robots[j].position).norm());
    }
  }
  return best;
}

std::optional<sim::RobotState> truth(const sim::Simulator& sim, std::uint32_t id) {
  return sim.robot(RobotId{TeamColor::kBlue, id});
}

/// Counts how often the heading of a robot's path (towards where it will be `ahead` seconds
/// later) turns by more than `jump` in one tick, how often such a turn is undone by an opposite
/// one within `window` ticks (back and forth), and the longest run of such alternating turns
/// (an oscillation is three or more: back, forth and back again).
class HeadingFlips {
 public:
  static constexpr double kAhead = 0.3;     // [s]
  static constexpr double kJump = 0.5;      // [rad] about 30 degrees in one tick
  static constexpr int kWindow = 20;        // [ticks] 0.3 s
  static constexpr double kMinSpeed = 0.3;  // [m/s] slower robots turn on the spot legitimately

  void add(const NavigationResult& r, int tick) {
    if (!r.valid || r.start.velocity.norm() < kMinSpeed || r.path.duration() < kAhead) {
      has_last_ = false;
      return;
    }
    const double heading = angle_of(r.path.position(kAhead) - r.start.position);
    if (has_last_) {
      const double turn = angle_difference(heading, last_);
      if (std::abs(turn) > kJump) {
        ++jumps_;
        if (last_jump_tick_ >= 0 && tick - last_jump_tick_ <= kWindow && turn * last_jump_ < 0.0) {
          ++back_and_forth_;
          ++run_;
        } else {
          run_ = 1;
        }
        longest_run_ = std::max(longest_run_, run_);
        last_jump_tick_ = tick;
        last_jump_ = turn;
      }
    }
    last_ = heading;
    has_last_ = true;
  }
  int jumps() const { return jumps_; }
  int back_and_forth() const { return back_and_forth_; }
  int longest_run() const { return longest_run_; }

 private:
  double last_ = 0.0;
  bool has_last_ = false;
  int jumps_ = 0;
  int back_and_forth_ = 0;
  int run_ = 0;
  int longest_run_ = 0;
  int last_jump_tick_ = -1;
  double last_jump_ = 0.0;
};

/// A robot sent 4 m along x; `dither` [m/s]: commands along the way smaller than this may
/// change sign (vision noise at the target).
void four_metres(const LockstepSetup& setup, double dither) {
  Lockstep run(setup);
  const Vec2 start(-2.0, -1.0);
  const Vec2 target(2.0, -1.0);
  run.place_robot(TeamColor::kBlue, 3, start, 0.0);
  run.place_ball(Vec2(0.0, 3.0));
  Navigator nav(run.specs());
  MoveRequest request;
  request.target = target;
  request.orientation = kPi / 2.0;
  const Vec2 along = (target - start).normalized();
  double overshoot = -1.0;
  double max_speed = 0.0;
  int zero_crossings = 0;
  double last_command_along = 0.0;
  double arrived_at = -1.0;
  const double duration = 5.0;
  while (run.time() < duration) {
    run.tick([&](const WorldState& world, std::vector<RobotCommand>& out) {
      nav.begin_tick(world);
      const MotionCommand c = nav.move(3, request);
      out.push_back(to_robot_command(3, c, run.frame()));
      const double command_along = c.velocity.dot(along);
      // The command along the way may fall to zero, but must not swing back and forth.
      if (command_along * last_command_along < 0.0 && std::abs(command_along) > dither) {
        ++zero_crossings;
      }
      if (std::abs(command_along) > dither) last_command_along = command_along;
    });
    const auto r = truth(run.sim(), 3);
    ASSERT_TRUE(r.has_value());
    overshoot = std::max(overshoot, (r->position - target).dot(along));
    max_speed = std::max(max_speed, r->velocity.norm());
    if (arrived_at < 0.0 && (r->position - target).norm() < 0.02 && r->velocity.norm() < 0.05) {
      arrived_at = run.time();
    }
  }
  const auto r = truth(run.sim(), 3);
  const double error = (r->position - target).norm();
  std::printf(
      "4 m: arrived (2 cm, < 5 cm/s) at %.3f s, final error %.2f mm, overshoot %.2f mm, "
      "top speed %.3f m/s, heading error %.4f rad\n",
      arrived_at, error * 1e3, overshoot * 1e3, max_speed,
      angle_difference(kPi / 2.0, r->orientation));
  EXPECT_LT(error, 0.02);
  EXPECT_LE(overshoot, 0.02);
  EXPECT_GT(arrived_at, 0.0);
  // Bang-bang time at the planning limits (2.7 m/s^2 up for 1.11 s, 0.47 s at 3 m/s, 4.8 down
  // for 0.63 s): 2.20 s; allow for the vision delay and the final creep.
  EXPECT_LT(arrived_at, 2.6);
  EXPECT_LE(zero_crossings, 0);
  EXPECT_LT(std::abs(angle_difference(kPi / 2.0, r->orientation)), 0.02);
  EXPECT_LT(r->velocity.norm(), 0.01);
}

TEST(NavigationLockstep, FourMetresStopWithinTwoCentimetresWithoutOvershoot) {
  four_metres(LockstepSetup{}, 0.01);
}

TEST(NavigationLockstep, FourMetresWithRealisticVision) {
  LockstepSetup setup;
  setup.realism = sim::realism_presets::realistic().vision;
  setup.tracking.window = 4;
  // Near the target, 1.3 mm of noise makes commands of a few cm/s either way until the robot
  // holds: no swing above 5 cm/s.
  four_metres(setup, 0.05);
}

/// What a crossing run measured.
struct CrossingResult {
  std::uint64_t state_hash = 0;  // the simulator's state at the end (determinism)
  int collisions = 0;            // simulator contact events between robots
  double min_distance = 1e9;     // [m] smallest centre distance of any two robots
  int arrived = 0;               // robots within 2 cm of their target at the end
  double last_arrival = 0.0;     // [s] when the last robot arrived (2 cm)
  double worst_error = 0.0;      // [m] largest final distance to a target
  double worst_overshoot = 0.0;  // [m] past a target, along the way the robot came in
  double worst_drift = 0.0;      // [m] furthest from its target once at rest there
  int heading_jumps = 0;         // path heading turns above 30 degrees in one tick
  int back_and_forth = 0;        // such turns undone within 0.3 s
  int longest_swing = 0;         // most alternating turns of one robot in a row
  int max_candidates = 0;        // paths evaluated for one robot in one tick
};

/// 11 robots on a line at x = -3.5 cross the Division A field to the mirrored points (every
/// path passes near the centre) through 11 opponents standing in three rows.
CrossingResult run_crossing(const sim::VisionRealism& realism, int window, double duration,
                            std::uint64_t seed = 1) {
  LockstepSetup setup;
  setup.seed = seed;
  setup.realism = realism;
  setup.tracking.window = window;
  Lockstep run(setup);
  constexpr int kRobots = 11;
  std::vector<Vec2> targets;
  for (int i = 0; i < kRobots; ++i) {
    const Vec2 start(-3.5, -4.0 + 0.8 * i);
    run.place_robot(TeamColor::kBlue, static_cast<std::uint32_t>(i), start, 0.0);
    targets.push_back(-start);
  }
  const std::vector<Vec2> opponents = {{-1.5, -2.4}, {-1.5, 0.0}, {-1.5, 2.4}, {0.0, -3.3},
                                       {0.0, -1.1},  {0.0, 1.1},  {0.0, 3.3},  {1.5, -2.4},
                                       {1.5, 0.0},   {1.5, 2.4},  {0.6, 0.0}};
  for (std::size_t j = 0; j < opponents.size(); ++j) {
    run.place_robot(TeamColor::kYellow, static_cast<std::uint32_t>(j), opponents[j], kPi);
  }
  run.place_ball(Vec2(0.0, 4.2));

  Navigator nav(run.specs());
  std::vector<HeadingFlips> flips(kRobots);
  std::vector<double> arrival(kRobots, -1.0);
  std::vector<bool> reached(kRobots, false);
  // The direction a robot comes in from, when it first gets within kApproach of its target.
  constexpr double kApproach = 0.3;  // [m]
  std::vector<std::optional<Vec2>> approach(kRobots);
  CrossingResult result;
  int tick = 0;
  while (run.time() < duration) {
    run.tick([&](const WorldState& world, std::vector<RobotCommand>& out) {
      nav.begin_tick(world);
      for (int i = 0; i < kRobots; ++i) {
        MoveRequest request;
        request.target = targets[static_cast<std::size_t>(i)];
        request.orientation = 0.0;
        const auto id = static_cast<std::uint32_t>(i);
        out.push_back(to_robot_command(id, nav.move(id, request), run.frame()));
        flips[static_cast<std::size_t>(i)].add(nav.result(id), tick);
        result.max_candidates = std::max(result.max_candidates, nav.result(id).candidates);
      }
    });
    ++tick;
    for (const sim::SimEvent& e : run.events()) {
      if (e.type != sim::SimEventType::kRobotCollision) continue;
      ++result.collisions;
      std::printf("  contact at %.3f s: %s %u - %s %u, %.2f m/s\n", e.time,
                  e.robot.team == TeamColor::kBlue ? "blue" : "yellow", e.robot.id,
                  e.other.team == TeamColor::kBlue ? "blue" : "yellow", e.other.id, e.speed);
    }
    result.min_distance = std::min(result.min_distance, min_robot_distance(run.sim()));
    for (int i = 0; i < kRobots; ++i) {
      const auto r = truth(run.sim(), static_cast<std::uint32_t>(i));
      const Vec2& target = targets[static_cast<std::size_t>(i)];
      const double distance = (r->position - target).norm();
      auto& in = approach[static_cast<std::size_t>(i)];
      if (!in && distance < kApproach) in = (target - r->position).normalized();
      if (in)
        result.worst_overshoot = std::max(result.worst_overshoot, (r->position - target).dot(*in));
      const bool there = distance < 0.02;
      if (distance < 0.005 && r->velocity.norm() < 0.05)
        reached[static_cast<std::size_t>(i)] = true;
      // Once there, a robot stays: nothing passes through the targets.
      if (reached[static_cast<std::size_t>(i)]) {
        result.worst_drift = std::max(result.worst_drift, distance);
      }
      if (there && arrival[static_cast<std::size_t>(i)] < 0.0) {
        arrival[static_cast<std::size_t>(i)] = run.time();
      }
      if (!there) arrival[static_cast<std::size_t>(i)] = -1.0;
    }
  }
  for (int i = 0; i < kRobots; ++i) {
    const auto r = truth(run.sim(), static_cast<std::uint32_t>(i));
    const double error = (r->position - targets[static_cast<std::size_t>(i)]).norm();
    result.worst_error = std::max(result.worst_error, error);
    if (arrival[static_cast<std::size_t>(i)] >= 0.0) {
      ++result.arrived;
      result.last_arrival = std::max(result.last_arrival, arrival[static_cast<std::size_t>(i)]);
    }
    result.heading_jumps += flips[static_cast<std::size_t>(i)].jumps();
    result.back_and_forth += flips[static_cast<std::size_t>(i)].back_and_forth();
    result.longest_swing =
        std::max(result.longest_swing, flips[static_cast<std::size_t>(i)].longest_run());
  }
  std::printf(
      "crossing: %d contacts, closest centres %.3f m, %d/%d arrived (last at %.2f s), "
      "worst final error %.1f mm, overshoot %.1f mm, drift after arrival %.1f mm, %d heading "
      "jumps, %d back and forth, "
      "longest swing %d, at most %d paths per robot and tick\n",
      result.collisions, result.min_distance, result.arrived, kRobots, result.last_arrival,
      result.worst_error * 1e3, result.worst_overshoot * 1e3, result.worst_drift * 1e3,
      result.heading_jumps, result.back_and_forth, result.longest_swing, result.max_candidates);
  result.state_hash = run.sim().state_hash();
  return result;
}

TEST(NavigationLockstep, ElevenRobotsCrossThroughStandingOpponentsWithoutContact) {
  const CrossingResult r = run_crossing(sim::realism_presets::none().vision, 2, 12.0);
  EXPECT_EQ(r.collisions, 0);
  // Two robot radii (0.18 m) is contact.
  EXPECT_GT(r.min_distance, 0.19);
  EXPECT_EQ(r.arrived, 11);
  EXPECT_LT(r.worst_error, 0.02);
  EXPECT_LE(r.worst_overshoot, 0.02);
  EXPECT_LE(r.worst_drift, 0.02);
  EXPECT_LE(r.back_and_forth, 1);
  // A straight path from (-3.5, -4) to (3.5, 4) takes 3.4 s at the planning limits.
  EXPECT_LT(r.last_arrival, 6.0);
}

TEST(NavigationLockstep, ElevenRobotsCrossWithRealisticVision) {
  // Noise (1.3 mm, 0.01 rad), 2 % missed robot detections and the same 35 ms delay; the test
  // adapter averages over four detections.
  const CrossingResult r = run_crossing(sim::realism_presets::realistic().vision, 4, 12.0);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.min_distance, 0.19);
  EXPECT_EQ(r.arrived, 11);
  EXPECT_LT(r.worst_error, 0.02);
  EXPECT_LE(r.worst_overshoot, 0.02);
  EXPECT_LE(r.worst_drift, 0.02);
  EXPECT_LE(r.back_and_forth, 1);
}

TEST(NavigationLockstep, TheSameRunTwiceEndsTheSameBitForBit) {
  const sim::VisionRealism realism = sim::realism_presets::realistic().vision;
  const CrossingResult a = run_crossing(realism, 4, 2.0, 7);
  const CrossingResult b = run_crossing(realism, 4, 2.0, 7);
  EXPECT_EQ(a.state_hash, b.state_hash);
  // Another seed draws other noise, and navigation follows it.
  EXPECT_NE(a.state_hash, run_crossing(realism, 4, 2.0, 8).state_hash);
}

TEST(NavigationLockstep, ElevenRobotsCrossWithRealisticVisionOverSeeds) {
  // Other draws of the noise and the missed detections: the same results.
  for (std::uint64_t seed = 2; seed <= 4; ++seed) {
    const CrossingResult r = run_crossing(sim::realism_presets::realistic().vision, 4, 12.0, seed);
    EXPECT_EQ(r.collisions, 0) << "seed " << seed;
    EXPECT_GT(r.min_distance, 0.19) << "seed " << seed;
    EXPECT_EQ(r.arrived, 11) << "seed " << seed;
    EXPECT_LE(r.longest_swing, 2) << "seed " << seed;
  }
}

TEST(NavigationLockstep, StopKeepsSpeedBallAndDefenseAreaDistances) {
  // STOP in Division A: 11 robots around a ball near the opponent's defense area, two of them
  // inside the 0.5 m circle, each sent across the ball (one target too close to the defense
  // area: navigation moves it out).
  Lockstep run(LockstepSetup{});
  const Vec2 ball(3.0, 1.0);
  run.place_ball(ball);
  const std::vector<Vec2> starts = {{3.3, 1.0},  {2.8, 1.25}, {2.0, 1.0}, {3.0, 2.2},
                                    {3.0, -0.3}, {2.2, 2.0},  {2.2, 0.0}, {3.8, 2.0},
                                    {3.8, 0.0},  {1.5, 2.5},  {1.5, -0.5}};
  const std::vector<Vec2> wanted = {{1.8, 1.3}, {3.3, -0.3}, {3.5, 2.1}, {2.9, -0.4},
                                    {3.0, 2.4}, {3.7, 0.0},  {3.6, 2.0}, {2.0, 0.2},
                                    {2.1, 2.1}, {3.9, -0.9}, {4.0, 2.3}};
  const int kRobots = static_cast<int>(starts.size());
  for (int i = 0; i < kRobots; ++i) {
    run.place_robot(TeamColor::kBlue, static_cast<std::uint32_t>(i),
                    starts[static_cast<std::size_t>(i)], 0.0);
  }
  for (std::uint32_t j = 0; j < 6; ++j) {
    run.place_robot(TeamColor::kYellow, j, Vec2(0.5 + 0.4 * j, -2.0 + 0.2 * j), kPi);
  }

  Navigator nav(run.specs());
  const FieldGeometry field = run.config().geometry;
  const double radius = run.specs().radius;
  const RuleDistances rules;
  double max_speed = 0.0;
  double min_ball_distance = 1e9;  // robot side to ball centre, after the grace period
  double min_area_distance = 1e9;  // robot side to the opponent's defense area, after it
  int collisions = 0;
  constexpr double kGrace = 2.0;  // [s] rules 5.1.2: time to slow down and leave
  while (run.time() < 8.0) {
    run.tick([&](const WorldState& world, std::vector<RobotCommand>& out) {
      nav.begin_tick(world);
      for (int i = 0; i < kRobots; ++i) {
        MoveRequest request;
        request.target = wanted[static_cast<std::size_t>(i)];
        request.orientation = angle_of(ball - request.target);
        request.constraints = rule_constraints(GameSituation::kStop, false, world);
        const auto id = static_cast<std::uint32_t>(i);
        out.push_back(to_robot_command(id, nav.move(id, request), run.frame()));
      }
    });
    for (const sim::SimEvent& e : run.events()) {
      if (e.type != sim::SimEventType::kRobotCollision) continue;
      ++collisions;
      std::printf("  contact at %.3f s: %s %u - %s %u, %.2f m/s\n", e.time,
                  e.robot.team == TeamColor::kBlue ? "blue" : "yellow", e.robot.id,
                  e.other.team == TeamColor::kBlue ? "blue" : "yellow", e.other.id, e.speed);
    }
    for (const sim::RobotState& r : run.sim().robots()) {
      if (r.id.team != TeamColor::kBlue) continue;
      max_speed = std::max(max_speed, r.velocity.norm());
      if (run.time() < kGrace) continue;
      min_ball_distance =
          std::min(min_ball_distance, (r.position - run.sim().ball().position).norm() - radius);
      min_area_distance =
          std::min(min_area_distance, defense_area(field, 1).signed_distance(r.position) - radius);
    }
  }
  int arrived = 0;
  for (int i = 0; i < kRobots; ++i) {
    const auto r = truth(run.sim(), static_cast<std::uint32_t>(i));
    arrived += (r->position - nav.result(static_cast<std::uint32_t>(i)).target).norm() < 0.02;
  }
  std::printf(
      "stop: top speed %.3f m/s, closest to the ball %.3f m, to the defense area %.3f m, "
      "%d contacts, %d/%d at their (moved) targets\n",
      max_speed, min_ball_distance, min_area_distance, collisions, arrived, kRobots);
  EXPECT_LT(max_speed, rules.stop_max_speed);
  EXPECT_GE(min_ball_distance, rules.stop_ball_distance);
  EXPECT_GE(min_area_distance, rules.defense_area_distance);
  EXPECT_EQ(collisions, 0);
  EXPECT_EQ(arrived, kRobots);
}

}  // namespace
}  // namespace susano::ai
