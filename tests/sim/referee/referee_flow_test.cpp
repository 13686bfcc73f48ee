// The game controller's flow driven by a real simulator or synthetic ground truth: goals and
// kickoffs, the ball leaving the field, placement, no progress, stages, external commands, and
// the Referee message itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/geometry.h"
#include "referee_test_util.h"
#include "sim/referee/ball_placement.h"
#include "sim/referee/game_events.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::Recorder;
using testing::SimHarness;
using testing::SyntheticHarness;

constexpr double kPi = std::numbers::pi;
constexpr RobotId kBlue0{TeamColor::kBlue, 0};
constexpr RobotId kBlue1{TeamColor::kBlue, 1};
constexpr RobotId kYellow0{TeamColor::kYellow, 0};
constexpr RobotId kYellow1{TeamColor::kYellow, 1};
constexpr double kMm = 1000.0;
/// GOAL_BLUE by number: the name is deprecated (PROTOCOLS.md section 3.1).
constexpr auto kDeprecatedGoalBlue = static_cast<Referee_Command>(15);

RefereeConfig division_b_referee() {
  return RefereeConfig::for_division(Division::kB);
}

RobotCommand kick_command(std::uint32_t id, double speed, double angle_deg = 0.0) {
  RobotCommand c = testing::local_command(id, 0.0, 0.0, 0.0);
  c.kick_speed = speed;
  c.kick_angle = angle_deg;
  return c;
}

/// Puts a robot at (x, y) facing `orientation` with the ball resting on its front.
void robot_with_ball(SimHarness& h, RobotId id, double x, double y, double orientation) {
  h.place_robot(id, x, y, orientation);
  const double reach =
      h.sim.config().specs(id.team).center_to_dribbler + h.sim.config().ball_radius;
  h.place_ball(x + reach * std::cos(orientation), y + reach * std::sin(orientation));
}

/// Kicks once: commands the kick until the kicker fired.
void kick(SimHarness& h, RobotId id, double speed, double angle_deg = 0.0) {
  bool kicked = false;
  for (int i = 0; i < 20 && !kicked; ++i) {
    for (int s = 0; s < testing::kStepsPerTick && !kicked; ++s) {
      ASSERT_FALSE(h.sim.command(id.team, kick_command(id.id, speed, angle_deg)).has_value());
      h.sim.step();
      for (const SimEvent& e : h.sim.events()) kicked |= e.type == SimEventType::kKick;
    }
  }
  ASSERT_TRUE(kicked);
}

Vec2 designated(const Referee& m) {
  return {m.designated_position().x() / kMm, m.designated_position().y() / kMm};
}

std::vector<Referee_Command> commands_after(const Recorder& r, std::uint32_t counter) {
  std::vector<Referee_Command> s;
  for (const auto& c : r.commands()) {
    if (c.counter > counter) s.push_back(c.command);
  }
  return s;
}

// ---- goals and kickoffs ------------------------------------------------------------------------

