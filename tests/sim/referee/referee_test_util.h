// Helpers for referee tests: a game controller driven either by a real Simulator (steps, teleports,
// commands) or by synthetic ground truth, recording the commands and game events it produced.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "sim/referee/referee_engine.h"
#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim::testing {

/// Physics steps per referee update, as the match loop's vision tick (3 x 5 ms).
inline constexpr int kStepsPerTick = 3;
/// Referee update period of the synthetic world [s].
inline constexpr double kTickPeriod = 0.015;

/// One command the game controller issued, with the message fields that came with it.
struct IssuedCommand {
  Referee_Command command = Referee_Command_HALT;
  std::uint32_t counter = 0;
  std::uint64_t timestamp = 0;  // [us]
  double time = 0.0;            // [s] simulated time of the update that issued it
};

/// Records command changes and game events from successive messages.
class Recorder {
 public:
  void observe(const RefereeEngine& gc) {
    const Referee& m = gc.message();
    if (commands_.empty() || m.command_counter() != commands_.back().counter) {
      commands_.push_back({m.command(), m.command_counter(), m.command_timestamp(), gc.time()});
    }
    for (const GameEvent& e : gc.new_game_events()) events_.push_back(e);
  }
  const std::vector<IssuedCommand>& commands() const { return commands_; }
  const std::vector<GameEvent>& events() const { return events_; }
  std::vector<Referee_Command> command_sequence() const {
    std::vector<Referee_Command> s;
    for (const auto& c : commands_) s.push_back(c.command);
    return s;
  }
  int count(GameEvent::Type type) const {
    int n = 0;
    for (const GameEvent& e : events_) n += e.type() == type;
    return n;
  }
  const GameEvent* first(GameEvent::Type type) const {
    for (const GameEvent& e : events_) {
      if (e.type() == type) return &e;
    }
    return nullptr;
  }
  void clear() {
    commands_.clear();
    events_.clear();
  }

 private:
  std::vector<IssuedCommand> commands_;
  std::vector<GameEvent> events_;
};

/// A simulator and a game controller in lock-step, as the match loop will run them.
class SimHarness {
 public:
  SimHarness(const SimConfig& sim_config, const RefereeConfig& referee_config)
      : sim(sim_config), gc(referee_config) {
    recorder.observe(gc);
  }

  /// kStepsPerTick physics steps, then one referee update; applies its teleport request.
  void tick() {
    for (const auto& [team, command] : commands_) {
      ASSERT_FALSE(sim.command(team, command).has_value());
    }
    for (int i = 0; i < kStepsPerTick; ++i) sim.step();
    gc.update(sim.time(), sim.ball(), sim.robots(), sim.events());
    sim.clear_events();
    if (auto t = gc.take_teleport_request()) {
      ASSERT_FALSE(sim.teleport_ball(*t).has_value());
    }
    recorder.observe(gc);
  }
  void run_for(double seconds) {
    const double end = sim.time() + seconds;
    while (sim.time() < end - 1e-9) tick();
  }
  /// Ticks until `done` holds or `seconds` passed; returns whether it held.
  bool run_until(const std::function<bool()>& done, double seconds) {
    const double end = sim.time() + seconds;
    while (sim.time() < end - 1e-9) {
      tick();
      if (done()) return true;
    }
    return done();
  }
  /// Sends `command` to the robot before every step until cleared.
  void keep_commanding(TeamColor team, const RobotCommand& command) {
    commands_.emplace_back(team, command);
  }
  void stop_commanding() { commands_.clear(); }

  void place_robot(RobotId id, double x, double y, double orientation) {
    testing::place_robot(sim, id, x, y, orientation);
  }
  void place_ball(double x, double y, double vx = 0.0, double vy = 0.0, double z = 0.0,
                  double vz = 0.0) {
    testing::place_ball(sim, x, y, vx, vy, z, vz);
  }

  Simulator sim;
  RefereeEngine gc;
  Recorder recorder;

 private:
  std::vector<std::pair<TeamColor, RobotCommand>> commands_;
};

/// Ground truth written by hand, for situations that are clearer without physics.
class SyntheticHarness {
 public:
  explicit SyntheticHarness(const RefereeConfig& config) : gc(config) { recorder.observe(gc); }

  RobotState& add_robot(TeamColor team, std::uint32_t id, double x, double y) {
    RobotState r;
    r.id = RobotId{team, id};
    r.position = {x, y};
    robots.push_back(r);
    return robots.back();
  }
  RobotState& robot(TeamColor team, std::uint32_t id) {
    for (RobotState& r : robots) {
      if (r.id == RobotId{team, id}) return r;
    }
    ADD_FAILURE() << "no robot " << id;
    return robots.front();
  }
  void touch(TeamColor team, std::uint32_t id) {
    SimEvent e;
    e.type = SimEventType::kTouch;
    e.time = time;
    e.robot = RobotId{team, id};
    e.position = ball.position;
    events.push_back(e);
  }

  /// One update at kTickPeriod after the last; moves the ball by its velocity first and applies
  /// a teleport request afterwards.
  void tick() {
    time += kTickPeriod;
    ball.position += ball.velocity * kTickPeriod;
    gc.update(time, ball, robots, events);
    events.clear();
    if (auto t = gc.take_teleport_request()) {
      ball.position = {t->x.value_or(ball.position.x()), t->y.value_or(ball.position.y())};
      ball.velocity = {t->vx.value_or(0.0), t->vy.value_or(0.0)};
      ball.z = t->z.value_or(0.0);
    }
    recorder.observe(gc);
  }
  void run_for(double seconds) {
    const double end = time + seconds;
    while (time < end - 1e-9) tick();
  }
  bool run_until(const std::function<bool()>& done, double seconds) {
    const double end = time + seconds;
    while (time < end - 1e-9) {
      tick();
      if (done()) return true;
    }
    return done();
  }

  RefereeEngine gc;
  Recorder recorder;
  double time = 0.0;  // [s]
  BallState ball;
  std::vector<RobotState> robots;
  std::vector<SimEvent> events;
};

/// A free kick command and friends by team.
inline Referee_Command direct_free(TeamColor team) {
  return team == TeamColor::kBlue ? Referee_Command_DIRECT_FREE_BLUE
                                  : Referee_Command_DIRECT_FREE_YELLOW;
}

}  // namespace susano::sim::testing
