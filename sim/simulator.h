// The simulated world: a Box2D world with the field's walls and goals, the ball and up to 16
// robots per team, advanced in fixed steps. Commands and teleports from outside are validated
// here, so that no NaN or infinity ever reaches Box2D.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "common/ids.h"
#include "common/robot_command.h"
#include "sim/ball.h"
#include "sim/body_state.h"
#include "sim/contact_router.h"
#include "sim/dribbler.h"
#include "sim/kicker.h"
#include "sim/random.h"
#include "sim/robot.h"
#include "sim/robot_realism.h"
#include "sim/sim_config.h"
#include "sim/sim_error.h"
#include "sim/sim_event.h"
#include "sim/teleport.h"

class b2World;

namespace susano::sim {

class Simulator {
 public:
  /// Throws std::invalid_argument when the configuration is invalid (SimConfig::validate) or the
  /// realism is (realism_problem). The robots' random imperfections draw from streams of `seed`.
  explicit Simulator(const SimConfig& config, const RobotRealism& realism = {},
                     std::uint64_t seed = kDefaultSeed);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Seed of a simulator that is not given one.
  static constexpr std::uint64_t kDefaultSeed = 1;

  const SimConfig& config() const { return config_; }
  const RobotRealism& realism() const { return realism_; }
  /// Simulated time [s] since construction.
  double time() const { return time_; }
  /// Number of steps taken.
  std::uint64_t step_count() const { return steps_; }

  /// Advances the world by one step of config().dt.
  void step();

  /// Gives a robot its command; it follows it until the next one or until it is too old.
  [[nodiscard]] SimResult command(TeamColor team, const RobotCommand& command);
  [[nodiscard]] SimResult teleport_ball(const BallTeleport& teleport);
  [[nodiscard]] SimResult teleport_robot(const RobotTeleport& teleport);

  BallState ball() const { return ball_->state(); }
  /// Robots on the field, ordered by team (blue first) then id. Valid until the next step or
  /// teleport.
  std::span<const RobotState> robots() const { return robot_states_; }
  std::optional<RobotState> robot(RobotId id) const;

  /// Touches, kicks and robot collisions since the last clear_events().
  std::span<const SimEvent> events() const { return events_; }
  void clear_events() { events_.clear(); }

  /// A 64-bit hash of the complete dynamic state (bit patterns of every position, velocity and
  /// phase), for determinism checks.
  std::uint64_t state_hash() const;

  /// The Box2D world, for tests and benchmarks that inspect it.
  const b2World& world() const { return *world_; }

  /// Largest speed [m/s] a teleport may give: far above anything an SSL robot or kick produces,
  /// far below Box2D's translation limit (40 m/s at our scale and 5 ms).
  static constexpr double kMaxTeleportSpeed = 20.0;

  /// Table index of a robot: one slot per robot id of each team (robot_slot).
  static std::uint32_t slot(RobotId id) { return robot_slot(id); }

 private:
  /// The surface under the ball in the air: a robot's cover when the ball is above one.
  BallFloor ball_floor() const;
  void update_ball_relations();
  void record_touches_and_contacts();
  void record_robot_collisions();
  void refresh_states();
  /// Where teleport_safely puts robot `index` [m] that is closer than `needed` [m] to a ball
  /// teleported to `ball`: `needed` from the ball and clear of every other robot and the walls.
  Vec2 clear_spot(std::size_t index, const Vec2& ball, double needed) const;

  SimConfig config_;
  RobotRealism realism_;
  DribblerModel dribbler_model_;
  KickNoise kick_noise_;
  Random pull_random_;  // the dribbler's pull limit at each capture
  std::unique_ptr<b2World> world_;
  std::unique_ptr<Ball> ball_;
  std::vector<Robot> robots_;  // all slots; bodies of absent robots are disabled
  std::unique_ptr<ContactRouter> router_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::vector<RobotState> robot_states_;
  std::vector<SimEvent> events_;
  std::vector<bool> was_touching_;  // per slot, last step
};

}  // namespace susano::sim
