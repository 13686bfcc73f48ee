// The match loop: determinism of a whole match, what controllers see, the recordings (trace and
// SSL log file) read back, and the radio's delay and losses measured from the trace.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include <unistd.h>
#include <string>
#include <utility>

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

// Sends every robot of its team a command each tick: standing still until `start` [s], then
// robot 0 (the keeper, on its goal line, nothing in its way) drives slowly along +y. Counts what
// it sent and the reports it got back, and says when it gave the first go.
class StepController : public Controller {
 public:
  explicit StepController(double start) : start_(start) {}
  std::string name() const override { return "step"; }
  void tick(const Observation& observation, TeamCommand& command) override {
    reports += static_cast<int>(observation.feedback.size());
    for (const RobotFeedback& report : observation.feedback) EXPECT_LT(report.id, 6u);
    for (std::uint32_t id = 0; id < 6; ++id) {
      RobotCommand c;
      c.id = id;
      const bool go = id == 0 && observation.time >= start_ - 1e-9;
      if (go && !started_at) started_at = observation.time;
      c.move = GlobalVelocity{0.0, go ? kSpeed : 0.0, 0.0};
      command.robots.push_back(c);
      ++sent;
    }
  }
  static constexpr double kSpeed = 0.2;  // [m/s]
  int sent = 0;
  int reports = 0;
  std::optional<double> started_at;  // [s] the tick of the first go

 private:
  double start_;
};

// Plays a few seconds with StepControllers and writes the trace; returns it with the summary.
std::pair<Trace, MatchSummary> traced_match(const Realism& realism, double seconds,
                                            std::uint64_t seed, StepController& blue,
                                            StepController& yellow) {
  const std::string path = temp_path("radio_" + std::to_string(seed) + ".jsonl");
  MatchConfig config = short_match(seconds, seed);
  config.realism = realism;
  MatchSummary summary;
  {
    Match match(config, blue, yellow);
    TraceRecorder recorder(path, match.geometry());
    match.add_observer(recorder);
    summary = match.run();
  }
  Trace trace = read_trace(path);
  std::filesystem::remove(path);
  return {std::move(trace), summary};
}

// When [s] blue robot 0 started to move, from the first trace line at which it moves: it
// speeds up at the constant speed-up limit `acceleration` [m/s^2], so it started v / a earlier.
double motion_start(const Trace& trace, double acceleration) {
  for (const TraceFrame& frame : trace.frames) {
    for (const TraceRobot& r : frame.robots) {
      const double speed = std::hypot(r.vx, r.vy);
      if (r.team == TeamColor::kBlue && r.id == 0 && speed > 1e-6) {
        return frame.t - speed / acceleration;
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(MatchRadio, CommandDelayIsMeasuredFromTheTrace) {
  constexpr double kStart = 0.5;    // [s] when robot 0 is told to go
  constexpr double kDelay = 0.033;  // [s] between two physics steps
  constexpr double kStep = 0.005;   // [s] physics step
  const double acceleration = RobotSpecs{}.limits.acc_speedup_absolute_max;
  StepController blue0(kStart), yellow0(kStart), blue1(kStart), yellow1(kStart);
  const Realism prompt = realism_presets::none();
  Realism late = prompt;
  late.radio.command_delay = kDelay;
  const double on_time =
      motion_start(traced_match(prompt, 1.0, 1, blue0, yellow0).first, acceleration);
  const double delayed =
      motion_start(traced_match(late, 1.0, 1, blue1, yellow1).first, acceleration);
  ASSERT_TRUE(blue0.started_at.has_value());
  // Without delay the robot starts with the command.
  EXPECT_NEAR(on_time, *blue0.started_at, 1e-6);
  // With it, the delay later, rounded up to the next physics step.
  EXPECT_GE(delayed - on_time, kDelay - 1e-6);
  EXPECT_LE(delayed - on_time, kDelay + kStep + 1e-6);
}

TEST(MatchRadio, CommandLossIsMeasuredFromTheTrace) {
  constexpr double kLoss = 0.2;
  StepController blue(1.0), yellow(1.0);
  Realism lossy = realism_presets::none();
  lossy.radio.command_loss = kLoss;
  const auto [trace, summary] = traced_match(lossy, 10.0, 5, blue, yellow);
  int lost = 0;
  for (const TraceFrame& frame : trace.frames) {
    for (const TraceEvent& e : frame.events) {
      if (e.type != "command_lost") continue;
      ++lost;
      EXPECT_TRUE(e.team.has_value());
      ASSERT_TRUE(e.id.has_value());
      EXPECT_LT(*e.id, 6u);
    }
  }
  const int sent = blue.sent + yellow.sent;
  ASSERT_GT(sent, 7000);
  EXPECT_NEAR(static_cast<double>(lost) / sent, kLoss, 0.1 * kLoss);
  EXPECT_EQ(lost, summary.commands_lost);
  // A lost command leaves the robot on its previous one: robot 0 still drives its path.
  const TraceFrame& last = trace.frames.back();
  for (const TraceRobot& r : last.robots) {
    if (r.team == TeamColor::kBlue && r.id == 0) {
      EXPECT_NEAR(r.vy, StepController::kSpeed, 1e-3);
    }
  }
}

TEST(MatchRadio, RobotsReportBackAndReportsGetLost) {
  StepController blue0(1.0), yellow0(1.0), blue1(1.0), yellow1(1.0);
  traced_match(realism_presets::none(), 3.0, 2, blue0, yellow0);
  // Every command reaches its robot, which reports back by the next tick (the last tick's
  // reports are not read).
  EXPECT_EQ(blue0.reports, blue0.sent - 6);
  Realism lossy = realism_presets::none();
  lossy.radio.response_loss = 0.5;
  const auto [trace, summary] = traced_match(lossy, 3.0, 2, blue1, yellow1);
  const double kept =
      static_cast<double>(blue1.reports + yellow1.reports) / (blue1.sent + yellow1.sent - 12);
  EXPECT_NEAR(kept, 0.5, 0.05);
  // The summary also counts the last tick's reports, which no controller read.
  const int unread_lost = blue1.sent + yellow1.sent - 12 - blue1.reports - yellow1.reports;
  EXPECT_GE(summary.responses_lost, unread_lost);
  EXPECT_LE(summary.responses_lost, unread_lost + 12);
  EXPECT_FALSE(trace.frames.empty());
}

TEST(MatchRealism, EveryPresetPlaysAChaserMatch) {
  for (const char* preset : {"none", "realistic", "rc2021"}) {
    const MatchSummary s = play(short_match(10.0, 3, preset));
    EXPECT_NEAR(s.sim_seconds, 10.0, 0.02) << preset;
    EXPECT_GT(s.touches, 0) << preset;
  }
}

TEST(MatchRealism, TheCamerasOverlapAsTheRealismSays) {
  RecordingController blue, yellow;
  MatchConfig config = short_match(0.1, 1);
  config.realism.vision.camera_overlap = 1.0;
  Match match(config, blue, yellow);
  // Division B: two cameras split at x = 0; each reaches 1 m past it.
  ASSERT_EQ(match.vision().cameras().size(), 2u);
  EXPECT_NEAR(match.vision().cameras()[0].region.max.x(), 1.0, 1e-9);
  EXPECT_NEAR(match.vision().cameras()[1].region.min.x(), -1.0, 1e-9);
  MatchConfig ideal = short_match(0.1, 1);
  Match none(ideal, blue, yellow);
  EXPECT_NEAR(none.vision().cameras()[0].region.max.x(), 0.15, 1e-9);
}

}  // namespace
}  // namespace susano::sim
