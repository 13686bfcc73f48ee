// Tests of common/ball_model against hand-computed values (docs/physics.md sections 3-4) and
// against itself (inverse functions, continuity), plus the guards against bad input.
#include "common/ball_model.h"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace susano {
namespace {

constexpr double kTol = 1e-6;  // hand-computed values below carry 8-9 significant digits
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg45 = 0.78539816339744831;  // pi / 4

// erforce_field: A_f = 2.79, A_s = 0.33, k = 0.70, v_stop = 0.01, g = 9.81.

TEST(BallPresets, Values) {
  const BallModelParams f = ball_presets::erforce_field();
  EXPECT_EQ(f.name, "erforce_field");
  EXPECT_DOUBLE_EQ(f.straight.acc_slide, 2.79);
  EXPECT_DOUBLE_EQ(f.straight.acc_roll, 0.33);
  EXPECT_DOUBLE_EQ(f.straight.k_switch, 0.70);
  EXPECT_DOUBLE_EQ(f.chip.damping_xy_first_hop, 0.6);
  EXPECT_DOUBLE_EQ(f.chip.damping_xy_other_hops, 0.6);
  EXPECT_DOUBLE_EQ(f.chip.damping_z, 0.7);
  EXPECT_DOUBLE_EQ(f.stop_speed, 0.01);
  EXPECT_DOUBLE_EQ(f.min_hop_height, 0.01);
  EXPECT_DOUBLE_EQ(f.gravity, 9.81);

  const BallModelParams s = ball_presets::erforce_sim();
  EXPECT_EQ(s.name, "erforce_sim");
  EXPECT_DOUBLE_EQ(s.straight.acc_slide, 3.9);
  EXPECT_DOUBLE_EQ(s.straight.acc_roll, 0.35);
  EXPECT_DOUBLE_EQ(s.straight.k_switch, 0.69);
  EXPECT_DOUBLE_EQ(s.chip.damping_xy_first_hop, 0.71);
  EXPECT_DOUBLE_EQ(s.chip.damping_xy_other_hops, 0.71);
  EXPECT_DOUBLE_EQ(s.chip.damping_z, 0.57);

  const BallModelParams t = ball_presets::tigers();
  EXPECT_EQ(t.name, "tigers");
  EXPECT_DOUBLE_EQ(t.straight.acc_slide, 3.0);
  EXPECT_DOUBLE_EQ(t.straight.acc_roll, 0.26);
  EXPECT_DOUBLE_EQ(t.straight.k_switch, 0.64);
  EXPECT_DOUBLE_EQ(t.chip.damping_xy_first_hop, 0.75);
  EXPECT_DOUBLE_EQ(t.chip.damping_xy_other_hops, 0.95);
  EXPECT_DOUBLE_EQ(t.chip.damping_z, 0.50);

  // The default constructed params are the erforce_field preset.
  const BallModelParams d;
  EXPECT_EQ(d.name, f.name);
  EXPECT_DOUBLE_EQ(d.straight.acc_slide, f.straight.acc_slide);
  EXPECT_DOUBLE_EQ(d.chip.damping_z, f.chip.damping_z);
}

TEST(BallPresets, LookupByName) {
  const auto names = ball_model_preset_names();
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[0], "erforce_field");
  EXPECT_EQ(names[1], "erforce_sim");
  EXPECT_EQ(names[2], "tigers");
  for (const std::string_view name : names) {
    const auto p = ball_model_preset(name);
    ASSERT_TRUE(p) << name;
    EXPECT_EQ(p->name, name);
    EXPECT_FALSE(ball_model_params_problem(*p)) << name;
  }
  EXPECT_FALSE(ball_model_preset("grsim"));
  EXPECT_FALSE(ball_model_preset(""));
}

