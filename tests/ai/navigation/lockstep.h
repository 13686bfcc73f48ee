// TEST-ONLY lock-step loop for navigation tests: the simulator, its vision, the test detection
// adapter and one controller function advance together as in a match (physics steps, capture,
// delivery after the vision delay, world state, commands for the next steps), without referee.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "detection_world.h"
#include "sim/camera.h"
#include "sim/packet_buffer.h"
#include "sim/realism.h"
#include "sim/simulator.h"
#include "sim/vision.h"
#include "sim_teleports.h"

namespace susano::ai::testing {

struct LockstepSetup {
  Division division = Division::kA;
  sim::VisionRealism realism = sim::realism_presets::none().vision;
  std::uint64_t seed = 1;
  int steps_per_tick = 3;  // 3 x 5 ms: the match's 66.7 Hz
  DetectionWorldParams tracking;
};

/// Blue is our team, on the negative half (team frame = field frame).
class Lockstep {
 public:
  explicit Lockstep(const LockstepSetup& setup)
      : setup_(setup),
        config_(sim::SimConfig::for_division(setup.division)),
        sim_(config_),
        vision_(sim::default_cameras(config_.geometry, setup.division), setup.realism,
                config_.geometry, config_.ball_model, setup.seed,
                sim::VisionOptions{config_.robot_specs}),
        world_(config_.geometry, TeamColor::kBlue, false, setup.tracking) {
    events_.reserve(64);
  }

  const sim::SimConfig& config() const { return config_; }
  const sim::Simulator& sim() const { return sim_; }
  const RobotSpecs& specs() const { return config_.specs(TeamColor::kBlue); }

  void place_robot(TeamColor team, std::uint32_t id, const Vec2& p, double orientation) {
    ASSERT_FALSE(sim_.teleport_robot(robot_at({team, id}, p, orientation)).has_value());
  }
  void place_ball(const Vec2& p) { ASSERT_FALSE(sim_.teleport_ball(ball_at(p)).has_value()); }

  /// One tick: physics, vision, world state; then `control(world, commands)` fills our
  /// commands, which act during the next tick's steps.
  template <typename Control>
  void tick(Control&& control) {
    events_.clear();
    for (int i = 0; i < setup_.steps_per_tick; ++i) {
      sim_.step();
      const auto e = sim_.events();
      events_.insert(events_.end(), e.begin(), e.end());
      sim_.clear_events();
    }
    const double t = sim_.time();
    vision_.capture(t, sim_.ball(), sim_.robots());
    packets_.clear();
    vision_.deliver(t, packets_);
    world_.update(packets_.packets(), t);
    commands_.clear();
    control(world_.world(), commands_);
    for (const RobotCommand& c : commands_) {
      ASSERT_FALSE(sim_.command(TeamColor::kBlue, c).has_value());
    }
  }

  /// Commands an opponent (yellow) for the next tick's steps.
  void command_theirs(const RobotCommand& c) {
    ASSERT_FALSE(sim_.command(TeamColor::kYellow, c).has_value());
  }

  const WorldState& world() const { return world_.world(); }
  const TeamFrame& frame() const { return world_.frame(); }
  const std::vector<sim::SimEvent>& events() const { return events_; }
  double time() const { return sim_.time(); }

 private:
  LockstepSetup setup_;
  sim::SimConfig config_;
  sim::Simulator sim_;
  sim::Vision vision_;
  sim::PacketBuffer packets_;
  DetectionWorld world_;
  std::vector<sim::SimEvent> events_;
  std::vector<RobotCommand> commands_;
};

}  // namespace susano::ai::testing