TEST(RefereeGoal, GoalThenKickoffForTheOtherTeam) {
  RefereeConfig rc = division_b_referee();
  constexpr std::uint64_t kEpoch = 1'700'000'000'000'000;
  rc.epoch_us = kEpoch;
  SimHarness h(division_b_config(), rc);
  h.place_robot(kBlue1, -1.0, 1.0, 0.0);
  h.place_robot(kYellow1, 1.0, -1.0, kPi);
  h.place_ball(3.9, 0.2, 3.0, 0.0);  // rolling into the goal at +x, which yellow defends
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  EXPECT_EQ(h.gc.stage(), Referee_Stage_NORMAL_FIRST_HALF);
  const std::uint32_t before = h.gc.message().command_counter();

  ASSERT_TRUE(h.run_until([&] { return h.gc.score(TeamColor::kBlue) == 1; }, 2.0));
  const GameEvent* goal = h.recorder.first(GameEvent::GOAL);
  ASSERT_NE(goal, nullptr);
  EXPECT_EQ(goal->goal().by_team(), ::Team::BLUE);
  EXPECT_EQ(h.recorder.count(GameEvent::INVALID_GOAL), 0);
  EXPECT_EQ(h.gc.message().blue().score(), 1u);
  EXPECT_EQ(h.gc.message().yellow().score(), 0u);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_PREPARE_KICKOFF_YELLOW);

  ASSERT_TRUE(
      h.run_until([&] { return h.gc.message().command() == Referee_Command_NORMAL_START; }, 15.0));
  EXPECT_EQ(
      commands_after(h.recorder, before),
      (std::vector<Referee_Command>{Referee_Command_STOP, Referee_Command_PREPARE_KICKOFF_YELLOW,
                                    Referee_Command_NORMAL_START}));
  // Counters increase by one per command; timestamps are simulated time in microseconds.
  for (const auto& c : h.recorder.commands()) {
    if (c.counter <= before) continue;
    EXPECT_EQ(c.timestamp, kEpoch + static_cast<std::uint64_t>(std::llround(c.time * 1e6)));
  }
  const auto& cs = h.recorder.commands();
  for (std::size_t i = 1; i < cs.size(); ++i) EXPECT_EQ(cs[i].counter, cs[i - 1].counter + 1);
  // The referee (the simulator) placed the ball on the centre mark for the kickoff.
  EXPECT_LT(h.sim.ball().position.norm(), 0.05);
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kKickoff);
  EXPECT_EQ(h.gc.message().packet_timestamp(),
            kEpoch + static_cast<std::uint64_t>(std::llround(h.gc.time() * 1e6)));
}

TEST(RefereeGoal, ChippedBallAboveTheLimitIsNoGoal) {
  SimHarness h(division_b_config(), division_b_referee());
  h.place_robot(kYellow1, -1.0, -1.0, 0.0);
  robot_with_ball(h, kBlue0, 3.3, 0.0, 0.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  kick(h, kBlue0, 3.0, 45.0);  // apex about 0.23 m, then a low hop into the goal
  h.place_robot(kBlue0, 0.0, 2.0, 0.0);
  ASSERT_TRUE(h.run_until(
      [&] {
        return h.recorder.count(GameEvent::INVALID_GOAL) > 0 ||
               h.recorder.count(GameEvent::GOAL) > 0;
      },
      3.0));
  const GameEvent* invalid = h.recorder.first(GameEvent::INVALID_GOAL);
  ASSERT_NE(invalid, nullptr);
  EXPECT_EQ(h.recorder.count(GameEvent::GOAL), 0);
  EXPECT_EQ(invalid->invalid_goal().by_team(), ::Team::BLUE);
  EXPECT_GT(invalid->invalid_goal().max_ball_height(), 0.15);
  EXPECT_EQ(h.gc.score(TeamColor::kBlue), 0u);
  // As if the ball crossed the goal line outside the goal: goal kick for yellow (rules 7).
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  const Vec2 p = designated(h.gc.message());
  EXPECT_NEAR(p.x(), 3.5, 1e-3);
  EXPECT_NEAR(std::abs(p.y()), 2.8, 1e-3);
}

// ---- ball leaving the field --------------------------------------------------------------------

TEST(RefereeBallOut, TouchLineExitGivesFreeKickToTheOpponentAtTheThrowInPosition) {
  SimHarness h(division_b_config(), division_b_referee());
  h.place_robot(kYellow1, -2.0, -1.0, 0.0);
  robot_with_ball(h, kBlue0, 1.0, 2.5, kPi / 2.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  kick(h, kBlue0, 2.0);
  ASSERT_TRUE(h.run_until(
      [&] { return h.recorder.count(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE) > 0; }, 2.0));
  const GameEvent* out = h.recorder.first(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  EXPECT_EQ(out->ball_left_field_touch_line().by_team(), ::Team::BLUE);
  EXPECT_EQ(out->ball_left_field_touch_line().by_bot(), 0u);
  EXPECT_NEAR(out->ball_left_field_touch_line().location().x(), 1.0, 0.05);
  const Referee& m = h.gc.message();
  EXPECT_EQ(m.command(), Referee_Command_STOP);
  EXPECT_EQ(m.next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  ASSERT_TRUE(m.has_designated_position());
  EXPECT_NEAR(m.designated_position().x(), 1000.0, 50.0);
  EXPECT_FLOAT_EQ(m.designated_position().y(), 2800.0);
  EXPECT_FALSE(m.blue().can_place_ball());
  EXPECT_FALSE(m.yellow().can_place_ball());
  const Vec2 target = designated(m);

  // The kicker steps back; the simulator places the ball; the free kick follows.
  h.place_robot(kBlue0, 1.0, 1.0, 0.0);
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_DIRECT_FREE_YELLOW; }, 10.0));
  EXPECT_LT((h.sim.ball().position - target).norm(), 0.01);
  EXPECT_FALSE(h.gc.message().has_designated_position());  // cleared by the free kick (GC)
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kFreeKick);
}

