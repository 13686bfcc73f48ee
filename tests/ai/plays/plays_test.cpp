// The plays on hand-made world states: the kick speed's inverse of the ball model, which side the
// kicker approaches from, the strike, chips, status transitions of kick, trap and dribble, and
// allocation-free updates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "ai/plays/ball_contact.h"
#include "ai/plays/dribble_play.h"
#include "ai/plays/kick_play.h"
#include "ai/plays/move_play.h"
#include "ai/plays/trap_play.h"
#include "allocation_counter.h"

namespace susano::ai {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A world with one robot of ours (id 0) and the ball, plus the ball's trajectory.
struct Scene {
  Scene() {
    world.ball.visible = true;
    world.ours.push_back(TrackedRobot{});
    world.ours[0].ours = true;
  }
  TrackedRobot& robot() { return world.ours[0]; }
  void set_ball(const Vec2& p, const Vec2& v = Vec2::Zero()) {
    world.ball.position = p;
    world.ball.velocity = v;
    const BallPhase phase = v.norm() > 0.0 ? BallPhase::kRolling : BallPhase::kStopped;
    trajectory.emplace(model, p, v, BallPhaseEstimate{phase, v.norm()});
  }
  PlayContext context() { return PlayContext{world, world.ours[0], *trajectory, specs, {}}; }
  double arm() const { return specs.center_to_dribbler + world.field.ball_radius; }

  BallModel model;
  WorldState world;
  RobotSpecs specs;
  std::optional<BallTrajectory> trajectory;
};

TEST(KickSpeedForArrival, InvertsTheTwoPhaseModel) {
  const BallModel model;
  for (double d : {0.3, 1.0, 2.0, 3.5, 5.0, 8.0}) {
    for (double arrival : {0.5, 1.0, 1.5, 2.5, 4.0}) {
      const double v0 = kick_speed_for_arrival(model, d, arrival, kInf);
      const std::optional<double> t = model.time_to_distance(v0, d);
      ASSERT_TRUE(t.has_value()) << d << " " << arrival;
      const StraightBallState s = model.state_at(v0, *t);
      EXPECT_NEAR(s.distance, d, 1e-9);
      EXPECT_NEAR(s.speed, arrival, 1e-9) << "d " << d << " arrival " << arrival;
    }
  }
}

TEST(KickSpeedForArrival, BothPhasesOnArrival) {
  const BallModel model;
  const double k = model.params().straight.k_switch;
  // Far and slow: rolling on arrival; near and fast: still sliding.
  const double rolling = kick_speed_for_arrival(model, 5.0, 1.0, kInf);
  EXPECT_LT(1.0, k * rolling);
  const double sliding = kick_speed_for_arrival(model, 0.5, 4.0, kInf);
  EXPECT_GT(4.0, k * sliding);
  // Sliding all the way: v0^2 = v^2 + 2 A_f d.
  EXPECT_NEAR(sliding, std::sqrt(16.0 + 2.0 * model.params().straight.acc_slide * 0.5), 1e-12);
}

TEST(KickSpeedForArrival, ZeroArrivalStopsThereAndTheCapHolds) {
  const BallModel model;
  for (double d : {0.5, 2.0, 4.0}) {
    const double v0 = kick_speed_for_arrival(model, d, 0.0, kInf);
    EXPECT_NEAR(model.stop_distance(v0), d, 1e-9);
  }
  EXPECT_DOUBLE_EQ(kick_speed_for_arrival(model, 10.0, 5.0, 6.5), 6.5);
  EXPECT_LT(kick_speed_for_arrival(model, 1.0, 1.0, 6.5), 6.5);
}

TEST(ChipSpeedCap, KeepsTheThreeDimensionalSpeedWithTheRobotsOwn) {
  const double a = kPi / 4.0;
  // Standing: the cap is the speed itself.
  EXPECT_NEAR(chip_speed_cap(5.0, a, 0.0), 5.0, 1e-12);
  // Striking at 0.9 m/s: -0.9 cos(a) + sqrt(25 - 0.81 sin^2(a)) = 4.32289 m/s, and the ball's
  // speed (4.32289 cos(a) + 0.9, 4.32289 sin(a)) is 5 m/s again.
  const double v = chip_speed_cap(5.0, a, 0.9);
  EXPECT_NEAR(v, -0.9 * std::cos(a) + std::sqrt(25.0 - 0.81 * 0.5), 1e-12);
  EXPECT_NEAR(std::hypot(v * std::cos(a) + 0.9, v * std::sin(a)), 5.0, 1e-12);
  // A robot faster than the cap on its own: no chip speed is allowed.
  EXPECT_EQ(chip_speed_cap(5.0, 0.0, 6.0), 0.0);
}

TEST(KickPlay, GoesRoundTheBallFromTheWrongSide) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  s.robot().position = Vec2(0.6, 0.05);  // between the ball and the aim
  s.robot().orientation = kPi;
  KickPlay play;
  KickGoal goal;
  goal.aim = Vec2(3.0, 0.0);
  goal.arrival_speed = 1.5;
  const PlayCommand c = play.update(s.context(), goal);
  EXPECT_EQ(c.play, "Pass_kick");
  EXPECT_EQ(play.status(), PlayStatus::kRunning);
  EXPECT_TRUE(c.move.constraints.avoid_ball);
  EXPECT_EQ(c.kick_speed, 0.0);
  const double behind = s.arm() + play.params().approach_distance;
  EXPECT_NEAR(c.move.target.x(), -behind, 1e-9);
  EXPECT_NEAR(c.move.target.y(), 0.0, 1e-9);
  EXPECT_NEAR(c.move.orientation, 0.0, 1e-9);
  EXPECT_FALSE(play.striking());
}