TEST(BallParams, ProblemsNameTheField) {
  BallModelParams p;
  p.straight.acc_slide = -2.0;
  auto problem = ball_model_params_problem(p);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("straight.acc_slide"), std::string::npos) << *problem;
  EXPECT_THROW(BallModel{p}, std::invalid_argument);

  p = BallModelParams{};
  p.straight.acc_roll = kNaN;
  problem = ball_model_params_problem(p);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("straight.acc_roll"), std::string::npos);

  p = BallModelParams{};
  p.straight.k_switch = 1.5;
  problem = ball_model_params_problem(p);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("k_switch"), std::string::npos);

  p.straight.k_switch = 0.0;  // no rolling phase: rejected
  EXPECT_TRUE(ball_model_params_problem(p));
  p.straight.k_switch = 1.0;  // rolling from the start: fine
  EXPECT_FALSE(ball_model_params_problem(p));

  p = BallModelParams{};
  p.chip.damping_z = -0.1;
  problem = ball_model_params_problem(p);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("chip.damping_z"), std::string::npos);

  p = BallModelParams{};
  p.gravity = 0.0;
  problem = ball_model_params_problem(p);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("gravity"), std::string::npos);

  p = BallModelParams{};
  p.stop_speed = -0.01;
  try {
    BallModel model(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stop_speed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("erforce_field"), std::string::npos) << e.what();
  }
}

TEST(BallPhaseNames, ToString) {
  EXPECT_EQ(to_string(BallPhase::kSliding), "sliding");
  EXPECT_EQ(to_string(BallPhase::kRolling), "rolling");
  EXPECT_EQ(to_string(BallPhase::kFlying), "flying");
  EXPECT_EQ(to_string(BallPhase::kStopped), "stopped");
}

// ---- straight model: hand-computed, v0 = 2 m/s, erforce_field ---------------------------------

TEST(StraightModel, SlidePhase) {
  const BallModel m;
  // t1 = (1 - k) v0 / A_f = 0.3 * 2 / 2.79 = 0.6 / 2.79 = 0.215053763
  EXPECT_NEAR(m.slide_duration(2.0), 0.215053763, kTol);
  // d1 = (1 - k^2) v0^2 / (2 A_f) = 0.51 * 4 / 5.58 = 2.04 / 5.58 = 0.365591398
  EXPECT_NEAR(m.slide_distance(2.0), 0.365591398, kTol);
}

TEST(StraightModel, StopTimeAndDistance) {
  const BallModel m;
  // t_stop = t1 + (k v0 - v_stop) / A_s = 0.215053763 + (1.4 - 0.01) / 0.33
  //        = 0.215053763 + 4.212121212 = 4.427174976
  EXPECT_NEAR(m.stop_time(2.0), 4.427174976, kTol);
  // d_stop = d1 + (k^2 v0^2 - v_stop^2) / (2 A_s) = 0.365591398 + (1.96 - 0.0001) / 0.66
  //        = 0.365591398 + 2.969545455 = 3.335136852
  EXPECT_NEAR(m.stop_distance(2.0), 3.335136852, kTol);
}

TEST(StraightModel, StateWhileSliding) {
  const BallModel m;
  // t = 0.1 < t1: v = 2 - 2.79 * 0.1 = 1.721; d = 2 * 0.1 - 2.79 * 0.01 / 2 = 0.2 - 0.01395
  const StraightBallState s = m.state_at(2.0, 0.1);
  EXPECT_EQ(s.phase, BallPhase::kSliding);
  EXPECT_NEAR(s.speed, 1.721, kTol);
  EXPECT_NEAR(s.distance, 0.18605, kTol);
}