TEST(RefereeBallOut, GoalLineExitIsAGoalKickOrACornerKick) {
  // Blue attacks +x. Blue plays the ball over yellow's goal line: goal kick for yellow.
  {
    SimHarness h(division_b_config(), division_b_referee());
    robot_with_ball(h, kBlue0, 4.0, 1.0, 0.0);
    ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
    kick(h, kBlue0, 2.0);
    ASSERT_TRUE(h.run_until(
        [&] { return h.recorder.count(GameEvent::BALL_LEFT_FIELD_GOAL_LINE) > 0; }, 2.0));
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
    const Vec2 p = designated(h.gc.message());
    EXPECT_NEAR(p.x(), 4.5 - 1.0, 1e-3);  // rules 6.2.1
    EXPECT_NEAR(p.y(), 3.0 - 0.2, 1e-3);
  }
  // Yellow plays it over its own goal line: corner kick for blue.
  {
    SimHarness h(division_b_config(), division_b_referee());
    robot_with_ball(h, kYellow0, 4.0, 1.0, 0.0);
    ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
    kick(h, kYellow0, 2.0);
    ASSERT_TRUE(h.run_until(
        [&] { return h.recorder.count(GameEvent::BALL_LEFT_FIELD_GOAL_LINE) > 0; }, 2.0));
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_BLUE);
    const Vec2 p = designated(h.gc.message());
    EXPECT_NEAR(p.x(), 4.5 - 0.2, 1e-3);  // rules 6.2.2
    EXPECT_NEAR(p.y(), 3.0 - 0.2, 1e-3);
  }
}

TEST(RefereeBallOut, AimlessKickInDivisionB) {
  SimHarness h(division_b_config(), division_b_referee());
  robot_with_ball(h, kBlue0, -1.0, 1.0, 0.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  kick(h, kBlue0, 6.0);
  ASSERT_TRUE(h.run_until([&] { return h.recorder.count(GameEvent::AIMLESS_KICK) > 0; }, 4.0));
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  // Rules 6.2.3: the free kick is taken where the ball was kicked.
  const Vec2 p = designated(h.gc.message());
  EXPECT_NEAR(p.x(), -1.0 + 0.0965, 0.01);
  EXPECT_NEAR(p.y(), 1.0, 0.01);
}

// ---- placement by the teams --------------------------------------------------------------------

class TeamPlacement : public ::testing::Test {
 protected:
  TeamPlacement() : h(division_b_config(), team_placing_config()) {}
  static RefereeConfig team_placing_config() {
    RefereeConfig rc = division_b_referee();
    rc.automatic_ball_placement = false;
    return rc;
  }
  /// Blue kicks the ball over the touch line; yellow gets the free kick.
  void ball_out_by_blue() {
    h.place_robot(kYellow1, -2.0, -1.0, 0.0);
    robot_with_ball(h, kBlue0, 1.0, 2.5, kPi / 2.0);
    ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
    kick(h, kBlue0, 2.0);
    ASSERT_TRUE(h.run_until(
        [&] { return h.gc.message().command() == Referee_Command_BALL_PLACEMENT_YELLOW; }, 3.0));
    h.place_robot(kBlue0, -1.0, 0.0, 0.0);
  }
  SimHarness h;
};

TEST_F(TeamPlacement, SuccessContinuesWithTheFreeKick) {
  ball_out_by_blue();
  const std::uint32_t counter = h.gc.message().command_counter();
  const Referee& m = h.gc.message();
  EXPECT_TRUE(m.yellow().can_place_ball());
  EXPECT_EQ(m.next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  EXPECT_NEAR(m.current_action_time_remaining(), 30e6, 0.1e6);  // rules 5.2
  const Vec2 target = designated(m);
  h.run_for(1.0);
  h.place_ball(target.x() + 0.05, target.y());  // yellow's robots "placed" it
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_DIRECT_FREE_YELLOW; }, 5.0));
  const GameEvent* ok = h.recorder.first(GameEvent::PLACEMENT_SUCCEEDED);
  ASSERT_NE(ok, nullptr);
  EXPECT_EQ(ok->placement_succeeded().by_team(), ::Team::YELLOW);
  EXPECT_GT(ok->placement_succeeded().time_taken(), 2.0);  // not before 2 s (rules 5.2)
  EXPECT_NEAR(ok->placement_succeeded().precision(), 0.05, 0.01);
  EXPECT_EQ(
      commands_after(h.recorder, counter),
      (std::vector<Referee_Command>{Referee_Command_STOP, Referee_Command_DIRECT_FREE_YELLOW}));
  EXPECT_EQ(h.gc.message().yellow().ball_placement_failures(), 0u);
}

