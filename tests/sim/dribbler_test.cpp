// Dribbler (holding, losing, receiving) and its realism: the envelope of TIGERs' model (braking,
// backing away, spinning in place, driving in an arc, receiving at 2, 4 and 6 m/s), the pull
// limit drawn per capture, and the perfect hold.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "common/geometry.h"
#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::local_command;
using testing::place_ball;
using testing::place_robot;
using testing::robot_with_ball_on_front;
using testing::run_for;

constexpr RobotId kBlue0{TeamColor::kBlue, 0};

TEST(Dribbler, WithoutItABallBouncesOffTheFrontLow) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  place_ball(sim, 0.5, 0.0, -2.0, 0.0);
  double speed_in = 0.0;
  for (int i = 0; i < 100 && sim.ball().velocity.x() < 0.0; ++i) {
    speed_in = sim.ball().velocity.norm();
    sim.step();
  }
  ASSERT_GT(sim.ball().velocity.x(), 0.0);
  const double restitution = sim.ball().velocity.norm() / speed_in;
  EXPECT_LT(restitution, 0.5);
  EXPECT_GT(restitution, 0.0);
}

// Distance [m] of the ball's centre from where the dribbler holds it.
double distance_from_hold_point(const Simulator& sim, RobotId id) {
  const RobotState r = *sim.robot(id);
  const double arm = sim.config().specs(id.team).center_to_dribbler + sim.config().ball_radius;
  const Vec2 hold = r.position + arm * Vec2(std::cos(r.orientation), std::sin(r.orientation));
  return (sim.ball().position - hold).norm();
}

constexpr double kDribblerRpm = 5000.0;
// The ball counts as held while its centre stays this close to the hold point [m].
constexpr double kHeldTolerance = 0.01;

TEST(Dribbler, HoldsTheBallThroughANinetyDegreeTurn) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 1.0, 0.0, 0.0, kDribblerRpm), 0.5);
  ASSERT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  // Keep driving at 1 m/s while turning a quarter circle in one second.
  const double omega = std::numbers::pi / 2.0;
  const double dt = sim.config().dt;
  double worst = 0.0;
  for (double t = 0.0; t < 1.0; t += dt) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 1.0, 0.0, omega, kDribblerRpm)).has_value());
    sim.step();
    worst = std::max(worst, distance_from_hold_point(sim, kBlue0));
  }
  EXPECT_LT(worst, kHeldTolerance);
  EXPECT_NEAR(sim.robot(kBlue0)->orientation, std::numbers::pi / 2.0, 0.1);
  // ... and stopping with it, slowing down at 2 m/s^2 (within the grip).
  for (double v = 1.0; v > 0.0; v -= 2.0 * dt) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, v, 0.0, 0.0, kDribblerRpm)).has_value());
    sim.step();
  }
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm), 0.5);
  EXPECT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  EXPECT_TRUE(sim.robot(kBlue0)->dribbler_ball_contact);
}

TEST(Dribbler, DrivesBackwardsGentlyWithTheBall) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  // Backwards at 1 m/s: the ball is pulled along at the full speed-up limit for 1/3 s.
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm), 0.2);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, -1.0, 0.0, 0.0, kDribblerRpm)).has_value());
    sim.step();
    worst = std::max(worst, distance_from_hold_point(sim, kBlue0));
  }
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.x(), -1.0, 0.01);
  EXPECT_LT(worst, kHeldTolerance);
}

TEST(Dribbler, LosesTheBallInAHardReversal) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 2.0, 0.0, 0.0, kDribblerRpm), 1.0);
  ASSERT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, -2.0, 0.0, 0.0, kDribblerRpm), 1.5);
  EXPECT_GT(distance_from_hold_point(sim, kBlue0), 0.05);
  EXPECT_FALSE(sim.robot(kBlue0)->dribbler_ball_contact);
}

TEST(Dribbler, ReceivesAPassKickedFromAfar) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, std::numbers::pi);
  place_ball(sim, -1.5, 0.0, 3.2, 0.0);
  // Arrival speed after 1.4 m of sliding from 3.2 m/s: about 1.9 m/s; check it was fast.
  double arrival = 0.0;
  for (int i = 0; i < 300; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm)).has_value());
    if (!sim.robot(kBlue0)->touching_ball && arrival == 0.0 &&
        (sim.ball().position - sim.robot(kBlue0)->position).norm() < 0.15) {
      arrival = sim.ball().velocity.x();
    }
    sim.step();
  }
  EXPECT_GT(arrival, 1.5);
  EXPECT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  EXPECT_LT(sim.ball().velocity.norm(), 0.05);
  EXPECT_TRUE(sim.robot(kBlue0)->dribbler_ball_contact);
}

