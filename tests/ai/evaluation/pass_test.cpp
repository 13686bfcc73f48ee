// Pass rating (Division B, ball at the centre): the kick for a receivable arrival, the receiver
// term, the limits that refuse a pass, the seed's free passing lane (TDP Fig. 5), and the product.
#include <gtest/gtest.h>

#include <cmath>

#include "ai/evaluation/pass.h"
#include "ai/evaluation/passing_lane.h"
#include "allocation_counter.h"
#include "test_world.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-6;

TEST(Pass, StraightPassArrivesAtTheReceiveSpeed) {
  // 3 m to arrive at 1.5 m/s (not the default): kick 2.772436 m/s (rolling on arrival), 1.633582 s.
  // The receiver stands there; nobody is in the way; from (3, 0) the goal is open by 2 atan(0.46
  // / 1.5) = 0.595 rad at 1.5 m: every term is 1.
  WorldState w = fixture::world(Division::kB);
  w.ours.push_back(fixture::robot(5, true, Vec2(3.0, 0.0)));
  PassParams slow;
  slow.receive_speed = 1.5;
  const PassRating r = rate_pass(w, fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), &w.ours[0],
                                 PassKind::kStraight, slow);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.receiver, 5u);
  EXPECT_NEAR(r.kick_speed, 2.772436, kEps);
  EXPECT_NEAR(r.ball_time, 1.633582, kEps);
  EXPECT_NEAR(r.arrival_speed, 1.5, kEps);
  EXPECT_EQ(r.receiver_time, 0.0);
  EXPECT_EQ(r.risk.risk, 0.0);
  EXPECT_NEAR(r.shot.open_angle, 2.0 * std::atan(0.46 / 1.5), kEps);
  EXPECT_EQ(r.rating, 1.0);
}

TEST(Pass, ReceiverLateLowersTheRating) {
  // The receiver at rest 3 m from the point: 1.75 s (1 s up, 0.25 s at 3 m/s, 0.5 s braking),
  // 0.116418 s after the ball, 0.216418 s short of the 0.1 s slack: term 1 - 0.216418 / 0.5.
  WorldState w = fixture::world(Division::kB);
  w.ours.push_back(fixture::robot(5, true, Vec2(3.0, 3.0)));
  PassParams slow;
  slow.receive_speed = 1.5;
  const PassRating r = rate_pass(w, fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), &w.ours[0],
                                 PassKind::kStraight, slow);
  EXPECT_NEAR(r.receiver_time, 1.75, kEps);
  EXPECT_NEAR(r.receiver_factor, 0.567163, kEps);
  EXPECT_NEAR(r.rating, r.receiver_factor, 1e-12);  // the other terms are 1
  // Without a receiver the term is 1.
  EXPECT_EQ(
      rate_pass(w, fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), nullptr, PassKind::kStraight)
          .receiver_factor,
      1.0);
}

TEST(Pass, RefusedPasses) {
  const WorldState w = fixture::world(Division::kB);
  const auto rate = [&](Vec2 from, Vec2 to, PassKind kind, const PassParams& p = {}) {
    return rate_pass(w, fixture::model(), from, to, nullptr, kind, p);
  };
  const Vec2 o = Vec2::Zero();
  EXPECT_EQ(rate(o, Vec2(-4.0, 0.0), PassKind::kStraight).position_factor, 0.0);  // our area
  EXPECT_EQ(rate(o, Vec2(4.2, 0.5), PassKind::kStraight).position_factor, 0.0);   // theirs
  EXPECT_EQ(rate(o, Vec2(0.0, 2.9), PassKind::kStraight).position_factor, 0.0);   // the line
  EXPECT_EQ(rate(o, Vec2(0.3, 0.0), PassKind::kStraight).position_factor, 0.0);   // too short
  EXPECT_EQ(rate(o, Vec2(0.3, 0.0), PassKind::kStraight).rating, 0.0);
  // A chip over 5 m needs sqrt(0.6 * 5 * 9.81) = 5.42 m/s at 45 degrees, above 5 m/s.
  const PassRating chip = rate(Vec2(-2.0, 0.0), Vec2(3.0, 0.0), PassKind::kChip);
  EXPECT_NEAR(chip.kick_speed, std::sqrt(0.6 * 5.0 * 9.81), kEps);
  EXPECT_FALSE(chip.feasible);
  EXPECT_EQ(chip.rating, 0.0);
  // 6 m at 5 m/s would need a 7.65 m/s kick; capped at 6.5 the ball slides 3.862 m down to
  // 4.55 m/s and rolls on to arrive at sqrt(4.55^2 - 0.66 * 2.138441) = 4.392167 m/s.
  PassParams fast;
  fast.receive_speed = 5.0;
  fast.min_receive_speed = 4.5;
  const PassRating slow = rate(Vec2(-3.0, 0.0), Vec2(3.0, 0.0), PassKind::kStraight, fast);
  EXPECT_NEAR(slow.kick_speed, 6.5, kEps);
  EXPECT_NEAR(slow.arrival_speed, 4.392167, kEps);
  EXPECT_FALSE(slow.feasible);
  fast.min_receive_speed = 4.3;
  EXPECT_TRUE(rate(Vec2(-3.0, 0.0), Vec2(3.0, 0.0), PassKind::kStraight, fast).feasible);
}

