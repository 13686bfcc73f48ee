// BallInPlay: when a set piece's ball counts as in play (the rules' 0.05 m), from the tracked
// ball only where it was seen.
#include "ai/strategies/ball_in_play.h"

#include <gtest/gtest.h>

namespace susano::ai {
namespace {

constexpr double kTick = 0.015;  // [s]

/// Feeds ticks of one situation to a BallInPlay.
struct Feed {
  BallInPlay in_play;
  WorldState world;

  explicit Feed(GameSituation s) { world.situation = s; }
  /// One tick with the ball seen at `p` [m] moving at `v` [m/s], or hidden by a robot.
  GameSituation tick(const Vec2& p, const Vec2& v, bool seen = true) {
    world.time += kTick;
    world.ball.position = p;
    world.ball.velocity = v;
    world.ball.visible = true;
    world.ball.occluded = !seen;
    if (seen) world.ball.last_seen = world.time;
    return in_play.update(world);
  }
};

TEST(BallInPlay, TheirKickSeenMovingPutsTheBallInPlay) {
  Feed f(GameSituation::kTheirFreeKick);
  const Vec2 at(-2.0, 1.0);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(f.tick(at, Vec2::Zero()), GameSituation::kTheirFreeKick);
  EXPECT_EQ(f.tick(at + Vec2(0.12, 0.0), Vec2(3.0, 0.0)), GameSituation::kRunning);
  // And it stays in play.
  EXPECT_EQ(f.tick(at + Vec2(0.5, 0.0), Vec2::Zero()), GameSituation::kRunning);
}

TEST(BallInPlay, TheirBallFirstSeenOffWhereItLiesIsNotTakenAsKicked) {
  // Hidden by their kicker when the free kick starts; as it backs off, the first sightings lie
  // 0.1 m off the ball (the tracker carried it along with the robot), then on it, at rest.
  Feed f(GameSituation::kTheirFreeKick);
  const Vec2 ball(-4.30, 2.82);
  const Vec2 off = ball + Vec2(0.1, -0.07);
  for (int i = 0; i < 20; ++i) f.tick(off, Vec2::Zero(), false);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(f.tick(off, Vec2(0.05, 0.1)), GameSituation::kTheirFreeKick);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(f.tick(ball + (off - ball) * (0.5 - 0.2 * i), Vec2(-0.3, 0.2)),
              GameSituation::kTheirFreeKick);
  }
  for (int i = 0; i < 60; ++i) EXPECT_EQ(f.tick(ball, Vec2::Zero()), GameSituation::kTheirFreeKick);
  // The kick, from where it lies.
  EXPECT_EQ(f.tick(ball + Vec2(0.1, 0.0), Vec2(2.5, 0.0)), GameSituation::kRunning);
}

TEST(BallInPlay, OurBallMovedSlowlyIsInPlay) {
  // Ours: the referee counts 0.05 m however slow (our kicker is banned from a second touch no
  // later than that).
  Feed f(GameSituation::kOurFreeKick);
  const Vec2 at(1.0, -1.0);
  for (int i = 0; i < 5; ++i) f.tick(at, Vec2::Zero());
  EXPECT_EQ(f.tick(at + Vec2(0.05, 0.0), Vec2(0.1, 0.0)), GameSituation::kRunning);
}

}  // namespace
}  // namespace susano::ai
