// Tests of common/referee_situation: what each referee command means for either team, and the
// tracker that reads NORMAL_START in the light of the preparation before it.
#include "common/referee_situation.h"

#include <gtest/gtest.h>

namespace susano {
namespace {

/// INDIRECT_FREE_BLUE by number: the name is deprecated (common/proto/PROTOCOLS.md section 3.1).
constexpr auto kDeprecatedIndirectFreeBlue = static_cast<Referee_Command>(11);

Referee message(Referee_Command command, std::uint32_t counter) {
  Referee r;
  r.set_command(command);
  r.set_command_counter(counter);
  r.mutable_blue()->set_goalkeeper(2);
  r.mutable_yellow()->set_goalkeeper(5);
  return r;
}

struct Case {
  Referee_Command command;
  GameSituation blue;
  GameSituation yellow;
};

TEST(GameSituation, EachCommandForBothTeams) {
  const Case cases[] = {
      {Referee_Command_HALT, GameSituation::kHalt, GameSituation::kHalt},
      {Referee_Command_STOP, GameSituation::kStop, GameSituation::kStop},
      {Referee_Command_FORCE_START, GameSituation::kRunning, GameSituation::kRunning},
      {Referee_Command_NORMAL_START, GameSituation::kRunning, GameSituation::kRunning},
      {Referee_Command_PREPARE_KICKOFF_BLUE, GameSituation::kOurKickoffPrepare,
       GameSituation::kTheirKickoffPrepare},
      {Referee_Command_PREPARE_KICKOFF_YELLOW, GameSituation::kTheirKickoffPrepare,
       GameSituation::kOurKickoffPrepare},
      {Referee_Command_PREPARE_PENALTY_BLUE, GameSituation::kOurPenaltyPrepare,
       GameSituation::kTheirPenaltyPrepare},
      {Referee_Command_PREPARE_PENALTY_YELLOW, GameSituation::kTheirPenaltyPrepare,
       GameSituation::kOurPenaltyPrepare},
      {Referee_Command_DIRECT_FREE_BLUE, GameSituation::kOurFreeKick,
       GameSituation::kTheirFreeKick},
      {Referee_Command_DIRECT_FREE_YELLOW, GameSituation::kTheirFreeKick,
       GameSituation::kOurFreeKick},
      {Referee_Command_BALL_PLACEMENT_BLUE, GameSituation::kOurPlacement,
       GameSituation::kTheirPlacement},
      {Referee_Command_BALL_PLACEMENT_YELLOW, GameSituation::kTheirPlacement,
       GameSituation::kOurPlacement},
      {Referee_Command_TIMEOUT_BLUE, GameSituation::kTimeout, GameSituation::kTimeout},
      {Referee_Command_TIMEOUT_YELLOW, GameSituation::kTimeout, GameSituation::kTimeout},
      // Deprecated commands the game controller no longer sends: the safe reading.
      {kDeprecatedIndirectFreeBlue, GameSituation::kStop, GameSituation::kStop},
  };
  for (const Case& c : cases) {
    const Referee r = message(c.command, 1);
    EXPECT_EQ(game_situation(r, TeamColor::kBlue, std::nullopt), c.blue)
        << Referee_Command_Name(c.command);
    EXPECT_EQ(game_situation(r, TeamColor::kYellow, std::nullopt), c.yellow)
        << Referee_Command_Name(c.command);
  }
}

TEST(GameSituation, NormalStartAfterAPreparationIsTheKickOrThePenalty) {
  const Referee start = message(Referee_Command_NORMAL_START, 2);
  EXPECT_EQ(game_situation(start, TeamColor::kBlue, Referee_Command_PREPARE_KICKOFF_BLUE),
            GameSituation::kOurKickoff);
  EXPECT_EQ(game_situation(start, TeamColor::kYellow, Referee_Command_PREPARE_KICKOFF_BLUE),
            GameSituation::kTheirKickoff);
  EXPECT_EQ(game_situation(start, TeamColor::kYellow, Referee_Command_PREPARE_PENALTY_YELLOW),
            GameSituation::kOurPenalty);
  EXPECT_EQ(game_situation(start, TeamColor::kBlue, Referee_Command_PREPARE_PENALTY_YELLOW),
            GameSituation::kTheirPenalty);
}

TEST(GameSituation, NamesAreDistinct) {
  EXPECT_EQ(to_string(GameSituation::kOurFreeKick), "our_free_kick");
  EXPECT_EQ(to_string(GameSituation::kTheirPlacement), "their_placement");
  EXPECT_NE(to_string(GameSituation::kOurKickoff), to_string(GameSituation::kTheirKickoff));
}

TEST(RefereeSituationTracker, RemembersThePreparationForTheNormalStart) {
  RefereeSituationTracker yellow(TeamColor::kYellow);
  EXPECT_EQ(yellow.situation(), GameSituation::kHalt);  // before any message
  yellow.update(message(Referee_Command_STOP, 1));
  EXPECT_EQ(yellow.situation(), GameSituation::kStop);
  yellow.update(message(Referee_Command_PREPARE_KICKOFF_YELLOW, 2));
  EXPECT_EQ(yellow.situation(), GameSituation::kOurKickoffPrepare);
  // The same message again (the referee repeats its message) changes nothing.
  yellow.update(message(Referee_Command_PREPARE_KICKOFF_YELLOW, 2));
  yellow.update(message(Referee_Command_NORMAL_START, 3));
  EXPECT_EQ(yellow.situation(), GameSituation::kOurKickoff);
  yellow.update(message(Referee_Command_NORMAL_START, 3));
  EXPECT_EQ(yellow.situation(), GameSituation::kOurKickoff);
  // Another command in between forgets the preparation: a later NORMAL_START is running play.
  yellow.update(message(Referee_Command_STOP, 4));
  yellow.update(message(Referee_Command_NORMAL_START, 5));
  EXPECT_EQ(yellow.situation(), GameSituation::kRunning);
}

TEST(RefereeSituationTracker, KeeperSideAndDesignatedPositionInMetres) {
  RefereeSituationTracker blue(TeamColor::kBlue);
  RefereeSituationTracker yellow(TeamColor::kYellow);
  Referee r = message(Referee_Command_BALL_PLACEMENT_BLUE, 7);
  r.set_blue_team_on_positive_half(true);
  r.mutable_designated_position()->set_x(1500.0f);
  r.mutable_designated_position()->set_y(-250.0f);
  blue.update(r);
  yellow.update(r);
  EXPECT_EQ(blue.situation(), GameSituation::kOurPlacement);
  EXPECT_EQ(yellow.situation(), GameSituation::kTheirPlacement);
  EXPECT_EQ(blue.own_goalkeeper(), 2u);
  EXPECT_EQ(yellow.own_goalkeeper(), 5u);
  EXPECT_TRUE(blue.own_goal_on_positive_x());
  EXPECT_FALSE(yellow.own_goal_on_positive_x());
  ASSERT_TRUE(blue.designated_position());
  EXPECT_DOUBLE_EQ(blue.designated_position()->x(), 1.5);
  EXPECT_DOUBLE_EQ(blue.designated_position()->y(), -0.25);
  // A message without a designated position clears it.
  blue.update(message(Referee_Command_STOP, 8));
  EXPECT_FALSE(blue.designated_position());
}

}  // namespace
}  // namespace susano