TEST(KickPlay, StrikesWhenLinedUpWithTheSpeedNetOfTheRobots) {
  Scene s;
  s.set_ball(Vec2(1.0, 1.0));
  const Vec2 aim(1.0, 4.0);  // straight up: 3 m
  KickPlay play;
  const double behind = s.arm() + play.params().approach_distance;
  s.robot().position = Vec2(1.0, 1.0 - behind);
  s.robot().orientation = kPi / 2.0;
  // Still sliding onto the line: the kicker would add that velocity to the ball's, so no
  // strike yet.
  s.robot().velocity = Vec2(0.3, 0.0);
  KickGoal goal;
  goal.aim = aim;
  goal.arrival_speed = 1.5;
  play.update(s.context(), goal);
  EXPECT_FALSE(play.striking());
  // At rest: the strike starts; moving towards the ball, the kick speed is net of that.
  s.robot().velocity = Vec2::Zero();
  play.update(s.context(), goal);
  ASSERT_TRUE(play.striking());
  s.robot().velocity = Vec2(0.0, 0.3);
  const PlayCommand c = play.update(s.context(), goal);
  EXPECT_TRUE(play.striking());
  EXPECT_FALSE(c.move.constraints.avoid_ball);
  const double wanted = kick_speed_for_arrival(s.model, 3.0, 1.5, s.specs.max_linear_kick_speed);
  EXPECT_NEAR(c.kick_speed, wanted - 0.3, 1e-9);
  EXPECT_EQ(c.kick_angle, 0.0);
  // Aimed through the ball along the kick line, passing it at the strike speed.
  EXPECT_NEAR(c.move.target.x(), 1.0, 1e-9);
  EXPECT_GT(c.move.target.y(), 1.0 - s.arm());
  EXPECT_NEAR(c.move.arrival_velocity.y(), play.params().strike_speed, 1e-9);
}

TEST(KickPlay, DoesNotStrikeWhileTurnedAway) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  KickPlay play;
  const double behind = s.arm() + play.params().approach_distance;
  s.robot().position = Vec2(-behind, 0.0);
  s.robot().orientation = 0.2;  // 0.2 rad off the aim
  KickGoal goal;
  goal.aim = Vec2(3.0, 0.0);
  goal.shot = true;
  const PlayCommand c = play.update(s.context(), goal);
  EXPECT_EQ(c.play, "Shoot_kick");
  EXPECT_FALSE(play.striking());
  EXPECT_EQ(c.kick_speed, 0.0);
  s.robot().orientation = 0.01;
  const PlayCommand strike = play.update(s.context(), goal);
  EXPECT_TRUE(play.striking());
  EXPECT_NEAR(strike.kick_speed, play.params().shot_speed, 1e-9);
}

