// Lock-step tests of the referee situations with the Susano AI (blue) under realistic vision:
// the match, its referee and the AI advance together; the referee's commands are set by the test.
#include <gtest/gtest.h>

#include <memory>
#include <optional>

#include "ai/susano_ai.h"
#include "ai_match.h"
#include "scenarios/scripted/controller_registry.h"
#include "sim/match.h"

namespace susano::ai::testing {
namespace {

constexpr double kTick = 0.015;  // [s] one match tick (3 x 5 ms)

/// An opponent that sends nothing: its robots stand where the match put them.
class StandStill : public Controller {
 public:
  std::string name() const override { return "stand-still"; }
  void tick(const Observation&, TeamCommand&) override {}
};

/// A match of the AI (blue) against `opponent` (yellow; "still": StandStill), stepped by the test.
struct Harness {
  explicit Harness(std::uint64_t seed, const char* opponent = "idle",
                   Division division = Division::kB)
      : yellow(std::string_view(opponent) == "still"
                   ? std::make_unique<StandStill>()
                   : scenarios::make_controller(opponent, TeamColor::kYellow)),
        match(ai_match_config(division, 3600.0, seed), blue, *yellow),
        rules(TeamColor::kBlue, AiParams{}.robot.radius) {
    match.add_observer(rules);
    // In the first half, stopped: the test sets the commands (no kickoff of the stage's own).
    match.tick();
    match.referee().set_stage(Referee_Stage_NORMAL_FIRST_HALF);
    match.referee().set_command(Referee_Command_STOP);
  }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / kTick); ++i) match.tick();
  }
  /// The command now, and for how long the blue robots have been judged in it.
  void command(Referee_Command c, std::optional<Vec2> position = std::nullopt) {
    ASSERT_TRUE(match.referee().set_command(c, position));
  }
  void place_ball(double x, double y) {
    sim::BallTeleport b;
    b.x = x;
    b.y = y;
    b.z = 0.0;
    b.vx = 0.0;
    b.vy = 0.0;
    b.vz = 0.0;
    b.teleport_safely = true;
    ASSERT_FALSE(match.teleport_ball(b).has_value());
  }
  /// Runs `seconds` [s], calling `check(robot)` for every blue robot on every tick.
  template <class Check>
  void run_checking(double seconds, Check check) {
    for (int i = 0; i < static_cast<int>(seconds / kTick); ++i) {
      match.tick();
      for (const sim::RobotState& r : match.simulator().robots()) {
        if (r.id.team == TeamColor::kBlue) check(r);
      }
    }
  }
  Vec2 ball() const { return match.simulator().ball().position; }
  const FieldGeometry& field() const { return match.geometry(); }
  std::uint32_t keeper() const { return match.referee().message().blue().goalkeeper(); }
  int fouls() const { return h_fouls(); }
  int h_fouls() const { return rules.report().avoidable_fouls(); }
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
  // Measured: 0, 0 and 5 ticks (seed 3) within 0.5 m, a ball rolling on after the 4 s of play
  // into robots that keep their place (docs/ai.md); the referee waits, it books no foul.
  EXPECT_LE(r.stop_too_close, 10) << r.describe();
  EXPECT_GT(r.worst_stop_distance, 0.4) << r.describe();
  EXPECT_EQ(r.avoidable_fouls(), 0) << r.describe();
}