TEST_F(TeamPlacement, FailureHandsThePlacementToTheOtherTeamThenToTheReferee) {
  ball_out_by_blue();
  const std::uint32_t counter = h.gc.message().command_counter();
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_BALL_PLACEMENT_BLUE; }, 32.0));
  const GameEvent* failed = h.recorder.first(GameEvent::PLACEMENT_FAILED);
  ASSERT_NE(failed, nullptr);
  EXPECT_EQ(failed->placement_failed().by_team(), ::Team::YELLOW);
  EXPECT_NEAR(h.gc.time(), 30.0, 1.0);
  EXPECT_EQ(h.gc.message().yellow().ball_placement_failures(), 1u);
  // Blue fails as well: the referee (the simulator) places the ball; the original free kick.
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_DIRECT_FREE_YELLOW; }, 45.0));
  EXPECT_EQ(h.recorder.count(GameEvent::PLACEMENT_FAILED), 2);
  EXPECT_EQ(h.gc.message().blue().ball_placement_failures(), 1u);
  EXPECT_EQ(
      commands_after(h.recorder, counter),
      (std::vector<Referee_Command>{Referee_Command_STOP, Referee_Command_BALL_PLACEMENT_BLUE,
                                    Referee_Command_STOP, Referee_Command_DIRECT_FREE_YELLOW}));
}

// ---- no progress -------------------------------------------------------------------------------

TEST(RefereeNoProgress, ForceStartAfterTenSecondsWithoutProgress) {
  SimHarness h(division_b_config(), division_b_referee());
  h.place_robot(kBlue1, -2.0, 1.0, 0.0);
  h.place_robot(kYellow1, 2.0, -1.0, kPi);
  h.place_ball(1.0, 1.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  const std::uint32_t counter = h.gc.message().command_counter();
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::NO_PROGRESS_IN_GAME) > 0; }, 11.0));
  const GameEvent* e = h.recorder.first(GameEvent::NO_PROGRESS_IN_GAME);
  EXPECT_NEAR(e->no_progress_in_game().time(), 10.0, 0.1);  // rules 8.1, division B
  EXPECT_NEAR(h.gc.time(), 10.0, 0.1);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_FORCE_START);
  ASSERT_TRUE(
      h.run_until([&] { return h.gc.message().command() == Referee_Command_FORCE_START; }, 5.0));
  EXPECT_EQ(commands_after(h.recorder, counter),
            (std::vector<Referee_Command>{Referee_Command_STOP, Referee_Command_FORCE_START}));
}

TEST(RefereeNoProgress, FreeKickNotTakenPutsTheBallInPlay) {
  SyntheticHarness h(division_b_referee());
  h.add_robot(TeamColor::kBlue, 1, -1.0, 0.0);
  h.add_robot(TeamColor::kYellow, 1, 2.0, 0.0);
  h.ball.position = {0.5, 0.5};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_DIRECT_FREE_BLUE));
  h.run_for(9.9);
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kFreeKick);
  // Rules 5.4: after 10 s (division B) the ball is in play; the command stays, no event.
  h.run_for(0.2);
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kRunning);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_DIRECT_FREE_BLUE);
  EXPECT_TRUE(h.recorder.events().empty());
  // Then the no-progress rule applies.
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::NO_PROGRESS_IN_GAME) > 0; }, 11.0));
}