TEST(StraightModel, StateWhileRolling) {
  const BallModel m;
  // t = 1: tr = 1 - 0.215053763 = 0.784946237
  //   v = k v0 - A_s tr = 1.4 - 0.33 * 0.784946237 = 1.4 - 0.259032258 = 1.140967742
  //   d = d1 + 1.4 tr - 0.33 tr^2 / 2 = 0.365591398 + 1.098924731 - 0.101663198 = 1.362852931
  const StraightBallState s = m.state_at(2.0, 1.0);
  EXPECT_EQ(s.phase, BallPhase::kRolling);
  EXPECT_NEAR(s.speed, 1.140967742, kTol);
  EXPECT_NEAR(s.distance, 1.362852931, kTol);
}

TEST(StraightModel, StateAfterStop) {
  const BallModel m;
  for (const double t : {4.427175, 5.0, 100.0, kInf}) {
    const StraightBallState s = m.state_at(2.0, t);
    EXPECT_EQ(s.phase, BallPhase::kStopped) << t;
    EXPECT_DOUBLE_EQ(s.speed, 0.0) << t;
    EXPECT_NEAR(s.distance, 3.335136852, kTol) << t;
  }
  // Just before the stop the ball still rolls at about v_stop.
  const StraightBallState before = m.state_at(2.0, 4.427174976 - 1e-6);
  EXPECT_EQ(before.phase, BallPhase::kRolling);
  EXPECT_NEAR(before.speed, 0.01, 1e-5);
}

TEST(StraightModel, TimeToDistance) {
  const BallModel m;
  // Sliding: 0.2 = 2 t - 1.395 t^2 -> t = (2 - sqrt(4 - 2 * 2.79 * 0.2)) / 2.79
  //   = (2 - sqrt(2.884)) / 2.79 = (2 - 1.698234) / 2.79 = 0.108159721
  EXPECT_NEAR(*m.time_to_distance(2.0, 0.2), 0.108159721, kTol);
  // Rolling: 2.0 - d1 = 1.634408602 = 1.4 tr - 0.165 tr^2
  //   tr = (1.4 - sqrt(1.96 - 0.66 * 1.634408602)) / 0.33 = (1.4 - sqrt(0.881290323)) / 0.33
  //      = (1.4 - 0.938770644) / 0.33 = 1.397664715; t = t1 + tr = 1.612718478
  EXPECT_NEAR(*m.time_to_distance(2.0, 2.0), 1.612718478, kTol);
  EXPECT_DOUBLE_EQ(*m.time_to_distance(2.0, 0.0), 0.0);
  EXPECT_NEAR(*m.time_to_distance(2.0, 3.335136852), 4.427174976, 1e-3);  // at the stop
  EXPECT_FALSE(m.time_to_distance(2.0, 3.34));                            // stops 5 mm short
  EXPECT_FALSE(m.time_to_distance(0.0, 0.1));
}

TEST(StraightModel, RollingOnlyStart) {
  const BallModel m;
  // v0 = 1 rolling: t_stop = (1 - 0.01) / 0.33 = 3.0; d_stop = (1 - 0.0001) / 0.66 = 1.515
  EXPECT_NEAR(m.stop_time(1.0, BallPhase::kRolling), 3.0, kTol);
  EXPECT_NEAR(m.stop_distance(1.0, BallPhase::kRolling), 1.515, kTol);
  // t = 1: v = 1 - 0.33 = 0.67; d = 1 - 0.165 = 0.835
  const StraightBallState s = m.state_at(1.0, 1.0, BallPhase::kRolling);
  EXPECT_EQ(s.phase, BallPhase::kRolling);
  EXPECT_NEAR(s.speed, 0.67, kTol);
  EXPECT_NEAR(s.distance, 0.835, kTol);
  EXPECT_NEAR(*m.time_to_distance(1.0, 0.835, BallPhase::kRolling), 1.0, kTol);
  EXPECT_DOUBLE_EQ(m.deceleration(5.0, 4.9, BallPhase::kRolling), 0.33);
}

