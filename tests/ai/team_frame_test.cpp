// The team frame: our goal at -x whichever side we play on.
#include <gtest/gtest.h>

#include "ai/team_frame.h"
#include "common/geometry.h"

namespace susano::ai {
namespace {

TEST(TeamFrame, IdentityWhenOurGoalIsAtNegativeX) {
  const TeamFrame frame(false);
  EXPECT_EQ(frame.to_team(Vec2(1.5, -2.0)), Vec2(1.5, -2.0));
  EXPECT_DOUBLE_EQ(frame.to_team(0.5), 0.5);
}

TEST(TeamFrame, HalfTurnWhenOurGoalIsAtPositiveX) {
  const TeamFrame frame(true);
  // Our goal centre at +4.5 in the field frame is at -4.5 in the team frame.
  EXPECT_EQ(frame.to_team(Vec2(4.5, 0.0)), Vec2(-4.5, 0.0));
  EXPECT_EQ(frame.to_team(Vec2(1.0, 2.0)), Vec2(-1.0, -2.0));
  // Facing +x in the field frame is facing our own goal: -x, pi in the team frame.
  EXPECT_NEAR(std::abs(frame.to_team(0.0)), kPi, 1e-12);
  EXPECT_NEAR(frame.to_team(kPi / 2.0), -kPi / 2.0, 1e-12);
}

TEST(TeamFrame, RoundTrips) {
  for (bool flip : {false, true}) {
    const TeamFrame frame(flip);
    const Vec2 p(0.3, -1.7);
    EXPECT_TRUE(frame.to_field(frame.to_team(p)).isApprox(p));
    for (double a : {-3.0, -0.4, 0.0, 1.2, 3.1}) {
      EXPECT_NEAR(normalize_angle(frame.to_field(frame.to_team(a)) - a), 0.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace susano::ai
