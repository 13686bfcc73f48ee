// The radio link: commands arrive in order after the delay or are lost; robots report back; each
// loss has its own random stream.
#include <gtest/gtest.h>

#include <vector>

#include "sim/radio_link.h"
#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::local_command;
using testing::place_robot;

constexpr RobotId kBlue0{TeamColor::kBlue, 0};
constexpr RobotId kBlue1{TeamColor::kBlue, 1};

RobotCommand kick(std::uint32_t id, double speed) {
  RobotCommand c = local_command(id, 0.0, 0.0, 0.0);
  c.kick_speed = speed;
  return c;
}

TEST(RadioLink, WithoutDelayACommandArrivesAtOnce) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  RadioLink link(RadioRealism{}, 1);
  std::vector<std::string> errors;
  const std::vector<RobotCommand> commands = {local_command(0, 1.0, 0.0, 0.0),
                                              local_command(5, 1.0, 0.0, 0.0)};  // 5 is absent
  link.send(TeamColor::kBlue, commands, sim.time(), sim, errors);
  EXPECT_EQ(link.pending(), 0u);
  ASSERT_EQ(errors.size(), 1u);  // the absent robot's command, refused by the simulator
  EXPECT_NE(errors[0].find("robot 5"), std::string::npos) << errors[0];
  // The robot that got its command reports back.
  ASSERT_EQ(link.feedback(TeamColor::kBlue).size(), 1u);
  EXPECT_EQ(link.feedback(TeamColor::kBlue)[0].id, 0u);
  EXPECT_TRUE(link.feedback(TeamColor::kYellow).empty());
  sim.step();
  EXPECT_GT(sim.robot(kBlue0)->velocity.x(), 0.0);
}

TEST(RadioLink, ADelayedCommandArrivesInOrderWhenDue) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  RadioRealism realism;
  realism.command_delay = 0.012;
  RadioLink link(realism, 1);
  std::vector<std::string> errors;
  const RobotCommand first = local_command(0, 1.0, 0.0, 0.0);
  const RobotCommand second = local_command(0, 0.0, 1.0, 0.0);
  link.send(TeamColor::kBlue, std::span(&first, 1), 0.0, sim, errors);
  link.send(TeamColor::kBlue, std::span(&second, 1), 0.005, sim, errors);
  EXPECT_EQ(link.pending(), 2u);
  link.deliver(0.010, sim, errors);
  EXPECT_EQ(link.pending(), 2u);  // not due yet
  EXPECT_TRUE(link.feedback(TeamColor::kBlue).empty());
  link.deliver(0.015, sim, errors);
  EXPECT_EQ(link.pending(), 1u);  // the first
  link.deliver(0.020, sim, errors);
  EXPECT_EQ(link.pending(), 0u);
  EXPECT_EQ(link.feedback(TeamColor::kBlue).size(), 2u);
  EXPECT_TRUE(errors.empty());
}

TEST(RadioLink, ManyCommandsInFlightKeepTheirOrder) {
  // More than the ring holds at first: it grows and keeps the order.
  Simulator sim(division_b_config());
  for (std::uint32_t id = 0; id < 6; ++id)
    place_robot(sim, {TeamColor::kBlue, id}, 0.5 * id, 0.0, 0.0);
  RadioRealism realism;
  realism.command_delay = 1.0;
  RadioLink link(realism, 1);
  std::vector<std::string> errors;
  std::vector<RobotCommand> tick;
  for (std::uint32_t id = 0; id < 6; ++id) tick.push_back(local_command(id, 0.5, 0.0, 0.0));
  constexpr int kTicks = 100;
  for (int i = 0; i < kTicks; ++i) link.send(TeamColor::kBlue, tick, 0.01 * i, sim, errors);
  EXPECT_EQ(link.pending(), static_cast<std::size_t>(6 * kTicks));
  link.deliver(1.0 + 0.01 * (kTicks / 2) - 0.005, sim, errors);
  EXPECT_EQ(link.pending(), static_cast<std::size_t>(6 * (kTicks / 2)));
  const auto reports = link.feedback(TeamColor::kBlue);
  ASSERT_EQ(reports.size(), static_cast<std::size_t>(6 * (kTicks / 2)));
  for (std::size_t i = 0; i < reports.size(); ++i) EXPECT_EQ(reports[i].id, i % 6);
}

TEST(RadioLink, ReportsSayWhetherTheBallTouchesTheDribbler) {
  Simulator sim(division_b_config());
  testing::robot_with_ball_on_front(sim, kBlue0);
  place_robot(sim, kBlue1, 2.0, 2.0, 0.0);
  RadioLink link(RadioRealism{}, 1);
  std::vector<std::string> errors;
  const std::vector<RobotCommand> commands = {local_command(0, 0.0, 0.0, 0.0),
                                              local_command(1, 0.0, 0.0, 0.0)};
  link.send(TeamColor::kBlue, commands, sim.time(), sim, errors);
  const auto reports = link.feedback(TeamColor::kBlue);
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_TRUE(reports[0].dribbler_ball_contact);
  EXPECT_FALSE(reports[1].dribbler_ball_contact);
  link.clear_feedback();
  EXPECT_TRUE(link.feedback(TeamColor::kBlue).empty());
}

// Sends `count` kick commands one by one and says which were lost (by the link's events).
std::vector<bool> losses(const RadioRealism& realism, int count, std::uint64_t seed) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  RadioLink link(realism, seed);
  std::vector<std::string> errors;
  std::vector<bool> lost;
  for (int i = 0; i < count; ++i) {
    const RobotCommand c = kick(0, 1.0);
    link.send(TeamColor::kBlue, std::span(&c, 1), sim.time(), sim, errors);
    lost.push_back(!link.events().empty());
    if (!link.events().empty()) {
      EXPECT_EQ(link.events()[0].type, SimEventType::kCommandLost);
      EXPECT_EQ(link.events()[0].robot, kBlue0);
    }
    link.clear_events();
  }
  return lost;
}

TEST(RadioLink, LossesHaveTheirRatesAndTheirOwnStreams) {
  constexpr int kCommands = 4000;
  RadioRealism commands_only;
  commands_only.command_loss = 0.1;
  const std::vector<bool> a = losses(commands_only, kCommands, 3);
  int lost = 0;
  for (bool l : a) lost += l;
  EXPECT_NEAR(static_cast<double>(lost) / kCommands, 0.1, 0.01);
  // Losing reports as well leaves the lost commands as they were.
  RadioRealism both = commands_only;
  both.response_loss = 0.5;
  EXPECT_EQ(losses(both, kCommands, 3), a);
  EXPECT_NE(losses(commands_only, kCommands, 4), a);
}

TEST(RadioLink, LostReportsAreCounted) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  RadioRealism realism;
  realism.response_loss = 0.25;
  RadioLink link(realism, 9);
  std::vector<std::string> errors;
  constexpr int kCommands = 4000;
  for (int i = 0; i < kCommands; ++i) {
    const RobotCommand c = local_command(0, 0.0, 0.0, 0.0);
    link.send(TeamColor::kBlue, std::span(&c, 1), sim.time(), sim, errors);
  }
  const int reports = static_cast<int>(link.feedback(TeamColor::kBlue).size());
  EXPECT_EQ(reports + link.responses_lost(), kCommands);
  EXPECT_NEAR(static_cast<double>(link.responses_lost()) / kCommands, 0.25, 0.025);
}

}  // namespace
}  // namespace susano::sim