TEST(Dribbler, ReceivesAPassArrivingAtThreeMetresPerSecond) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, std::numbers::pi);
  const double front = sim.config().specs(TeamColor::kBlue).center_to_dribbler;
  // Close enough that the ball still has 3 m/s at the front.
  place_ball(sim, -front - sim.config().ball_radius - 0.05, 0.0, 3.05, 0.0);
  for (int i = 0; i < 200; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm)).has_value());
    sim.step();
  }
  EXPECT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  EXPECT_TRUE(sim.robot(kBlue0)->dribbler_ball_contact);
}

TEST(Dribbler, AnotherRobotTakesTheBallAway) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  const RobotId thief{TeamColor::kYellow, 3};
  const Vec2 hold(
      sim.config().specs(TeamColor::kBlue).center_to_dribbler + sim.config().ball_radius, 0.0);
  place_robot(sim, thief, hold.x(), 0.5, -std::numbers::pi / 2.0);
  for (int i = 0; i < 300; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm)).has_value());
    ASSERT_FALSE(sim.command(TeamColor::kYellow, local_command(3, 1.0, 0.0, 0.0)).has_value());
    sim.step();
  }
  EXPECT_GT(distance_from_hold_point(sim, kBlue0), 0.05);
}

// ---- The envelope -------------------------------------------------------------------------------

RobotRealism envelope_realism() {
  RobotRealism realism;
  realism.dribbler_envelope = true;
  return realism;
}

RobotRealism grip_realism() {
  return RobotRealism{};
}

// Local velocity [m/s, m/s, rad/s] commanded at time t [s] since the start of a manoeuvre.
using Profile = std::function<LocalVelocity(double t)>;

// What a manoeuvre did to a held ball.
struct Outcome {
  double worst = 0.0;    // [m] largest distance of the ball from the hold point
  bool contact = false;  // the ball still touches the front at the end
  bool kept() const { return worst < kHeldTolerance && contact; }
  bool lost() const { return worst > kHeldTolerance && !contact; }
};

// Puts the ball on the front of a robot at rest, lets the dribbler settle it, then drives
// `profile` for `seconds` with the dribbler on, and a further half second at rest.
Outcome drive_with_ball(const RobotRealism& realism, const Profile& profile, double seconds,
                        SimConfig config = division_b_config(), std::uint64_t seed = 1) {
  Simulator sim(config, realism, seed);
  robot_with_ball_on_front(sim, kBlue0);
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm), 0.2);
  Outcome outcome;
  const double dt = sim.config().dt;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < steps; ++i) {
    const LocalVelocity v = profile(i * dt);
    EXPECT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, v.forward, v.left, v.angular, kDribblerRpm))
            .has_value());
    sim.step();
    outcome.worst = std::max(outcome.worst, distance_from_hold_point(sim, kBlue0));
  }
  const LocalVelocity end = profile(seconds);
  testing::drive_for(sim, TeamColor::kBlue,
                     local_command(0, end.forward, end.left, end.angular, kDribblerRpm), 0.5);
  outcome.worst = std::max(outcome.worst, distance_from_hold_point(sim, kBlue0));
  outcome.contact = sim.robot(kBlue0)->dribbler_ball_contact;
  return outcome;
}

// Forward at `speed` after a gentle start (2 m/s^2), then braking at `brake` [m/s^2] to a stop.
Profile brake_from(double speed, double brake) {
  const double start = speed / 2.0;
  const double hold = 0.5;
  return [=](double t) {
    if (t < start) return LocalVelocity{2.0 * t, 0.0, 0.0};
    if (t < start + hold) return LocalVelocity{speed, 0.0, 0.0};
    return LocalVelocity{std::max(speed - brake * (t - start - hold), 0.0), 0.0, 0.0};
  };
}

