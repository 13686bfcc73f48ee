// The play analysis on hand-made tick streams: passes, interceptions, shots, goals, the ends of
// kicks, and the statistics the benchmark reads.
#include <gtest/gtest.h>

#include <vector>

#include "scenarios/analysis/play_analyzer.h"

namespace susano::scenarios {
namespace {

constexpr RobotId kBlue1{TeamColor::kBlue, 1};
constexpr RobotId kBlue2{TeamColor::kBlue, 2};
constexpr RobotId kYellow3{TeamColor::kYellow, 3};
constexpr double kTick = 0.015;  // [s]

/// Feeds ticks to an analyzer; blue defends -x (the default), the ball is in play.
class Stream {
 public:
  explicit Stream(PlayAnalysisParams params = {})
      : analyzer_(FieldGeometry::division_b(), params) {}

  /// One tick with the ball at `ball` moving at `velocity`, with these contacts.
  std::vector<PlayEvent> tick(const Eigen::Vector2d& ball, const Eigen::Vector2d& velocity,
                              std::vector<BallContact> contacts = {}, bool in_play = true,
                              std::optional<TeamColor> referee_goal = std::nullopt) {
    time_ += kTick;
    for (BallContact& c : contacts) c.time = time_;
    PlayInput in;
    in.time = time_;
    in.ball_position = ball;
    in.ball_velocity = velocity;
    in.contacts = contacts;
    in.ball_in_play = in_play;
    in.referee_goal = referee_goal;
    const auto events = analyzer_.update(in);
    return {events.begin(), events.end()};
  }

  static BallContact kick(RobotId robot, const Eigen::Vector2d& at, double speed) {
    BallContact c;
    c.kind = BallContact::Kind::kKick;
    c.robot = robot;
    c.position = at;
    c.speed = speed;
    return c;
  }
  static BallContact touch(RobotId robot, const Eigen::Vector2d& at) {
    BallContact c;
    c.kind = BallContact::Kind::kTouch;
    c.robot = robot;
    c.position = at;
    return c;
  }

  const PlayAnalyzer& analyzer() const { return analyzer_; }
  void wait(double seconds, const Eigen::Vector2d& ball, const Eigen::Vector2d& v) {
    for (double t = 0; t < seconds; t += kTick) tick(ball, v);
  }