TEST(StraightModel, SlowBalls) {
  const BallModel m;
  // At or below stop_speed the ball is stopped from the start.
  for (const double v0 : {0.0, 0.005, 0.01}) {
    EXPECT_DOUBLE_EQ(m.stop_time(v0), 0.0) << v0;
    EXPECT_DOUBLE_EQ(m.stop_distance(v0), 0.0) << v0;
    EXPECT_EQ(m.state_at(v0, 0.0).phase, BallPhase::kStopped) << v0;
    EXPECT_DOUBLE_EQ(m.stop_time(v0, BallPhase::kRolling), 0.0) << v0;
  }
  // k v0 <= v_stop: the ball gets down to v_stop while still sliding. v0 = 0.014 (k v0 = 0.0098):
  //   t_stop = (0.014 - 0.01) / 2.79 = 0.001433692; d_stop = (0.000196 - 0.0001) / 5.58 = 1.7204e-5
  EXPECT_NEAR(m.stop_time(0.014), 0.001433692, 1e-9);
  EXPECT_NEAR(m.stop_distance(0.014), 1.7204301e-5, 1e-11);
  EXPECT_EQ(m.state_at(0.014, 0.001).phase, BallPhase::kSliding);
  // kStopped as start: at rest whatever v0 says.
  EXPECT_EQ(m.state_at(2.0, 1.0, BallPhase::kStopped).phase, BallPhase::kStopped);
  EXPECT_DOUBLE_EQ(m.stop_distance(2.0, BallPhase::kStopped), 0.0);
}

TEST(StraightModel, Deceleration) {
  const BallModel m;
  EXPECT_DOUBLE_EQ(m.deceleration(2.0, 2.0), 2.79);   // just kicked
  EXPECT_DOUBLE_EQ(m.deceleration(2.0, 1.41), 2.79);  // above k v0 = 1.4
  EXPECT_DOUBLE_EQ(m.deceleration(2.0, 1.4), 0.33);   // switched
  EXPECT_DOUBLE_EQ(m.deceleration(2.0, 0.5), 0.33);
  EXPECT_DOUBLE_EQ(m.deceleration(2.0, 0.0), 0.0);  // at rest
  EXPECT_DOUBLE_EQ(m.deceleration(kNaN, kNaN), 0.0);
}

TEST(StraightModel, KickSpeedRollingOnArrival) {
  const BallModel m;
  // d = 3, v_d = 1: v0^2 = (2 d + v_d^2 / A_s) / ((1 - k^2) / A_f + k^2 / A_s)
  //   = (6 + 3.030303030) / (0.182795699 + 1.484848485) = 9.030303030 / 1.667644184 = 5.415006
  //   v0 = 2.327016515; k v0 = 1.63 >= 1, so rolling on arrival holds.
  EXPECT_NEAR(m.kick_speed_for(3.0, 1.0), 2.327016515, kTol);
}

TEST(StraightModel, KickSpeedSlidingOnArrival) {
  const BallModel m;
  // d = 0.5, v_d = 3: the rolling formula gives v0 = 4.12 with k v0 = 2.88 < 3, so the ball
  // still slides on arrival: v0 = sqrt(v_d^2 + 2 A_f d) = sqrt(9 + 2.79) = 3.433656943.
  EXPECT_NEAR(m.kick_speed_for(0.5, 3.0), 3.433656943, kTol);
  // Distance 0: the kick speed is the arrival speed.
  EXPECT_NEAR(m.kick_speed_for(0.0, 2.5), 2.5, kTol);
}

// ---- straight model: consistency --------------------------------------------------------------