// ---- stages ------------------------------------------------------------------------------------

TEST(RefereeStages, HalfTimeAndSecondHalfWithSideSwitch) {
  RefereeConfig rc = division_b_referee();
  rc.half_duration = 5.0;
  rc.half_time_duration = 3.0;
  SyntheticHarness h(rc);
  h.add_robot(TeamColor::kBlue, 1, -1.0, 0.3);
  h.add_robot(TeamColor::kYellow, 1, 1.0, -0.3);
  const Referee& m = h.gc.message();
  EXPECT_EQ(m.stage(), Referee_Stage_NORMAL_FIRST_HALF_PRE);
  EXPECT_EQ(m.command(), Referee_Command_HALT);
  EXPECT_EQ(m.next_command(), Referee_Command_PREPARE_KICKOFF_BLUE);
  EXPECT_FALSE(m.blue_team_on_positive_half());
  EXPECT_EQ(m.stage_time_left(), 5'000'000);

  ASSERT_TRUE(h.run_until([&] { return h.gc.stage() == Referee_Stage_NORMAL_FIRST_HALF; }, 10.0));
  EXPECT_EQ(h.recorder.command_sequence(),
            (std::vector<Referee_Command>{Referee_Command_HALT, Referee_Command_STOP,
                                          Referee_Command_PREPARE_KICKOFF_BLUE,
                                          Referee_Command_NORMAL_START}));
  const double first_half_start = h.time;
  // The ball stays on the centre mark: the half's clock runs during NORMAL_START.
  ASSERT_TRUE(h.run_until([&] { return h.gc.stage() == Referee_Stage_NORMAL_HALF_TIME; }, 6.0));
  EXPECT_NEAR(h.time - first_half_start, 5.0, 0.05);
  EXPECT_EQ(m.command(), Referee_Command_HALT);
  EXPECT_TRUE(m.blue_team_on_positive_half());
  EXPECT_NEAR(m.stage_time_left(), 3e6, 0.02e6);
  // The teams change ends during the break.
  h.robot(TeamColor::kBlue, 1).position = {1.0, 0.3};
  h.robot(TeamColor::kYellow, 1).position = {-1.0, -0.3};

  ASSERT_TRUE(
      h.run_until([&] { return h.gc.stage() == Referee_Stage_NORMAL_SECOND_HALF_PRE; }, 4.0));
  EXPECT_EQ(m.command(), Referee_Command_HALT);
  EXPECT_EQ(m.next_command(), Referee_Command_PREPARE_KICKOFF_YELLOW);
  ASSERT_TRUE(h.run_until([&] { return h.gc.stage() == Referee_Stage_NORMAL_SECOND_HALF; }, 10.0));
  EXPECT_EQ(m.command(), Referee_Command_NORMAL_START);
  ASSERT_TRUE(h.run_until([&] { return h.gc.stage() == Referee_Stage_POST_GAME; }, 6.0));
  EXPECT_EQ(m.command(), Referee_Command_HALT);
  const std::uint32_t counter = m.command_counter();
  h.run_for(5.0);
  EXPECT_EQ(m.command_counter(), counter);  // the match is over
}

// ---- external commands -------------------------------------------------------------------------