TEST(DribblerEnvelope, KeepsTheBallWhenBrakingBelowThePullLimit) {
  const RobotSpecs specs;
  ASSERT_DOUBLE_EQ(specs.dribbler.max_pull_acceleration, 5.0);
  EXPECT_TRUE(drive_with_ball(envelope_realism(), brake_from(1.5, 4.0), 1.6).kept());
  // The single grip force (about 3.3 m/s^2) loses it there.
  EXPECT_TRUE(drive_with_ball(grip_realism(), brake_from(1.5, 4.0), 1.6).lost());
}

TEST(DribblerEnvelope, LosesTheBallWhenBrakingHarderThanThePull) {
  EXPECT_TRUE(drive_with_ball(envelope_realism(), brake_from(1.5, 6.0), 1.6).lost());
}

// A robot that speeds up harder than the default 3 m/s^2, to back away at any rate.
SimConfig strong_drive() {
  SimConfig config = division_b_config();
  for (RobotSpecs& specs : config.robot_specs) specs.limits.acc_speedup_absolute_max = 8.0;
  return config;
}

Profile back_away(double acceleration) {
  return [=](double t) { return LocalVelocity{-std::min(acceleration * t, 1.5), 0.0, 0.0}; };
}

TEST(DribblerEnvelope, BacksAwayWithTheBallWithinThePull) {
  EXPECT_TRUE(drive_with_ball(envelope_realism(), back_away(4.5), 1.0, strong_drive()).kept());
  EXPECT_TRUE(drive_with_ball(envelope_realism(), back_away(7.0), 1.0, strong_drive()).lost());
}

// Turning in place, the rate ramped up at 10 rad/s^2 to `omega` and held.
Profile spin(double omega) {
  return [=](double t) { return LocalVelocity{0.0, 0.0, std::min(10.0 * t, omega)}; };
}

TEST(DribblerEnvelope, SpinsInPlaceWhileTheSpinTermStaysBelowThePull) {
  // The ball on the front feels omega^2 r outwards (r = 0.0965 m): the pull holds it up to
  // sqrt(5 / 0.0965) = 7.2 rad/s.
  EXPECT_TRUE(drive_with_ball(envelope_realism(), spin(6.0), 2.0).kept());
  EXPECT_TRUE(drive_with_ball(envelope_realism(), spin(9.0), 2.0).lost());
}

// Forward at `speed` (reached at 2 m/s^2), then turning at `omega` (ramped at 5 rad/s^2).
Profile arc(double speed, double omega) {
  const double start = speed / 2.0;
  return [=](double t) {
    if (t < start) return LocalVelocity{2.0 * t, 0.0, 0.0};
    return LocalVelocity{speed, 0.0, std::min(5.0 * (t - start), omega)};
  };
}

TEST(DribblerEnvelope, DrivesAnArcWhileTheTurnStaysInTheFrictionCone) {
  // Sideways the ball needs v omega; the cone allows tan(0.75) (5 - omega^2 r) of it. The strong
  // drive lets the robot turn as tightly as commanded (at 3 m/s^2 it would drift outwards).
  const SimConfig config = strong_drive();
  EXPECT_TRUE(drive_with_ball(envelope_realism(), arc(1.5, 1.5), 2.5, config).kept());
  // 3.6 m/s^2 sideways: inside the cone (4.3), beyond the single grip force (3.3).
  EXPECT_TRUE(drive_with_ball(envelope_realism(), arc(1.8, 2.0), 2.5, config).kept());
  EXPECT_TRUE(drive_with_ball(grip_realism(), arc(1.8, 2.0), 2.5, config).lost());
  // 1.5 m/s and 4 rad/s: 6 m/s^2 sideways, far outside.
  EXPECT_TRUE(drive_with_ball(envelope_realism(), arc(1.5, 4.0), 2.5, config).lost());
}