TEST(StraightModelConsistency, StateAtTimeToDistanceIsTheDistance) {
  for (const std::string_view name : ball_model_preset_names()) {
    const BallModel m(*ball_model_preset(name));
    for (const double v0 : {0.5, 1.0, 2.0, 4.0, 6.5}) {
      const double d_stop = m.stop_distance(v0);
      constexpr int kSteps = 20;
      for (int i = 0; i <= kSteps; ++i) {
        const double d = d_stop * (static_cast<double>(i) / kSteps);  // exactly d_stop at the end
        const auto t = m.time_to_distance(v0, d);
        ASSERT_TRUE(t) << name << " v0 " << v0 << " d " << d;
        EXPECT_NEAR(m.state_at(v0, *t).distance, d, 1e-9) << name << " v0 " << v0 << " d " << d;
      }
      for (const BallPhase start : {BallPhase::kSliding, BallPhase::kRolling}) {
        const double d = 0.4 * m.stop_distance(v0, start);
        const auto t = m.time_to_distance(v0, d, start);
        ASSERT_TRUE(t);
        EXPECT_NEAR(m.state_at(v0, *t, start).distance, d, 1e-9);
      }
    }
  }
}

TEST(StraightModelConsistency, KickSpeedArrivesWithTheRequestedSpeed) {
  for (const std::string_view name : ball_model_preset_names()) {
    const BallModel m(*ball_model_preset(name));
    for (const double d : {0.1, 0.5, 1.0, 3.0, 6.0}) {
      for (const double v_d : {0.2, 0.5, 1.0, 2.0, 4.0}) {
        const double v0 = m.kick_speed_for(d, v_d);
        const auto t = m.time_to_distance(v0, d);
        ASSERT_TRUE(t) << name << " d " << d << " v_d " << v_d;
        const StraightBallState s = m.state_at(v0, *t);
        EXPECT_NEAR(s.distance, d, 1e-9);
        EXPECT_NEAR(s.speed, v_d, 1e-6) << name << " d " << d << " v_d " << v_d;
      }
    }
  }
}

TEST(StraightModelConsistency, KickSpeedForZeroArrivalStopsThere) {
  const BallModel m;
  // Arrival speed 0 is raised to stop_speed: the ball stops at the distance.
  const double v0 = m.kick_speed_for(2.0, 0.0);
  EXPECT_NEAR(m.stop_distance(v0), 2.0, 1e-9);
}

TEST(StraightModelConsistency, SpeedIsContinuousAtThePhaseSwitch) {
  for (const std::string_view name : ball_model_preset_names()) {
    const BallModel m(*ball_model_preset(name));
    const double v0 = 3.0;
    const double t1 = m.slide_duration(v0);
    const StraightBallState before = m.state_at(v0, t1 - 1e-9);
    const StraightBallState at = m.state_at(v0, t1);
    EXPECT_EQ(before.phase, BallPhase::kSliding);
    EXPECT_EQ(at.phase, BallPhase::kRolling);
    EXPECT_NEAR(before.speed, at.speed, 1e-8);
    EXPECT_NEAR(at.speed, m.params().straight.k_switch * v0, 1e-12);
    EXPECT_NEAR(before.distance, at.distance, 1e-8);
    EXPECT_NEAR(at.distance, m.slide_distance(v0), 1e-12);
  }
}

TEST(StraightModelConsistency, MatchesIntegratingTheDeceleration) {
  // What the simulator does: v -= a(v) dt each 5 ms step, with a from deceleration().
  const BallModel m;
  const double v0 = 4.0;
  const double dt = 1e-4;
  double v = v0;
  double d = 0.0;
  double t = 0.0;
  while (v > m.params().stop_speed) {
    const double a = m.deceleration(v0, v);
    d += v * dt - 0.5 * a * dt * dt;
    v -= a * dt;
    t += dt;
  }
  EXPECT_NEAR(t, m.stop_time(v0), 2e-3);
  EXPECT_NEAR(d, m.stop_distance(v0), 2e-3);
}

// ---- guards ------------------------------------------------------------------------------------