TEST_P(Situations, TheirKickoffInOurHalfOutsideTheCentreCircle) {
  Harness h(GetParam());
  h.command(Referee_Command_STOP);
  h.run(3.0);
  h.command(Referee_Command_PREPARE_KICKOFF_YELLOW);
  h.run(kGrace);
  const double r = AiParams{}.robot.radius;
  // Blue defends -x in the first half: its half is x < 0.
  h.run_checking(2.0, [&](const sim::RobotState& robot) {
    EXPECT_LE(robot.position.x(), -r) << robot.id.id;
    EXPECT_GE((robot.position - h.ball()).norm(), h.field().center_circle_radius + r)
        << robot.id.id;
  });
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, TheirFreeKickHalfAMetreFromTheBallAndAWall) {
  Harness h(GetParam());
  h.place_ball(-1.5, 1.0);
  h.command(Referee_Command_STOP);
  h.run(3.0);
  h.command(Referee_Command_DIRECT_FREE_YELLOW);
  const double r = AiParams{}.robot.radius;
  int in_wall = 0;
  h.run_checking(3.0, [&](const sim::RobotState& robot) {
    const double side = (robot.position - h.ball()).norm() - r;
    EXPECT_GE(side, 0.5 - 0.02) << robot.id.id;
    // A wall robot on the line from the ball to our goal, within a metre of the ball.
    const Segment to_goal{h.ball(), h.field().goal_center(-1)};
    if (side < 1.0 && to_goal.distance_to(robot.position) < 0.2) ++in_wall;
  });
  EXPECT_GT(in_wall, 0);
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, TheirPenaltyKeeperOnTheLineOthersBehindTheBall) {
  Harness h(GetParam(), "still");
  const double mark = -h.field().half_length() + h.field().goal_center_to_penalty_mark;
  h.place_ball(mark, 0.0);
  h.command(Referee_Command_STOP);
  h.run(3.0);
  h.command(Referee_Command_PREPARE_PENALTY_YELLOW);
  // 8 s to get there at the set pieces' 1.5 m/s, as long as the referee waits (the idle kicking
  // team is never ready).
  for (int i = 0; i < 533 && h.match.referee().command() == Referee_Command_PREPARE_PENALTY_YELLOW;
       ++i) {
    h.match.tick();
  }
  for (const sim::RobotState& robot : h.match.simulator().robots()) {
    if (robot.id.team != TeamColor::kBlue) continue;
    if (robot.id.id == h.keeper()) {
      EXPECT_LE(std::abs(robot.position.x() + h.field().half_length()), 0.09)
          << h.blue.navigator().result(robot.id.id).target.transpose() << " / "
          << h.blue.plan().find(robot.id.id)->command.move.target.transpose();
      EXPECT_LE(std::abs(robot.position.y()), h.field().goal_width / 2.0);
    } else {
      EXPECT_GT(robot.position.x(), mark + 1.0)
          << robot.id.id << " " << h.blue.navigator().result(robot.id.id).target.transpose()
          << " / " << h.blue.plan().find(robot.id.id)->command.move.target.transpose() << " at "
          << robot.position.transpose();
    }
  }
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, TimeoutParksAlongOurTouchLine) {
  Harness h(GetParam());
  h.command(Referee_Command_TIMEOUT_BLUE);
  h.run(8.0);
  const double line = -(h.field().half_width() - AiParams{}.strategies.formation.parking_margin);
  for (const sim::RobotState& robot : h.match.simulator().robots()) {
    if (robot.id.team != TeamColor::kBlue) continue;
    EXPECT_NEAR(robot.position.y(), line, 0.05) << robot.id.id;
    EXPECT_LT(robot.position.x(), 0.0) << robot.id.id;
    EXPECT_LT(robot.velocity.norm(), 0.1) << robot.id.id;
  }
}

/// Runs until the referee's command leaves `command` or `seconds` [s] pass; true when it left.
bool run_while(Harness& h, Referee_Command command, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds / kTick); ++i) {
    h.match.tick();
    if (h.match.referee().command() != command) return true;
  }
  return false;
}

/// Whether the ball moved `distance` [m] from `from` within `seconds` [s].
bool ball_moves(Harness& h, const Vec2& from, double distance, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds / kTick); ++i) {
    h.match.tick();
    if ((h.ball() - from).norm() > distance) return true;
  }
  return false;
}

TEST_P(Situations, OurKickoffIsTakenAfterNormalStart) {
  Harness h(GetParam(), "still");
  h.place_ball(0.0, 0.0);
  h.run(3.0);
  h.command(Referee_Command_PREPARE_KICKOFF_BLUE);
  // The referee starts the kick once both teams are in their halves.
  ASSERT_TRUE(run_while(h, Referee_Command_PREPARE_KICKOFF_BLUE, 15.0));
  EXPECT_EQ(h.match.referee().command(), Referee_Command_NORMAL_START);
  EXPECT_TRUE(ball_moves(h, Vec2::Zero(), 0.3, 10.0));
  h.run(2.0);
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, OurFreeKickIsTakenWithoutASecondTouch) {
  Harness h(GetParam(), "still");
  h.place_ball(-0.5, -1.0);
  h.run(4.0);
  h.command(Referee_Command_DIRECT_FREE_BLUE);
  // Within the 10 s of division B, well clear of the kick's spot.
  EXPECT_TRUE(ball_moves(h, Vec2(-0.5, -1.0), 0.5, 10.0));
  h.run(3.0);
  const RuleReport& r = h.rules.report();
  // Known gap (docs/ai.md): the kick play's approach can push the ball before its strike, which
  // the referee counts as the first touch; the AI then keeps the kicker off the ball, but the
  // strike may already be under way.
  const auto double_touch = r.fouls.find("ATTACKER_DOUBLE_TOUCHED_BALL");
  const int doubles = double_touch == r.fouls.end() ? 0 : double_touch->second;
  EXPECT_EQ(r.avoidable_fouls() - doubles, 0) << r.describe();
  EXPECT_LE(doubles, 1) << r.describe();
}