TEST(RefereeCommands, ExternalCommandsAreAppliedAtOnce) {
  SyntheticHarness h(division_b_referee());
  h.add_robot(TeamColor::kBlue, 1, -1.0, 0.0);
  h.add_robot(TeamColor::kYellow, 1, 1.0, 0.0);
  h.ball.position = {0.5, -0.5};
  const Referee& m = h.gc.message();

  ASSERT_TRUE(h.gc.set_command(Referee_Command_HALT));
  h.run_for(5.0);  // an outside HALT stays
  EXPECT_EQ(m.command(), Referee_Command_HALT);

  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  EXPECT_EQ(m.command(), Referee_Command_STOP);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_DIRECT_FREE_BLUE));
  EXPECT_EQ(m.command(), Referee_Command_DIRECT_FREE_BLUE);
  EXPECT_EQ(h.gc.stage(), Referee_Stage_NORMAL_FIRST_HALF);
  EXPECT_FALSE(m.has_next_command());
  EXPECT_NEAR(m.current_action_time_remaining(), 10e6, 1.0);  // rules 5.4, division B
  h.tick();
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kFreeKick);
  h.ball.position.x() += 0.06;  // the ball moved 0.05: in play (rules 5.4)
  h.tick();
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kRunning);

  const std::uint32_t counter = m.command_counter();
  EXPECT_FALSE(h.gc.set_command(kDeprecatedGoalBlue));
  EXPECT_FALSE(h.gc.set_command(Referee_Command_BALL_PLACEMENT_BLUE));  // needs a position
  EXPECT_EQ(m.command_counter(), counter);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_BALL_PLACEMENT_BLUE, Vec2(1.0, -2.0)));
  EXPECT_EQ(m.command_counter(), counter + 1);
  EXPECT_FLOAT_EQ(m.designated_position().x(), 1000.0f);
  EXPECT_FLOAT_EQ(m.designated_position().y(), -2000.0f);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_TIMEOUT_YELLOW));
  EXPECT_EQ(m.yellow().timeouts(), 3u);
  h.run_for(2.0);
  EXPECT_NEAR(m.yellow().timeout_time(), 298e6, 0.05e6);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  EXPECT_EQ(m.command(), Referee_Command_FORCE_START);
  EXPECT_FALSE(m.has_designated_position());
}

