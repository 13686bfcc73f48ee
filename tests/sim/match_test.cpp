// The match loop: determinism of a whole match, what controllers see, and the recordings (trace
// and SSL log file) read back.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include <unistd.h>
#include <string>

#include "common/ssl_log.h"
#include "common/trace.h"
#include "scenarios/scripted/controller_registry.h"
#include "sim/log_recorder.h"
#include "sim/match.h"
#include "sim/referee/game_events.h"
#include "sim/trace_recorder.h"

namespace susano::sim {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("susano_match_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

MatchConfig short_match(double duration, std::uint64_t seed, const char* realism = "none") {
  MatchConfig config = MatchConfig::for_division(Division::kB);
  config.duration = duration;
  config.seed = seed;
  config.realism = *realism_preset(realism);
  return config;
}

MatchSummary play(const MatchConfig& config, const char* blue = "chaser",
                  const char* yellow = "chaser") {
  auto b = scenarios::make_controller(blue, TeamColor::kBlue);
  auto y = scenarios::make_controller(yellow, TeamColor::kYellow);
  Match match(config, *b, *y);
  return match.run();
}

TEST(Match, SameSeedSameMatchBitForBit) {
  const MatchConfig config = short_match(60.0, 7, "realistic");
  const MatchSummary first = play(config);
  const MatchSummary second = play(config);
  EXPECT_EQ(first.trace_hash, second.trace_hash);
  EXPECT_EQ(first.events, second.events);
  EXPECT_EQ(first.kicks, second.kicks);
  EXPECT_GT(first.kicks, 0) << "chasers kick the ball";
  std::printf("60 s match hash: 0x%016llx\n", static_cast<unsigned long long>(first.trace_hash));
}

TEST(Match, ChaserScoresAgainstIdle) {
  // The whole chain: kickoff, vision with noise, a scripted attack, the referee's goal decision.
  const MatchSummary s = play(short_match(120.0, 3, "realistic"), "chaser", "idle");
  EXPECT_GE(s.blue_score, 1u);
  EXPECT_EQ(s.yellow_score, 0u);
  EXPECT_EQ(s.events.count("GOAL") ? s.events.at("GOAL") : 0, static_cast<int>(s.blue_score));
}

TEST(Match, OtherSeedOtherNoise) {
  const MatchSummary a = play(short_match(5.0, 1, "realistic"));
  const MatchSummary b = play(short_match(5.0, 2, "realistic"));
  EXPECT_NE(a.trace_hash, b.trace_hash);
}

TEST(Match, RunsForItsDurationInTicks) {
  const MatchConfig config = short_match(3.0, 1);
  const MatchSummary s = play(config);
  EXPECT_NEAR(s.sim_seconds, 3.0, config.sim.dt * config.steps_per_tick);
  EXPECT_EQ(s.ticks,
            static_cast<std::uint64_t>(std::lround(3.0 / (config.sim.dt * config.steps_per_tick))));
}

// Sees what the controller is given each tick.
class RecordingController : public Controller {
 public:
  std::string name() const override { return "recording"; }
  void tick(const Observation& observation, TeamCommand&) override {
    ++ticks;
    frames += static_cast<int>(observation.detections.size());
    geometry = geometry || observation.geometry.has_value();
    referee = referee || observation.referee.has_value();
    for (const SSL_DetectionFrame& frame : observation.detections) {
      robots_seen = std::max(robots_seen, frame.robots_blue_size() + frame.robots_yellow_size());
      EXPECT_LE(frame.t_sent(), observation.time + 1e-9) << "no frame from the future";
    }
    last_time = observation.time;
  }
  int ticks = 0;
  int frames = 0;
  int robots_seen = 0;
  bool geometry = false;
  bool referee = false;
  double last_time = 0.0;
};

TEST(Match, ControllersSeeVisionGeometryAndReferee) {
  RecordingController blue, yellow;
  Match match(short_match(2.0, 1), blue, yellow);
  match.run();
  EXPECT_GT(blue.ticks, 100);
  EXPECT_GT(blue.frames, blue.ticks) << "two cameras in Division B";
  EXPECT_TRUE(blue.geometry);
  EXPECT_TRUE(blue.referee);
  EXPECT_GE(blue.robots_seen, 6) << "a camera sees its half of 2 x 6 robots";
  EXPECT_EQ(blue.ticks, yellow.ticks);
}

TEST(Match, TraceIsWrittenAndReadBack) {
  const std::string path = temp_path("trace.jsonl");
  {
    auto b = scenarios::make_controller("chaser", TeamColor::kBlue);
    auto y = scenarios::make_controller("idle", TeamColor::kYellow);
    Match match(short_match(2.0, 3), *b, *y);
    TraceRecorder recorder(path, match.geometry());
    match.add_observer(recorder);
    const MatchSummary s = match.run();
    const Trace trace = read_trace(path);
    EXPECT_EQ(trace.frames.size(), s.ticks);
    ASSERT_TRUE(trace.field.has_value());
    EXPECT_EQ(trace.field->division, Division::kB);
    ASSERT_FALSE(trace.frames.empty());
    EXPECT_EQ(trace.frames.front().robots.size(), 12u);
    EXPECT_TRUE(trace.frames.back().ball.has_value());
    EXPECT_FALSE(trace.frames.back().referee.stage.empty());
    EXPECT_EQ(trace.frames.back().blue_annotations.strategy, "chaser");
  }
  std::filesystem::remove(path);
}

TEST(Match, TheTraceSaysWhenAGoalWasAwardedRatherThanScored) {
  // A defender's foul during a penalty kick awards the goal (rules 5.3.5): not a scored goal.
  Simulator sim(SimConfig::for_division(Division::kB));
  Referee referee;
  TeamCommand blue, yellow;
  game_events::GoalInfo scored;
  scored.by_team = TeamColor::kBlue;
  scored.location = Vec2(4.55, 0.1);
  game_events::GoalInfo awarded;
  awarded.by_team = TeamColor::kYellow;
  awarded.message = "Rule violation by the defending team during a penalty kick: BOT_CRASH_UNIQUE";
  const std::vector<GameEvent> events{game_events::goal(GameEvent::GOAL, scored),
                                      game_events::goal(GameEvent::GOAL, awarded)};
  const MatchTick tick{0.1, sim, {}, referee, events, {}, blue, yellow, {}, false};
  TraceFrame frame;
  make_trace_frame(tick, frame);
  ASSERT_EQ(frame.events.size(), 2u);
  EXPECT_EQ(frame.events[0].type, "goal");
  EXPECT_EQ(frame.events[0].detail, "GOAL");
  EXPECT_EQ(frame.events[1].type, "goal");
  EXPECT_EQ(frame.events[1].detail, "GOAL awarded: " + awarded.message);
}

TEST(Match, SslLogIsWrittenAndReadBack) {
  const std::string path = temp_path("match.log");
  std::uint64_t ticks = 0;
  {
    auto b = scenarios::make_controller("chaser", TeamColor::kBlue);
    auto y = scenarios::make_controller("chaser", TeamColor::kYellow);
    Match match(short_match(3.0, 4), *b, *y);
    LogRecorder recorder(path);
    match.add_observer(recorder);
    ticks = match.run().ticks;
  }
  SslLogReader reader(path);
  int vision = 0, referee = 0, geometry = 0;
  std::int64_t last_timestamp = -1;
  while (std::optional<SslLogMessage> next = reader.next()) {
    const SslLogMessage& message = *next;
    EXPECT_GE(message.timestamp_ns, last_timestamp);
    last_timestamp = message.timestamp_ns;
    if (message.type == SslLogMessageType::kVision2014) {
      SSL_WrapperPacket packet;
      ASSERT_TRUE(packet.ParseFromString(message.data));
      vision += packet.has_detection();
      geometry += packet.has_geometry();
    } else if (message.type == SslLogMessageType::kReferee2013) {
      Referee r;
      ASSERT_TRUE(r.ParseFromString(message.data));
      ++referee;
    }
  }
  EXPECT_GE(vision, static_cast<int>(ticks));  // two cameras, minus the first frames in flight
  EXPECT_GE(geometry, 3);                      // one per second
  EXPECT_GE(referee, 28);                      // about ten a second
  EXPECT_LE(last_timestamp, static_cast<std::int64_t>(3.1e9));
  std::filesystem::remove(path);
}

TEST(Match, BadConfigurationIsRejected) {
  RecordingController blue, yellow;
  MatchConfig config = short_match(1.0, 1);
  config.steps_per_tick = 0;
  EXPECT_THROW(Match(config, blue, yellow), std::invalid_argument);
  config = short_match(1.0, 1);
  config.duration = -1.0;
  EXPECT_THROW(Match(config, blue, yellow), std::invalid_argument);
}

}  // namespace
}  // namespace susano::sim
