// SuperStrategy: the strategy for every referee situation (and RUNNING for every possession).
#include <gtest/gtest.h>

#include <string_view>

#include "ai/strategies/super_strategy.h"

namespace susano::ai {
namespace {

std::string_view pick(SuperStrategy& s, GameSituation g, Possession p = Possession::kAmbiguous) {
  return s.select(g, p).name();
}

TEST(SuperStrategy, EveryRefereeSituationHasItsStrategy) {
  SuperStrategy s;
  EXPECT_EQ(pick(s, GameSituation::kHalt), "Halt");
  EXPECT_EQ(pick(s, GameSituation::kStop), "Stop");
  EXPECT_EQ(pick(s, GameSituation::kOurKickoffPrepare), "KickoffOurs");
  EXPECT_EQ(pick(s, GameSituation::kOurKickoff), "KickoffOurs");
  EXPECT_EQ(pick(s, GameSituation::kTheirKickoffPrepare), "KickoffTheirs");
  EXPECT_EQ(pick(s, GameSituation::kTheirKickoff), "KickoffTheirs");
  EXPECT_EQ(pick(s, GameSituation::kOurFreeKick), "FreeKickOurs");
  EXPECT_EQ(pick(s, GameSituation::kTheirFreeKick), "FreeKickTheirs");
  EXPECT_EQ(pick(s, GameSituation::kOurPenaltyPrepare), "PenaltyOurs");
  EXPECT_EQ(pick(s, GameSituation::kOurPenalty), "PenaltyOurs");
  EXPECT_EQ(pick(s, GameSituation::kTheirPenaltyPrepare), "PenaltyTheirs");
  EXPECT_EQ(pick(s, GameSituation::kTheirPenalty), "PenaltyTheirs");
  EXPECT_EQ(pick(s, GameSituation::kOurPlacement), "PlaceBall");
  EXPECT_EQ(pick(s, GameSituation::kTheirPlacement), "PlacementTheirs");
  EXPECT_EQ(pick(s, GameSituation::kTimeout), "Timeout");
}

TEST(SuperStrategy, NormalPlayIsTheRunningPlaceholderForEveryPossession) {
  SuperStrategy s;
  for (Possession p : {Possession::kFriend, Possession::kOpponent, Possession::kAmbiguous}) {
    EXPECT_EQ(pick(s, GameSituation::kRunning, p), "Running");
  }
}

}  // namespace
}  // namespace susano::ai