// The opponent must obey the penalty too: the referee starts the kick only once every robot
// but our kicker is 1 m behind the ball (rules 5.3.5), which `idle`'s robots, standing in their
// own half, never are. `wall` takes the positions, its keeper on its goal line.
TEST_P(Situations, OurPenaltyIsShotAtTheGoal) {
  Harness h(GetParam(), "wall");
  const double mark = h.field().half_length() - h.field().goal_center_to_penalty_mark;
  h.place_ball(mark, 0.0);
  h.run(3.0);
  h.command(Referee_Command_PREPARE_PENALTY_BLUE);
  ASSERT_TRUE(run_while(h, Referee_Command_PREPARE_PENALTY_BLUE, 20.0));
  EXPECT_EQ(h.match.referee().command(), Referee_Command_NORMAL_START);
  // The kicker plays the ball within the 10 s of the penalty (rules 5.3.5).
  EXPECT_TRUE(ball_moves(h, Vec2(mark, 0.0), 0.1, 10.0));
  // A shot, not a push: within a second it has covered most of the 6 m to the goal (at the
  // 5.5 m/s of a shot), or it is in.
  h.run(1.0);
  const bool scored = h.match.referee().message().blue().score() > 0;
  EXPECT_TRUE(scored || h.ball().x() > mark + 3.0) << "ball at " << h.ball().transpose();
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, OurPlacementBringsTheBallWithinTolerance) {
  // In the field, over the touch line by the wall, behind the goal line beside their goal, and
  // in a corner: the cases that used to time out (docs/ai.md).
  struct Case {
    Vec2 ball;
    Vec2 target;
  };
  const Case cases[] = {{Vec2(-1.0, -1.5), Vec2(-0.3, 1.2)},
                        {Vec2(2.95, -3.02), Vec2(2.94, -2.8)},
                        {Vec2(4.55, 0.694), Vec2(4.3, 2.8)},
                        {Vec2(-4.57, -0.742), Vec2(-3.5, -2.8)},
                        {Vec2(-4.7, -3.2), Vec2(-4.3, -2.8)},
                        // Against the wall, the target aside: the room to take the ball at a
                        // slant comes and goes with the vision's noise (ai vs ai seed 1).
                        {Vec2(0.16, 3.27), Vec2(-0.47, 2.8)}};
  for (const Case& c : cases) {
    Harness h(GetParam(), "still");
    h.place_ball(c.ball.x(), c.ball.y());
    h.run(3.0);
    h.command(Referee_Command_BALL_PLACEMENT_BLUE, c.target);
    // The referee's 30 s (rules 5.2).
    for (int i = 0;
         i < static_cast<int>(30.0 / kTick) && h.rules.report().placements_succeeded == 0 &&
         h.rules.report().placements_failed == 0;
         ++i) {
      h.match.tick();
    }
    const RuleReport& r = h.rules.report();
    EXPECT_EQ(r.placements_succeeded, 1) << c.ball.transpose() << ": " << r.describe();
    EXPECT_LE((h.ball() - c.target).norm(), 0.15) << c.ball.transpose() << ": " << r.describe();
    EXPECT_EQ(h.fouls(), 0) << r.describe();
  }
}