// A ball rolling at `speed` [m/s] into the front of a robot facing it, which moves back at
// `give_way` [m/s] until the ball touches it and then stops gently (2 m/s^2). True when the
// dribbler holds the ball at the end.
bool receive(const RobotRealism& realism, double speed, double give_way) {
  Simulator sim(division_b_config(), realism);
  // The robot faces -x; the ball comes from -x, 5 cm before the front.
  place_robot(sim, kBlue0, 0.0, 0.0, std::numbers::pi);
  const double front = sim.config().specs(TeamColor::kBlue).center_to_dribbler;
  place_ball(sim, -front - sim.config().ball_radius - 0.05, 0.0, speed, 0.0);
  RobotTeleport moving;
  moving.id = kBlue0;
  moving.v_x = give_way;
  EXPECT_FALSE(sim.teleport_robot(moving).has_value());
  double backing = give_way;
  bool touched = false;
  for (int i = 0; i < 400; ++i) {
    touched = touched || sim.robot(kBlue0)->touching_ball;
    if (touched) backing = std::max(backing - 2.0 * sim.config().dt, 0.0);
    RobotCommand c = local_command(0, 0.0, 0.0, 0.0, kDribblerRpm);
    c.move = GlobalVelocity{backing, 0.0, 0.0};
    EXPECT_FALSE(sim.command(TeamColor::kBlue, c).has_value());
    sim.step();
  }
  return distance_from_hold_point(sim, kBlue0) < kHeldTolerance &&
         sim.robot(kBlue0)->dribbler_ball_contact;
}

TEST(DribblerEnvelope, ReceivesASlowPassStandingAndAFastOneGivingWay) {
  const RobotSpecs specs;
  ASSERT_DOUBLE_EQ(specs.dribbler.bounce_speed, 3.2);
  EXPECT_TRUE(receive(envelope_realism(), 2.0, 0.0));
  // Faster than the bounce speed, a ball bounces off the turning roller ...
  EXPECT_FALSE(receive(envelope_realism(), 4.0, 0.0));
  EXPECT_FALSE(receive(envelope_realism(), 6.0, 0.0));
  // ... unless the robot gives way: 4 - 1.5 and 6 - 3 m/s relative to the front.
  EXPECT_TRUE(receive(envelope_realism(), 4.0, 1.5));
  EXPECT_TRUE(receive(envelope_realism(), 6.0, 3.0));
  // The ideal dribbler absorbs every ball, the perfect one too.
  EXPECT_TRUE(receive(grip_realism(), 4.0, 0.0));
  RobotRealism perfect;
  perfect.simulate_dribbling = false;
  EXPECT_TRUE(receive(perfect, 6.0, 0.0));
}

TEST(DribblerEnvelope, ThePullLimitIsDrawnAnewAtEachCapture) {
  // Braking right at the nominal pull limit: with the pull drawn per capture, the same manoeuvre
  // keeps the ball some times and loses it other times; without, always the same outcome.
  RobotRealism noisy = envelope_realism();
  noisy.dribbler_pull_noise = 0.25;
  int kept = 0, lost = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Outcome outcome =
        drive_with_ball(noisy, brake_from(1.5, 5.0), 1.6, division_b_config(), seed);
    kept += outcome.kept();
    lost += outcome.lost();
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(lost, 0);
  EXPECT_EQ(kept + lost, 12);
  // Without the noise every seed does the same.
  const bool first = drive_with_ball(envelope_realism(), brake_from(1.5, 5.0), 1.6).kept();
  for (std::uint64_t seed = 2; seed <= 4; ++seed) {
    EXPECT_EQ(
        drive_with_ball(envelope_realism(), brake_from(1.5, 5.0), 1.6, division_b_config(), seed)
            .kept(),
        first);
  }
}

TEST(DribblerPerfect, HoldsThroughAHardBrakeYetLetsAnotherRobotTakeTheBall) {
  RobotRealism perfect;
  perfect.simulate_dribbling = false;
  EXPECT_TRUE(drive_with_ball(perfect, brake_from(1.5, 6.0), 1.6).kept());

  Simulator sim(division_b_config(), perfect);
  robot_with_ball_on_front(sim, kBlue0);
  const RobotId thief{TeamColor::kYellow, 3};
  const Vec2 hold(
      sim.config().specs(TeamColor::kBlue).center_to_dribbler + sim.config().ball_radius, 0.0);
  place_robot(sim, thief, hold.x(), 0.5, -std::numbers::pi / 2.0);
  for (int i = 0; i < 300; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm)).has_value());
    ASSERT_FALSE(sim.command(TeamColor::kYellow, local_command(3, 1.0, 0.0, 0.0)).has_value());
    sim.step();
  }
  EXPECT_GT(distance_from_hold_point(sim, kBlue0), 0.05);
}

}  // namespace
}  // namespace susano::sim