TEST(KickPlay, DoneWhenTheBallLeavesFailedWhenItIsFastFlyingOrGone) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  KickPlay play;
  const double behind = s.arm() + play.params().approach_distance;
  s.robot().position = Vec2(-behind, 0.0);
  KickGoal goal;
  goal.aim = Vec2(3.0, 0.0);
  play.update(s.context(), goal);
  ASSERT_TRUE(play.striking());
  // The kick: the ball leaves at 3 m/s.
  s.robot().position = Vec2(-s.arm(), 0.0);
  s.robot().velocity = Vec2(0.5, 0.0);
  s.set_ball(Vec2(0.02, 0.0), Vec2(3.0, 0.0));
  s.world.time = 1.0;
  const PlayCommand after = play.update(s.context(), goal);
  EXPECT_EQ(play.status(), PlayStatus::kDone);
  EXPECT_EQ(after.kick_speed, 0.0);
  EXPECT_EQ(after.motion, PlayMotion::kStop);
  EXPECT_DOUBLE_EQ(play.kick_time(), 1.0);

  for (int what = 0; what < 3; ++what) {
    KickPlay p;
    Scene f;
    f.robot().position = Vec2(-1.0, 0.0);
    f.set_ball(Vec2(0.0, 0.0), what == 0 ? Vec2(2.0, 0.0) : Vec2::Zero());
    if (what == 1) {
      f.world.ball.flying = true;
      f.world.ball.z = 0.2;
      f.world.ball.landing_time = 0.5;
    }
    if (what == 2) f.world.ball.visible = false;
    p.update(f.context(), goal);
    EXPECT_EQ(p.status(), PlayStatus::kFailed) << what;
  }
  // A slowly rolling ball is kicked (not failed).
  KickPlay slow;
  Scene r;
  r.robot().position = Vec2(-1.0, 0.0);
  r.set_ball(Vec2(0.0, 0.0), Vec2(0.0, 0.3));
  slow.update(r.context(), goal);
  EXPECT_EQ(slow.status(), PlayStatus::kRunning);
}

TEST(KickPlay, ChipLandsAtTheChipDistanceWithTheRobotsVelocity) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  KickPlay play;
  const double behind = s.arm() + play.params().approach_distance;
  s.robot().position = Vec2(-behind, 0.0);
  KickGoal goal;
  goal.aim = Vec2(4.0, 0.0);
  goal.chip = true;
  goal.chip_distance = 2.0;
  play.update(s.context(), goal);
  ASSERT_TRUE(play.striking());
  s.robot().velocity = Vec2(0.4, 0.0);
  const PlayCommand c = play.update(s.context(), goal);
  EXPECT_DOUBLE_EQ(c.kick_angle, play.params().chip_angle);
  const double a = to_radians(c.kick_angle);
  const double v = c.kick_speed;
  const double g = s.model.params().gravity;
  // Horizontal speed (kicker plus robot) times the flight time.
  EXPECT_NEAR((v * std::cos(a) + 0.4) * 2.0 * v * std::sin(a) / g, 2.0, 1e-9);
  // Standing still it is the model's own chip speed.
  s.robot().velocity = Vec2::Zero();
  KickPlay still;
  const PlayCommand c0 = still.update(s.context(), goal);
  EXPECT_NEAR(c0.kick_speed, s.model.chip_speed_for(2.0, a), 1e-9);
}

TEST(KickPlay, AFlatChipAngleGivesTheKickersLimitNotNaN) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  KickPlayParams params;
  params.chip_angle = 0.0;
  KickPlay play(params);
  s.robot().position = Vec2(-(s.arm() + params.approach_distance), 0.0);
  KickGoal goal;
  goal.aim = Vec2(3.0, 0.0);
  goal.chip = true;
  const PlayCommand c = play.update(s.context(), goal);
  ASSERT_TRUE(play.striking());
  EXPECT_DOUBLE_EQ(c.kick_speed, s.specs.max_chip_kick_speed);
}