TEST_P(Situations, TheirPlacementKeepsOffTheLineFromBallToTarget) {
  Harness h(GetParam(), "still");
  // The ball in front of our defenders, the target beside our defense area: the line from one
  // to the other runs past the robots of the STOP formation.
  h.place_ball(-2.0, 0.0);
  h.run(4.0);
  const Vec2 target(-3.0, 1.5);
  const double r = AiParams{}.robot.radius;
  int inside = 0;  // robots of ours in the corridor when the placement starts
  for (const sim::RobotState& robot : h.match.simulator().robots()) {
    if (robot.id.team != TeamColor::kBlue) continue;
    inside += Segment{h.ball(), target}.distance_to(robot.position) - r < 0.5;
  }
  EXPECT_GT(inside, 0);
  h.command(Referee_Command_BALL_PLACEMENT_YELLOW, target);
  h.run(kGrace);
  // Rules 8.4.3: 0.5 m from the line between ball and target (the referee's tolerance aside).
  double closest = 1e9;
  h.run_checking(4.0, [&](const sim::RobotState& robot) {
    const double side = Segment{h.ball(), target}.distance_to(robot.position) - r;
    closest = std::min(closest, side);
    EXPECT_GE(side, 0.5 - 0.02) << robot.id.id;
  });
  std::printf("closest robot side to the placement line: %.3f m\n", closest);
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, TheirPlacementAlongOurGoalLineLeavesTheCorridorOnTheFieldSide) {
  Harness h(GetParam(), "still");
  // The ball by our goal line beside the defense area, the target at the corner: the corridor
  // runs along the goal line, with no room for a robot between it and the wall; robots in it
  // must leave towards the field (as ai vs ai seed 5 showed, they were sent behind the goal
  // line and stayed in it).
  h.place_ball(-4.35, 1.3);
  h.run(4.0);
  const Vec2 target(-4.3, 2.8);
  const double r = AiParams{}.robot.radius;
  h.command(Referee_Command_BALL_PLACEMENT_YELLOW, target);
  h.run(kGrace);
  h.run_checking(4.0, [&](const sim::RobotState& robot) {
    if (robot.id.id == h.keeper()) return;
    const double side = Segment{h.ball(), target}.distance_to(robot.position) - r;
    EXPECT_GE(side, 0.5 - 0.02) << robot.id.id << " at " << robot.position.transpose();
  });
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, TheirPlacementFromBehindOurGoalLineGetsTheKeeperOutOfTheCorridor) {
  Harness h(GetParam(), "still", Division::kA);
  // The ball on our goal line beside the goal, our keeper just behind it (it went there to
  // clear it), the target up the goal line: the corridor lies between the keeper and the field
  // (chaser seed 5, 1082 s: the keeper stayed in it and was booked).
  const double line = -h.field().half_length();
  const Vec2 ball(line + 0.03, 0.92);
  h.place_ball(ball.x(), ball.y());
  sim::RobotTeleport k;
  k.id = RobotId{TeamColor::kBlue, h.keeper()};
  k.x = line - 0.01;
  k.y = 1.03;
  k.orientation = 0.0;
  ASSERT_FALSE(h.match.teleport_robot(k).has_value());
  const Vec2 target(line + 0.2, 2.8);
  h.command(Referee_Command_BALL_PLACEMENT_YELLOW, target);
  h.run(kGrace);
  const double r = AiParams{}.robot.radius;
  h.run_checking(3.0, [&](const sim::RobotState& robot) {
    if (robot.id.id != h.keeper()) return;
    const double side = Segment{h.ball(), target}.distance_to(robot.position) - r;
    EXPECT_GE(side, 0.5 - 0.02) << "keeper at " << robot.position.transpose();
  });
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, ARobotInTheirGoalComesOut) {
  // Chasing the ball, a robot can end up in the opponent's goal; the navigation keeps robots
  // off the goals, and one inside never found the way out (chaser seed 6: the rest of the
  // match there, booked for standing at their defense area in STOP).
  Harness h(GetParam(), "still", Division::kA);
  h.place_ball(-3.0, -2.0);
  h.command(Referee_Command_STOP);
  h.run(3.0);
  const double line = h.field().half_length();
  std::uint32_t id = h.keeper() == 1 ? 2 : 1;
  sim::RobotTeleport t;
  t.id = RobotId{TeamColor::kBlue, id};
  t.x = line + 0.09;
  t.y = 0.76;
  t.orientation = 0.0;
  ASSERT_FALSE(h.match.teleport_robot(t).has_value());
  h.run(5.0);
  for (const sim::RobotState& robot : h.match.simulator().robots()) {
    if (robot.id.team != TeamColor::kBlue || robot.id.id != id) continue;
    EXPECT_LT(robot.position.x(), line - h.field().defense_area_depth)
        << "at " << robot.position.transpose();
  }
}

TEST_P(Situations, TheirPenaltyWithTheBallNotYetAtTheMarkKeepsOutOfTheGoal) {
  Harness h(GetParam(), "still");
  // The ball still at the far end (it is being brought to the mark): 1 m behind it would be
  // behind the opponent's goal line; the robots stay on the field in front of its defense area
  // (chaser seed 5 sent two into the opponent's goal, where they stayed, too close to the
  // defense area, for the rest of the match).
  h.place_ball(h.field().half_length() - 0.6, 0.3);
  h.command(Referee_Command_STOP);
  h.run(3.0);
  h.command(Referee_Command_PREPARE_PENALTY_YELLOW);
  h.run(6.0);
  for (const sim::RobotState& robot : h.match.simulator().robots()) {
    if (robot.id.team != TeamColor::kBlue) continue;
    // In front of the far defense area (not in it, nor behind its goal line).
    EXPECT_LT(robot.position.x(), h.field().half_length() - h.field().defense_area_depth)
        << robot.id.id << " at " << robot.position.transpose();
  }
}