TEST(StraightModelGuards, BadInputsNeverGiveNaN) {
  const BallModel m;
  for (const double bad : {-1.0, kNaN, -kInf, kInf}) {
    EXPECT_DOUBLE_EQ(m.slide_duration(bad), 0.0) << bad;
    EXPECT_DOUBLE_EQ(m.slide_distance(bad), 0.0) << bad;
    EXPECT_DOUBLE_EQ(m.stop_time(bad), 0.0) << bad;
    EXPECT_DOUBLE_EQ(m.stop_distance(bad), 0.0) << bad;
    const StraightBallState s = m.state_at(bad, 1.0);
    EXPECT_EQ(s.phase, BallPhase::kStopped);
    EXPECT_DOUBLE_EQ(s.distance, 0.0);
  }
  // Negative or NaN time counts as 0.
  for (const double t : {-1.0, kNaN}) {
    const StraightBallState s = m.state_at(2.0, t);
    EXPECT_DOUBLE_EQ(s.distance, 0.0);
    EXPECT_DOUBLE_EQ(s.speed, 2.0);
    EXPECT_EQ(s.phase, BallPhase::kSliding);
  }
  EXPECT_DOUBLE_EQ(*m.time_to_distance(2.0, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(*m.time_to_distance(2.0, kNaN), 0.0);
  EXPECT_FALSE(m.time_to_distance(2.0, kInf));
  for (const double bad : {-1.0, kNaN}) {
    const double v = m.kick_speed_for(bad, bad);
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.0);
  }
  EXPECT_FALSE(std::isnan(m.kick_speed_for(kInf, 1.0)));
}

// ---- chip model ---------------------------------------------------------------------------------

TEST(ChipModel, FirstTouchdownAt45DegreesIsVSquaredOverG) {
  const BallModel m;
  // v^2 sin(90 deg) / g = 9 / 9.81 = 0.917431193
  EXPECT_NEAR(m.chip_first_touchdown(3.0, kDeg45), 0.917431193, kTol);
  // 30 degrees: 9 sin(60 deg) / 9.81 = 9 * 0.866025404 / 9.81 = 0.794518719
  EXPECT_NEAR(m.chip_first_touchdown(3.0, 0.52359877559829882), 0.794518719, kTol);
  EXPECT_DOUBLE_EQ(m.chip_first_touchdown(3.0, 0.0), 0.0);
}

TEST(ChipModel, SpeedForDistance) {
  const BallModel m;
  // ER-Force's 3 m chip limit: sqrt(3 * 9.81) = sqrt(29.43) = 5.424942396 (docs/physics.md: 5.42)
  EXPECT_NEAR(m.chip_speed_for(3.0, kDeg45), 5.424942396, kTol);
  for (const double d : {0.5, 1.0, 2.5}) {
    for (const double a : {0.3, kDeg45, 1.1}) {
      EXPECT_NEAR(m.chip_first_touchdown(m.chip_speed_for(d, a), a), d, 1e-9);
    }
  }
  EXPECT_DOUBLE_EQ(m.chip_speed_for(0.0, kDeg45), 0.0);
  EXPECT_TRUE(std::isinf(m.chip_speed_for(1.0, 0.0)));
  EXPECT_TRUE(std::isinf(m.chip_speed_for(1.0, 1.5707963267948966)));  // straight up
}

TEST(ChipModel, HopsErforceField) {
  const BallModel m;
  // v = 3 at 45 degrees: v_xy = v_z = 3 / sqrt(2) = 2.121320344.
  const std::vector<ChipHop> hops = m.chip_hops(3.0, kDeg45);
  // Apex heights v_z^2 / (2 g) shrink by damping_z^2 = 0.49 per hop:
  //   0.229357798, 0.112385321, 0.055068807, 0.026983716, 0.013222021, then 0.006478790 < 0.01.
  ASSERT_EQ(hops.size(), 5u);
  const double apex[] = {0.229357798, 0.112385321, 0.055068807, 0.026983716, 0.013222021};
  for (std::size_t i = 0; i < hops.size(); ++i) EXPECT_NEAR(hops[i].apex_height, apex[i], kTol);
  // First flight: 2 v_z / g = 4.242640687 / 9.81 = 0.432481212 s, landing at v^2 / g = 0.917431193.
  EXPECT_DOUBLE_EQ(hops[0].t_start, 0.0);
  EXPECT_NEAR(hops[0].t_touchdown, 0.432481212, kTol);
  EXPECT_NEAR(hops[0].distance_touchdown, 0.917431193, kTol);
  EXPECT_NEAR(hops[0].v_xy, 2.121320344, kTol);
  EXPECT_NEAR(hops[0].v_z, 2.121320344, kTol);
  // Second: v_xy = 0.6 * 2.121320344 = 1.272792206, v_z = 0.7 * 2.121320344 = 1.484924240,
  //   flight 0.7 * 0.432481212 = 0.302736848 s, 1.272792206 * 0.302736848 = 0.385321101 m.
  EXPECT_NEAR(hops[1].v_xy, 1.272792206, kTol);
  EXPECT_NEAR(hops[1].v_z, 1.484924240, kTol);
  EXPECT_NEAR(hops[1].t_start, 0.432481212, kTol);
  EXPECT_NEAR(hops[1].t_touchdown, 0.432481212 + 0.302736848, kTol);
  EXPECT_NEAR(hops[1].distance_start, 0.917431193, kTol);
  EXPECT_NEAR(hops[1].distance_touchdown, 1.302752294, kTol);
  // Hops follow each other without gaps.
  for (std::size_t i = 1; i < hops.size(); ++i) {
    EXPECT_DOUBLE_EQ(hops[i].t_start, hops[i - 1].t_touchdown);
    EXPECT_DOUBLE_EQ(hops[i].distance_start, hops[i - 1].distance_touchdown);
  }
  // Rolling after the fifth touchdown: 2.121320344 * 0.6^5 = 2.121320344 * 0.07776 = 0.164953870
  EXPECT_NEAR(m.chip_rolling_speed(3.0, kDeg45), 0.164953870, kTol);
}

TEST(ChipModel, FirstAndOtherHopDampingDiffer) {
  const BallModel m(ball_presets::tigers());  // xy 0.75 first, 0.95 others, z 0.5
  const std::vector<ChipHop> hops = m.chip_hops(4.0, kDeg45);
  ASSERT_GE(hops.size(), 3u);
  EXPECT_NEAR(hops[1].v_xy, 0.75 * hops[0].v_xy, 1e-12);
  EXPECT_NEAR(hops[2].v_xy, 0.95 * hops[1].v_xy, 1e-12);
  EXPECT_NEAR(hops[1].v_z, 0.5 * hops[0].v_z, 1e-12);
  EXPECT_NEAR(hops[1].apex_height, 0.25 * hops[0].apex_height, 1e-12);
}

TEST(ChipModel, HopsIntoABufferAreTheSameHops) {
  const BallModel m;
  const std::vector<ChipHop> all = m.chip_hops(4.0, kDeg45);
  std::array<ChipHop, 16> buffer;
  ASSERT_EQ(m.chip_hops(4.0, kDeg45, buffer), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(buffer[i].t_touchdown, all[i].t_touchdown);
    EXPECT_EQ(buffer[i].distance_touchdown, all[i].distance_touchdown);
    EXPECT_EQ(buffer[i].v_xy, all[i].v_xy);
    EXPECT_EQ(buffer[i].v_z, all[i].v_z);
  }
  // A short buffer takes the first flights only.
  std::array<ChipHop, 2> two;
  ASSERT_EQ(m.chip_hops(4.0, kDeg45, two), 2u);
  EXPECT_EQ(two[1].distance_start, all[1].distance_start);
}

TEST(ChipModel, FlatChipsDoNotFly) {
  const BallModel m;
  // v_z = 0.4: apex 0.16 / 19.62 = 0.008155 < 0.01: no hop, the ball rolls at v_xy.
  const double speed = 1.0;
  const double angle = std::asin(0.4);
  EXPECT_TRUE(m.chip_hops(speed, angle).empty());
  EXPECT_NEAR(m.chip_rolling_speed(speed, angle), std::sqrt(1.0 - 0.16), 1e-12);
  EXPECT_TRUE(m.chip_hops(5.0, 0.0).empty());
  EXPECT_TRUE(m.chip_hops(0.0, kDeg45).empty());
}

TEST(ChipModel, StateAlongTheFlight) {
  const BallModel m;
  // v = 3 at 45 degrees, at the first apex t = v_z / g = 0.216240606: height 0.229357798,
  //   distance 2.121320344 * 0.216240606 = 0.458715596 (half of the first touchdown).
  const ChipBallState apex = m.chip_state_at(3.0, kDeg45, 0.216240606);
  EXPECT_EQ(apex.phase, BallPhase::kFlying);
  EXPECT_NEAR(apex.height, 0.229357798, kTol);
  EXPECT_NEAR(apex.distance, 0.458715596, kTol);
  EXPECT_NEAR(apex.speed_z, 0.0, kTol);
  // After the last hop it rolls at 0.164953870 (rolling only): stops (0.164953870 - 0.01) / 0.33
  //   = 0.469557182 s after the last touchdown.
  const std::vector<ChipHop> hops = m.chip_hops(3.0, kDeg45);
  const double t_last = hops.back().t_touchdown;
  const ChipBallState rolling = m.chip_state_at(3.0, kDeg45, t_last + 0.1);
  EXPECT_EQ(rolling.phase, BallPhase::kRolling);
  EXPECT_DOUBLE_EQ(rolling.height, 0.0);
  EXPECT_NEAR(rolling.speed_xy, 0.164953870 - 0.033, kTol);
  const ChipBallState stopped = m.chip_state_at(3.0, kDeg45, t_last + 0.47);
  EXPECT_EQ(stopped.phase, BallPhase::kStopped);
  // (0.164953870^2 - 0.0001) / 0.66 = 0.041075 m beyond the last touchdown.
  EXPECT_NEAR(stopped.distance, hops.back().distance_touchdown + 0.041075055, kTol);
  EXPECT_EQ(m.chip_state_at(3.0, kDeg45, kInf).phase, BallPhase::kStopped);
}

TEST(ChipModelGuards, BadInputs) {
  const BallModel m;
  EXPECT_TRUE(m.chip_hops(kNaN, kDeg45).empty());
  EXPECT_TRUE(m.chip_hops(3.0, kNaN).empty());
  EXPECT_TRUE(m.chip_hops(-3.0, kDeg45).empty());
  EXPECT_TRUE(m.chip_hops(kInf, kDeg45).empty());
  // An angle beyond 90 degrees is clamped to straight up: no horizontal travel.
  const std::vector<ChipHop> up = m.chip_hops(3.0, 2.0);
  ASSERT_FALSE(up.empty());
  EXPECT_NEAR(up[0].distance_touchdown, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.chip_first_touchdown(kNaN, kDeg45), 0.0);
  EXPECT_DOUBLE_EQ(m.chip_speed_for(kNaN, kDeg45), 0.0);
  const ChipBallState s = m.chip_state_at(kNaN, kNaN, kNaN);
  EXPECT_EQ(s.phase, BallPhase::kStopped);
  EXPECT_DOUBLE_EQ(s.distance, 0.0);
}

TEST(ChipModelGuards, ElasticBouncesStillEnd) {
  BallModelParams p;
  p.chip.damping_z = 1.0;  // never loses height
  p.min_hop_height = 0.0;
  const BallModel m(p);
  const std::vector<ChipHop> hops = m.chip_hops(3.0, kDeg45);
  EXPECT_GT(hops.size(), 10u);
  EXPECT_LE(hops.size(), 1000u);
}

}  // namespace
}  // namespace susano