TEST(TrapPlay, WaitsAtTheReceivePointUntilThePassComes) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  s.robot().position = Vec2(2.0, 1.0);
  TrapPlay play;
  const Vec2 receive(3.0, 0.0);
  PlayCommand c = play.update(s.context(), receive);
  EXPECT_EQ(c.play, "Trap");
  EXPECT_NEAR((c.move.target - receive).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.move.orientation, kPi, 1e-9);  // facing the ball
  EXPECT_GT(c.dribbler_speed, 0.0);
  // The pass: the ball rolls towards the receive point; the robot goes onto its path, facing it.
  s.set_ball(Vec2(0.5, 0.0), Vec2(2.5, 0.0));
  c = play.update(s.context(), receive);
  ASSERT_TRUE(play.target().has_value());
  EXPECT_NEAR(play.target()->point.y(), 0.0, 1e-9);
  EXPECT_NEAR(c.move.target.y(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(c.move.orientation), kPi, 1e-9);
  EXPECT_FALSE(c.move.constraints.avoid_ball);
  EXPECT_EQ(play.status(), PlayStatus::kRunning);
}

TEST(TrapPlay, CollectsASlowBallAndIsDoneWhenHeld) {
  Scene s;
  s.set_ball(Vec2(1.0, 0.0));
  s.robot().position = Vec2(0.0, 0.0);
  TrapPlay play;
  PlayCommand c = play.update(s.context(), std::nullopt);
  EXPECT_FALSE(c.move.constraints.avoid_ball);
  EXPECT_NEAR(c.move.target.x(), 1.0 - s.arm() + TrapPlayParams{}.collect_depth, 1e-9);
  // Turned away: it turns clear of the ball first.
  s.robot().orientation = kPi / 2.0;
  c = play.update(s.context(), std::nullopt);
  EXPECT_TRUE(c.move.constraints.avoid_ball);
  // On the front, moving with it: held after hold_ticks.
  s.robot().orientation = 0.0;
  s.robot().position = Vec2(1.0 - s.arm(), 0.0);
  for (int i = 0; i < TrapPlayParams{}.hold_ticks; ++i) {
    EXPECT_NE(play.status(), PlayStatus::kDone);
    s.world.time += 0.015;
    play.update(s.context(), std::nullopt);
  }
  EXPECT_EQ(play.status(), PlayStatus::kDone);
  EXPECT_TRUE(play.holding());
  // Lost again: running.
  s.set_ball(Vec2(1.5, 0.0));
  play.update(s.context(), std::nullopt);
  EXPECT_EQ(play.status(), PlayStatus::kRunning);
}

TEST(TrapPlay, FailsWhenTheBallLeavesTheFieldFirst) {
  Scene s;
  // Rolling fast out over the touch line, the robot far behind.
  s.set_ball(Vec2(0.0, 2.5), Vec2(0.0, 4.0));
  s.robot().position = Vec2(0.0, -2.0);
  TrapPlay play;
  play.update(s.context(), std::nullopt);
  EXPECT_EQ(play.status(), PlayStatus::kFailed);
}

TEST(DribblePlay, TakesTheBallFromBehindOrFacingTheCorner) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  s.robot().position = Vec2(1.0, 0.0);  // on the side of the point
  s.robot().orientation = kPi;
  DribblePlay play;
  PlayCommand c = play.update(s.context(), Vec2(2.0, 0.0), 0.0);
  EXPECT_EQ(c.play, "Dribble");
  EXPECT_TRUE(c.move.constraints.avoid_ball);
  EXPECT_LT(c.move.target.x(), -s.arm());
  EXPECT_NEAR(c.move.orientation, 0.0, 1e-9);
  // Lining up, the dribbler is off (it would drag a ball the robot still touches).
  EXPECT_EQ(c.dribbler_speed, 0.0);
  // In the corner of the carpet: the robot faces into the corner.
  const Rect area = s.world.field.playing_area();
  const double r = s.world.field.ball_radius;
  Scene corner;
  corner.set_ball(Vec2(area.max.x() - r, area.max.y() - r));
  corner.robot().position = Vec2(area.max.x() - 1.0, area.max.y() - 1.0);
  DribblePlay p;
  const PlayCommand cc = p.update(corner.context(), Vec2(3.0, 2.0), 0.0);
  EXPECT_NEAR(cc.move.orientation, kPi / 4.0, 0.05);
  EXPECT_EQ(cc.move.constraints.field_bound, FieldBound::kNone);
}

TEST(DribblePlay, DoneAtOnceWhenTheBallIsPlacedAndTheRobotClear) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  s.robot().position = Vec2(-0.5, 0.0);
  DribblePlay play;
  const PlayCommand c = play.update(s.context(), Vec2(0.02, 0.0), 0.0);
  EXPECT_EQ(play.status(), PlayStatus::kDone);
  EXPECT_EQ(c.motion, PlayMotion::kStop);
  EXPECT_EQ(c.dribbler_speed, 0.0);
}