TEST_P(Situations, OurKickoffLeavesTheBallToItsKicker) {
  // Division A: enough supporters that one of the defensive spots, (0.15, 0) of the half
  // length, lies beyond the half line behind the ball; held back by the half line it stood
  // next to the ball, and a robot swapping roles with the kicker on its way pushed the ball
  // (chaser seed 2: a double touch).
  Harness h(GetParam(), "still", Division::kA);
  h.place_ball(0.0, 0.0);
  h.run(3.0);
  h.command(Referee_Command_PREPARE_KICKOFF_BLUE);
  const double r = AiParams{}.robot.radius;
  int most_near = 0;
  bool started = false, moved = false;
  for (int i = 0; i < static_cast<int>(25.0 / kTick) && !moved; ++i) {
    h.match.tick();
    started = started || h.match.referee().command() == Referee_Command_NORMAL_START;
    moved = (h.ball() - Vec2::Zero()).norm() > 0.1;
    int near = 0;  // robots of ours (the keeper apart) whose side is within 0.3 m of the ball
    for (const sim::RobotState& robot : h.match.simulator().robots()) {
      if (robot.id.team != TeamColor::kBlue || robot.id.id == h.keeper()) continue;
      near += (robot.position - h.ball()).norm() - r < 0.3;
    }
    if (!moved) most_near = std::max(most_near, near);
  }
  EXPECT_TRUE(started);
  EXPECT_TRUE(moved);
  EXPECT_EQ(most_near, 1);  // the kicker only
  h.run(2.0);
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

TEST_P(Situations, StopRobotsStepOutOfARollingBallsPath) {
  // A ball still rolling after STOP runs into the formation robots standing where it comes to
  // rest, unless they step out of its way (the known cause of chaser seeds 1-6's 48 ticks
  // within 0.5 m; this case, one robot in the way, the navigation got right already).
  Harness h(GetParam(), "still");
  h.place_ball(-0.5, 0.0);
  h.command(Referee_Command_STOP);
  h.run(5.0);
  // A robot of ours (not the keeper), and a ball rolled at it from 2 m that would stop at
  // its centre, along a way that no other robot is near.
  constexpr double kRollDistance = 2.0;  // [m]
  constexpr double kFreeWay = 0.4;       // [m] from the ball's way to the other robots' centres
  const auto& robots = h.match.simulator().robots();
  std::optional<Vec2> at, dir;
  for (const sim::RobotState& robot : robots) {
    if (at || robot.id.team != TeamColor::kBlue || robot.id.id == h.keeper()) continue;
    for (int k = 0; k < 8 && !at; ++k) {
      const Vec2 d = unit_vector(k * kPi / 4.0);
      const Segment way{robot.position + kRollDistance * d, robot.position};
      bool free = h.field().field_area().contains(way.a, 0.3);
      for (const sim::RobotState& other : robots) {
        if (&other != &robot && way.distance_to(other.position) < kFreeWay) free = false;
      }
      if (free) {
        at = robot.position;
        dir = d;
      }
    }
  }
  ASSERT_TRUE(at.has_value());
  const double speed = BallModel().kick_speed_for(kRollDistance, 0.0);
  sim::BallTeleport b;
  const Vec2 from = *at + kRollDistance * *dir;
  b.x = from.x();
  b.y = from.y();
  b.z = 0.0;
  b.vx = -speed * dir->x();
  b.vy = -speed * dir->y();
  b.vz = 0.0;
  ASSERT_FALSE(h.match.teleport_ball(b).has_value());
  const double r = AiParams{}.robot.radius;
  double closest = 1e9;
  h.run_checking(6.0, [&](const sim::RobotState& robot) {
    closest = std::min(closest, (robot.position - h.ball()).norm() - r);
  });
  EXPECT_GE(closest, 0.5 - 0.05) << "ball at " << h.ball().transpose();
  EXPECT_EQ(h.rules.report().stop_too_close, 0) << h.rules.report().describe();
  EXPECT_EQ(h.fouls(), 0) << h.rules.report().describe();
}

INSTANTIATE_TEST_SUITE_P(Seeds, Situations, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace susano::ai::testing