 private:
  PlayAnalyzer analyzer_;
  double time_ = 0.0;
};

bool has(const std::vector<PlayEvent>& events, PlayEventType type) {
  for (const PlayEvent& e : events) {
    if (e.type == type) return true;
  }
  return false;
}

const PlayEvent& first(const std::vector<PlayEvent>& events, PlayEventType type) {
  for (const PlayEvent& e : events) {
    if (e.type == type) return e;
  }
  throw std::runtime_error("no such event");
}

TEST(PlayAnalyzer, KickWhoseNextTouchIsATeamMateIsAPass) {
  Stream s;
  const auto kicked = s.tick({0, 0}, {0, 2}, {Stream::kick(kBlue1, {0, 0}, 2.0)});
  ASSERT_TRUE(has(kicked, PlayEventType::kKick));
  EXPECT_FALSE(first(kicked, PlayEventType::kKick).kick->shot) << "kicked across the field";
  ASSERT_TRUE(s.analyzer().open_kick());
  s.wait(0.5, {0, 1}, {0, 1.5});
  const auto received = s.tick({0, 1.5}, {0, 1}, {Stream::touch(kBlue2, {0, 1.5})});
  ASSERT_TRUE(has(received, PlayEventType::kPass));
  const PlayEvent& pass = first(received, PlayEventType::kPass);
  EXPECT_EQ(pass.kick->kicker, kBlue1);
  EXPECT_EQ(pass.robot, kBlue2);
  EXPECT_EQ(pass.outcome, KickOutcome::kReceived);
  EXPECT_FALSE(s.analyzer().open_kick());
  const TeamPlayStatistics& blue = s.analyzer().statistics().team(TeamColor::kBlue);
  EXPECT_EQ(blue.passes_attempted, 1);
  EXPECT_EQ(blue.passes_completed, 1);
  EXPECT_EQ(blue.kicks, 1);
  EXPECT_EQ(*s.analyzer().last_touch(), kBlue2);
}

TEST(PlayAnalyzer, KickWhoseNextTouchIsAnOpponentIsAnInterception) {
  Stream s;
  s.tick({0, 0}, {0, 2}, {Stream::kick(kBlue1, {0, 0}, 2.0)});
  const auto taken = s.tick({0, 0.5}, {0, 1.9}, {Stream::touch(kYellow3, {0, 0.5})});
  ASSERT_TRUE(has(taken, PlayEventType::kInterception));
  EXPECT_EQ(first(taken, PlayEventType::kInterception).robot, kYellow3);
  EXPECT_EQ(s.analyzer().statistics().team(TeamColor::kYellow).interceptions, 1);
  EXPECT_EQ(s.analyzer().statistics().team(TeamColor::kBlue).passes_completed, 0);
}

TEST(PlayAnalyzer, TheKickersOwnTouchRightAfterTheKickBelongsToTheKick) {
  Stream s;
  s.tick({0, 0}, {0, 2}, {Stream::kick(kBlue1, {0, 0}, 2.0)});
  const auto chatter = s.tick({0, 0.03}, {0, 2}, {Stream::touch(kBlue1, {0, 0.03})});
  EXPECT_FALSE(has(chatter, PlayEventType::kKickEnded));
  EXPECT_TRUE(s.analyzer().open_kick()) << "within the grace the kick goes on";
  s.wait(0.2, {0, 0.3}, {0, 1.5});
  const auto again = s.tick({0, 0.6}, {0, 1}, {Stream::touch(kBlue1, {0, 0.6})});
  ASSERT_TRUE(has(again, PlayEventType::kKickEnded));
  EXPECT_EQ(first(again, PlayEventType::kKickEnded).outcome, KickOutcome::kRetouched);
}

TEST(PlayAnalyzer, AKickAtTheGoalIsAShotAndOnTargetBetweenThePosts) {
  Stream s;
  // Blue attacks the goal at +x: from (3, 0) straight at it, fast enough to get there.
  const auto shot = s.tick({3.05, 0}, {5, 0}, {Stream::kick(kBlue1, {3, 0}, 5.0)});
  const Kick& k = *first(shot, PlayEventType::kKick).kick;
  EXPECT_TRUE(k.shot);
  EXPECT_TRUE(k.on_target);
  // Wide of the post but within the margin: a shot, off target.
  Stream wide;
  const Eigen::Vector2d d = Eigen::Vector2d(1.5, 0.6).normalized();
  const auto missed = wide.tick({3, 0}, d * 5.0, {Stream::kick(kBlue1, {3, 0}, 5.0)});
  EXPECT_TRUE(first(missed, PlayEventType::kKick).kick->shot);
  EXPECT_FALSE(first(missed, PlayEventType::kKick).kick->on_target);
  // Too slow to reach the goal line: not a shot.
  Stream slow;
  const auto soft = slow.tick({-3, 0}, {0.5, 0}, {Stream::kick(kBlue1, {-3, 0}, 0.5)});
  EXPECT_FALSE(first(soft, PlayEventType::kKick).kick->shot);
  // Towards our own goal: not a shot.
  Stream back;
  const auto own = back.tick({-3, 0}, {-5, 0}, {Stream::kick(kBlue1, {-3, 0}, 5.0)});
  EXPECT_FALSE(first(own, PlayEventType::kKick).kick->shot);
  EXPECT_EQ(s.analyzer().statistics().team(TeamColor::kBlue).shots_on_target, 1);
}

TEST(PlayAnalyzer, BallEnteringAGoalEndsTheKickAndCountsWhenTheRefereeIsOff) {
  PlayAnalysisParams p;
  p.goals_from_referee = false;
  Stream s(p);
  s.tick({3.5, 0}, {5, 0}, {Stream::kick(kBlue1, {3.5, 0}, 5.0)});
  s.wait(0.1, {4.0, 0}, {5, 0});
  const auto in = s.tick({4.6, 0}, {4, 0});
  ASSERT_TRUE(has(in, PlayEventType::kKickEnded));
  EXPECT_EQ(first(in, PlayEventType::kKickEnded).outcome, KickOutcome::kGoal);
  ASSERT_TRUE(has(in, PlayEventType::kGoal));
  EXPECT_EQ(first(in, PlayEventType::kGoal).team, TeamColor::kBlue);
  EXPECT_EQ(s.analyzer().ball_in_goal(), 1);
  EXPECT_EQ(s.analyzer().statistics().team(TeamColor::kBlue).goals, 1);
  // Staying in does not count again.
  EXPECT_FALSE(has(s.tick({4.62, 0}, {0, 0}), PlayEventType::kGoal));
}

TEST(PlayAnalyzer, WithTheRefereeOnlyItsGoalsCount) {
  Stream s;  // goals_from_referee by default
  s.tick({3.5, 0}, {5, 0}, {Stream::kick(kBlue1, {3.5, 0}, 5.0)});
  const auto in = s.tick({4.6, 0}, {4, 0});
  EXPECT_FALSE(has(in, PlayEventType::kGoal)) << "the ball in the goal is no goal by itself";
  const auto awarded = s.tick({4.6, 0}, {0, 0}, {}, true, TeamColor::kBlue);
  ASSERT_TRUE(has(awarded, PlayEventType::kGoal));
  EXPECT_EQ(s.analyzer().statistics().team(TeamColor::kBlue).goals, 1);
}

TEST(PlayAnalyzer, BallLeavingTheFieldOrPlayStoppingEndsTheKick) {
  Stream out;
  out.tick({0, 2.8}, {0, 3}, {Stream::kick(kBlue1, {0, 2.8}, 3.0)});
  const auto gone = out.tick({0, 3.1}, {0, 3});
  ASSERT_TRUE(has(gone, PlayEventType::kKickEnded));
  EXPECT_EQ(first(gone, PlayEventType::kKickEnded).outcome, KickOutcome::kOut);

  Stream stopped;
  stopped.tick({0, 0}, {1, 0}, {Stream::kick(kBlue1, {0, 0}, 1.0)});
  const auto stop = stopped.tick({0.05, 0}, {1, 0}, {}, false);
  ASSERT_TRUE(has(stop, PlayEventType::kKickEnded));
  EXPECT_EQ(first(stop, PlayEventType::kKickEnded).outcome, KickOutcome::kStopped);
  EXPECT_FALSE(stopped.analyzer().last_touch()) << "a stoppage forgets the last touch";
  // Contacts while the ball may not be played (placement, preparation) are not play.
  const auto placing = stopped.tick({0.05, 0}, {0, 0}, {Stream::touch(kBlue2, {0.05, 0})}, false);
  EXPECT_TRUE(placing.empty());
}

TEST(PlayAnalyzer, PossessionTimeGoesToTheTeamThatTouchedLast) {
  Stream s;
  s.tick({0, 0}, {0, 0}, {Stream::touch(kBlue1, {0, 0})});
  s.wait(1.0, {0, 0}, {0, 0});
  s.tick({0, 0}, {0, 0}, {Stream::touch(kYellow3, {0, 0})});
  s.wait(0.5, {0, 0}, {0, 0});
  const PlayStatistics& st = s.analyzer().statistics();
  EXPECT_NEAR(st.team(TeamColor::kBlue).possession_time, 1.0, 0.05);
  EXPECT_NEAR(st.team(TeamColor::kYellow).possession_time, 0.5, 0.05);
  EXPECT_NEAR(st.ball_in_play_time, 1.5, 0.05);
}

TEST(PlayAnalyzer, AKickBeforeAnyTouchEndsTheOpenOne) {
  // A one-touch pass: the receiver's kick comes in the same tick as its first contact.
  Stream s;
  s.tick({0, 0}, {0, 2}, {Stream::kick(kBlue1, {0, 0}, 2.0)});
  const auto relay = s.tick({0, 1}, {2, 0}, {Stream::kick(kBlue2, {0, 1}, 2.0)});
  ASSERT_TRUE(has(relay, PlayEventType::kPass));
  EXPECT_EQ(first(relay, PlayEventType::kPass).robot, kBlue2);
  ASSERT_TRUE(s.analyzer().open_kick());
  EXPECT_EQ(s.analyzer().open_kick()->kicker, kBlue2);
}

}  // namespace
}  // namespace susano::scenarios