TEST(DribblePlay, CarriesWithinTheEnvelope) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0));
  DribblePlay play;
  const Vec2 point(2.0, 0.0);
  // Lined up at the standoff, then onto the ball.
  s.robot().position = Vec2(-s.arm() - DribblePlayParams{}.grab_standoff, 0.0);
  PlayCommand c = play.update(s.context(), point, 0.0);
  EXPECT_TRUE(c.move.constraints.avoid_ball == false);
  s.robot().position = Vec2(-s.arm(), 0.0);
  for (int i = 0; i < DribblePlayParams{}.grab_ticks + 1; ++i) {
    s.world.time += 0.015;
    c = play.update(s.context(), point, 0.0);
  }
  ASSERT_TRUE(play.carrying());
  ASSERT_TRUE(c.move.constraints.max_speed.has_value());
  // From rest the cap rises by a dt per tick (a = fraction x pull).
  const double a =
      DribblePlayParams{}.acceleration_fraction * s.specs.dribbler.max_pull_acceleration;
  EXPECT_LE(*c.move.constraints.max_speed - DribblePlayParams{}.speed_cap_margin,
            a * 0.015 + 0.05 + 1e-9);
  EXPECT_NEAR(c.move.target.x(), point.x() - s.arm(), 1e-9);
  EXPECT_FALSE(c.move.constraints.avoid_ball);
}

TEST(MovePlay, CopiesTheConstraintsAndFacesTheBall) {
  Scene s;
  s.set_ball(Vec2(1.0, 1.0));
  PlayContext context = s.context();
  context.constraints.max_speed = 1.5;
  const PlayCommand c = move_facing_ball(context, Vec2(0.0, 1.0));
  EXPECT_EQ(c.play, "Move");
  EXPECT_EQ(c.move.constraints.max_speed, 1.5);
  EXPECT_NEAR(c.move.orientation, 0.0, 1e-12);
  const PlayCommand m = move_play(context, Vec2(2.0, 0.0), 1.0, Vec2(0.5, 0.0));
  EXPECT_EQ(m.move.arrival_velocity, Vec2(0.5, 0.0));
  EXPECT_EQ(m.move.orientation, 1.0);
}

TEST(BallContact, OnTheDribblerOnlyAtTheFront) {
  Scene s;
  s.robot().position = Vec2::Zero();
  const double arm = s.arm();
  s.set_ball(Vec2(arm + 0.005, 0.01));
  EXPECT_TRUE(ball_on_dribbler(s.robot(), s.world.ball, s.specs, s.world.field.ball_radius));
  s.set_ball(Vec2(arm + 0.08, 0.0));
  EXPECT_FALSE(ball_on_dribbler(s.robot(), s.world.ball, s.specs, s.world.field.ball_radius));
  s.set_ball(Vec2(-arm, 0.0));  // behind
  EXPECT_FALSE(ball_on_dribbler(s.robot(), s.world.ball, s.specs, s.world.field.ball_radius));
  s.set_ball(Vec2(arm, 0.0), Vec2(1.0, 0.0));  // leaving
  EXPECT_FALSE(ball_on_dribbler(s.robot(), s.world.ball, s.specs, s.world.field.ball_radius));
}

TEST(Plays, UpdatesAllocateNothing) {
  Scene s;
  s.set_ball(Vec2(0.0, 0.0), Vec2(0.2, 0.1));
  s.robot().position = Vec2(-0.5, 0.3);
  KickPlay kick;
  TrapPlay trap;
  DribblePlay dribble;
  KickGoal goal;
  goal.aim = Vec2(3.0, 0.0);
  test::AllocationCounter counter;
  for (int i = 0; i < 50; ++i) {
    s.world.time += 0.015;
    s.robot().position.x() += 0.005;
    kick.update(s.context(), goal);
    trap.update(s.context(), Vec2(2.0, 0.0));
    trap.update(s.context(), std::nullopt);
    dribble.update(s.context(), Vec2(1.0, 1.0), 0.0);
    move_facing_ball(s.context(), Vec2(1.0, 0.0));
  }
  EXPECT_EQ(counter.allocations(), 0u);
}

}  // namespace
}  // namespace susano::ai
