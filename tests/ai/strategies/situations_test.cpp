// Lock-step tests of the referee situations with the Susano AI (blue) under realistic vision:
// the match, its referee and the AI advance together; the referee's commands are set by the test.
#include <gtest/gtest.h>

#include <memory>

#include "ai/susano_ai.h"
#include "ai_match.h"
#include "scenarios/scripted/controller_registry.h"
#include "sim/match.h"

namespace susano::ai::testing {
namespace {

constexpr double kTick = 0.015;  // [s] one match tick (3 x 5 ms)

/// A match of the AI (blue) against `opponent` (yellow), stepped by the test.
struct Harness {
  explicit Harness(std::uint64_t seed, const char* opponent = "idle",
                   Division division = Division::kB)
      : yellow(scenarios::make_controller(opponent, TeamColor::kYellow)),
        match(ai_match_config(division, 3600.0, seed), blue, *yellow),
        rules(TeamColor::kBlue, AiParams{}.robot.radius) {
    match.add_observer(rules);
  }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / kTick); ++i) match.tick();
  }
  /// The command now, and for how long the blue robots have been judged in it.
  void command(Referee_Command c, std::optional<Vec2> position = std::nullopt) {
    ASSERT_TRUE(match.referee().set_command(c, position));
  }
  double max_blue_speed() const {
    double v = 0.0;
    for (const sim::RobotState& r : match.simulator().robots()) {
      if (r.id.team == TeamColor::kBlue) v = std::max(v, r.velocity.norm());
    }
    return v;
  }
  SusanoAi blue;
  std::unique_ptr<Controller> yellow;
  sim::Match match;
  RuleObserver rules;
};

class Situations : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(Situations, HaltStopsEveryRobotWithinTheGrace) {
  Harness h(GetParam());
  h.command(Referee_Command_FORCE_START);
  h.run(4.0);  // the AI plays: robots are moving
  ASSERT_GT(h.max_blue_speed(), 0.3);
  h.command(Referee_Command_HALT);
  h.run(kGrace);
  for (int i = 0; i < 100; ++i) {
    h.match.tick();
    ASSERT_LT(h.max_blue_speed(), kHaltSpeed) << "tick " << i;
  }
  EXPECT_EQ(h.rules.report().halt_moving, 0) << h.rules.report().describe();
}

TEST_P(Situations, StopKeepsSlowAndAwayFromTheBall) {
  Harness h(GetParam());
  h.command(Referee_Command_FORCE_START);
  h.run(4.0);
  h.command(Referee_Command_STOP);
  h.run(8.0);
  const RuleReport& r = h.rules.report();
  EXPECT_EQ(r.stop_too_fast, 0) << r.describe();
  EXPECT_EQ(r.stop_too_close, 0) << r.describe();
  EXPECT_EQ(r.avoidable_fouls(), 0) << r.describe();
}

INSTANTIATE_TEST_SUITE_P(Seeds, Situations, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace susano::ai::testing