TEST(RefereeCommands, ExternalGameEventsAreAppliedAndReported) {
  SyntheticHarness h(division_b_referee());
  h.ball.position = {1.0, 2.9};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.tick();
  h.gc.add_game_event(game_events::ball_left_field(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE,
                                                   RobotId{TeamColor::kBlue, 3}, {1.0, 3.05}));
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  ASSERT_EQ(h.gc.message().game_events_size(), 1);
  EXPECT_TRUE(h.gc.message().game_events(0).has_created_timestamp());
  EXPECT_TRUE(h.gc.message().game_events(0).has_id());
  h.tick();  // reported with the next update
  ASSERT_EQ(h.gc.new_game_events().size(), 1u);
  EXPECT_EQ(h.gc.new_game_events()[0].type(), GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  h.tick();
  EXPECT_TRUE(h.gc.new_game_events().empty());
}

// ---- the message -------------------------------------------------------------------------------

void expect_complete(const Referee& m) {
  ASSERT_TRUE(m.IsInitialized()) << m.InitializationErrorString();
  std::string bytes;
  ASSERT_TRUE(m.SerializeToString(&bytes));
  Referee back;
  ASSERT_TRUE(back.ParseFromString(bytes));
  EXPECT_EQ(back.SerializeAsString(), bytes);
}

TEST(RefereeMessage, AlwaysCompleteAndSerializable) {
  RefereeConfig rc = division_b_referee();
  rc.team(TeamColor::kBlue) = TeamConfig{"Susano", 3, true};
  rc.team(TeamColor::kYellow) = TeamConfig{"Opponents", 5, true};
  rc.source_identifier = "test-gc";
  rc.match_type = FRIENDLY;
  SimHarness h(division_b_config(), rc);
  const Referee& m = h.gc.message();
  expect_complete(m);
  EXPECT_EQ(m.source_identifier(), "test-gc");
  EXPECT_EQ(m.match_type(), FRIENDLY);
  EXPECT_EQ(m.command_counter(), 0u);
  EXPECT_EQ(m.blue().name(), "Susano");
  EXPECT_EQ(m.blue().goalkeeper(), 3u);
  EXPECT_EQ(m.yellow().goalkeeper(), 5u);
  for (const auto* team : {&m.blue(), &m.yellow()}) {
    EXPECT_EQ(team->timeouts(), 4u);                // rules 4.4.2
    EXPECT_EQ(team->timeout_time(), 300'000'000u);  // 300 s in us
    EXPECT_EQ(team->max_allowed_bots(), 6u);        // division B
    EXPECT_EQ(team->yellow_cards(), 0u);
    EXPECT_EQ(team->red_cards(), 0u);
    EXPECT_EQ(team->foul_counter(), 0u);
    EXPECT_TRUE(team->has_ball_placement_failures());
    EXPECT_TRUE(team->has_can_place_ball());
  }
  EXPECT_TRUE(m.has_designated_position());  // the first kickoff's centre mark
  EXPECT_TRUE(m.has_current_action_time_remaining());
  EXPECT_TRUE(m.has_blue_team_on_positive_half());
  // Through a goal and a restart, every message stays complete.
  h.place_robot(kBlue1, -1.0, 1.0, 0.0);
  h.place_robot(kYellow1, 1.0, -1.0, kPi);
  h.place_ball(3.9, 0.2, 3.0, 0.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  for (int i = 0; i < 600; ++i) {
    h.tick();
    expect_complete(m);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_EQ(m.blue().score(), 1u);
}

TEST(RefereeMatch, IdleRobotsPlayAShortMatchToTheEnd) {
  RefereeConfig rc = division_b_referee();
  rc.half_duration = 30.0;
  rc.half_time_duration = 5.0;
  SimHarness h(division_b_config(), rc);
  h.place_robot(kBlue0, -4.3, 0.0, 0.0);
  h.place_robot(kBlue1, -1.0, 1.0, 0.0);
  h.place_robot(kYellow0, 4.3, 0.0, kPi);
  h.place_robot(kYellow1, 1.0, -1.0, kPi);
  std::vector<Referee_Stage> stages{h.gc.stage()};
  for (int i = 0; i < 10000 && h.gc.stage() != Referee_Stage_POST_GAME; ++i) {
    h.tick();
    if (h.gc.stage() != stages.back()) {
      stages.push_back(h.gc.stage());
      if (h.gc.stage() == Referee_Stage_NORMAL_HALF_TIME) {
        // The robot handlers carry the robots to their new half during the break.
        for (const RobotState& r :
             std::vector<RobotState>(h.sim.robots().begin(), h.sim.robots().end())) {
          h.place_robot(r.id, -r.position.x(), -r.position.y(), r.orientation + kPi);
        }
      }
    }
    ASSERT_TRUE(h.gc.message().IsInitialized());
  }
  EXPECT_EQ(stages, (std::vector<Referee_Stage>{
                        Referee_Stage_NORMAL_FIRST_HALF_PRE, Referee_Stage_NORMAL_FIRST_HALF,
                        Referee_Stage_NORMAL_HALF_TIME, Referee_Stage_NORMAL_SECOND_HALF_PRE,
                        Referee_Stage_NORMAL_SECOND_HALF, Referee_Stage_POST_GAME}));
  // Nobody plays the ball: kickoffs time out (rules 5.4), then no progress (rules 8.1).
  EXPECT_GE(h.recorder.count(GameEvent::NO_PROGRESS_IN_GAME), 2);
  EXPECT_EQ(h.recorder.count(GameEvent::GOAL), 0);
  EXPECT_EQ(h.gc.foul_count(TeamColor::kBlue) + h.gc.foul_count(TeamColor::kYellow), 0u);
}

TEST(RefereeMessage, Deterministic) {
  const auto run = [] {
    SimHarness h(division_b_config(), division_b_referee());
    h.place_robot(kBlue1, -1.0, 1.0, 0.0);
    h.place_robot(kYellow1, 1.0, -1.0, kPi);
    h.place_ball(3.9, 0.2, 3.0, 0.0);
    EXPECT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
    std::string all;
    for (int i = 0; i < 700; ++i) {
      h.tick();
      all += h.gc.message().SerializeAsString();
    }
    return all;
  };
  EXPECT_EQ(run(), run());
}

TEST(RefereeConfigValidation, RejectsBadValues) {
  RefereeConfig rc = division_b_referee();
  EXPECT_FALSE(rc.validate().has_value());
  rc.half_duration = -1.0;
  ASSERT_TRUE(rc.validate().has_value());
  EXPECT_NE(rc.validate()->find("half_duration"), std::string::npos);
  EXPECT_THROW(RefereeEngine{rc}, std::invalid_argument);
  rc = division_b_referee();
  rc.team(TeamColor::kBlue).goalkeeper = 16;
  EXPECT_TRUE(rc.validate().has_value());
}

}  // namespace
}  // namespace susano::sim