TEST(Pass, ChipPassArrivesLowAndSlow) {
  // 2.7 m: the first touchdown at 0.6 * 2.7 = 1.62 m needs sqrt(1.62 * 9.81) = 3.986 m/s; by
  // 2.7 m the ball is in its fourth flight, under 5 cm, at 0.6 m/s.
  const WorldState w = fixture::world(Division::kB);
  const PassRating r =
      rate_pass(w, fixture::model(), Vec2::Zero(), Vec2(2.7, 0.0), nullptr, PassKind::kChip);
  EXPECT_NEAR(r.kick_speed, std::sqrt(1.62 * 9.81), kEps);
  EXPECT_TRUE(r.feasible);
  EXPECT_GT(r.arrival_speed, 0.3);
  EXPECT_LT(r.arrival_speed, 1.0);
  EXPECT_GT(r.rating, 0.0);
}

TEST(Pass, SeedFigure5FreeAndBlockedLanes) {
  // Three receivers; two opponents stand on the line to the one at (3, 0) (TDP Fig. 5 (a)).
  WorldState w = fixture::world(Division::kB);
  w.ours = {fixture::robot(1, true, Vec2(2.0, 2.0)), fixture::robot(2, true, Vec2(2.0, -2.0)),
            fixture::robot(3, true, Vec2(3.0, 0.0))};
  w.theirs = {fixture::robot(1, false, Vec2(1.0, 0.0)), fixture::robot(2, false, Vec2(2.0, 0.05))};
  EXPECT_TRUE(passing_lane_free(w, w.ours[0].position));
  EXPECT_TRUE(passing_lane_free(w, w.ours[1].position));
  EXPECT_FALSE(passing_lane_free(w, w.ours[2].position));
  EXPECT_EQ(lane_blockers(w.ball.position, w.ours[2].position, w.theirs, 0.09, 0.0215), 2);
  // The lane test against the touching distance plus the clearance: 0.09 + 0.0215 + 0.03.
  EXPECT_EQ(lane_blockers(Vec2::Zero(), Vec2(3.0, 0.0),
                          std::vector<TrackedRobot>{fixture::robot(1, false, Vec2(1.0, 0.141))},
                          0.09, 0.0215),
            1);
  EXPECT_EQ(lane_blockers(Vec2::Zero(), Vec2(3.0, 0.0),
                          std::vector<TrackedRobot>{fixture::robot(1, false, Vec2(1.0, 0.142))},
                          0.09, 0.0215),
            0);
  // The pass rating agrees: the blocked pass is certain to be intercepted.
  for (int i = 0; i < 3; ++i) {
    const PassRating r = rate_pass(w, fixture::model(), w.ball.position, w.ours[i].position,
                                   &w.ours[i], PassKind::kStraight);
    if (i == 2) {
      EXPECT_EQ(r.rating, 0.0);
      EXPECT_EQ(r.risk.risk, 1.0);
    } else {
      EXPECT_GT(r.rating, 0.3);
    }
  }
}

TEST(Pass, RatingIsTheProductOfItsTerms) {
  WorldState w = fixture::world(Division::kB);
  w.ours.push_back(fixture::robot(5, true, Vec2(1.5, 2.2), Vec2(0.5, -0.3)));
  w.theirs = {fixture::robot(1, false, Vec2(1.2, 0.0)), fixture::robot(2, false, Vec2(4.3, 0.1))};
  w.their_keeper = 2;
  const test::AllocationCounter counter;
  const PassRating r = rate_pass(w, fixture::model(), Vec2(-0.5, 0.0), Vec2(2.0, 1.8), &w.ours[0],
                                 PassKind::kStraight);
  EXPECT_EQ(counter.allocations(), 0u);
  ASSERT_TRUE(r.feasible);
  EXPECT_GT(r.risk.risk, 0.0);
  EXPECT_LT(r.risk.risk, 1.0);
  EXPECT_NEAR(r.shot_factor, 0.3 + 0.7 * r.shot.rating, 1e-12);
  EXPECT_EQ(r.rating, r.position_factor * r.safety_factor * r.receiver_factor * r.shot_factor);
}

}  // namespace
}  // namespace susano::ai
