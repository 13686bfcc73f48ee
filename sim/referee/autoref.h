// The automatic referee: watches the simulator's ground truth and events and reports what the
// rules ask an autoref to detect (rules appendix C) as GameEvent protos: ball out of the field,
// goals, placement success, fouls. It decides nothing; the game controller applies the events.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "common/geometry.h"
#include "sim/body_state.h"
#include "sim/referee/game_state.h"
#include "sim/referee/referee_config.h"
#include "sim/sim_event.h"
#include "ssl_gc_game_event.pb.h"

namespace susano::sim {

/// What the game controller tells the automatic referee each update (the referee message and the
/// game state, as a real autoref reads them).
struct AutorefView {
  double time = 0.0;                  // [s] simulated time of this update
  GameState state;                    // phase and the team it is for
  std::uint32_t command_counter = 0;  // changes with every new command
  bool blue_on_positive_half = false;
  std::array<std::uint32_t, 2> goalkeeper{};  // keeper ids, indexed by TeamColor
  std::optional<Command> next_command;
  std::optional<Vec2> placement_position;  // [m] designated position
};

class AutoRef {
 public:
  explicit AutoRef(const RefereeConfig& config);

  /// Looks at the world after the events since the last update and appends what it detected to
  /// `out`. A goal is reported as POSSIBLE_GOAL; the game controller judges it.
  void update(const AutorefView& view, const BallState& ball, std::span<const RobotState> robots,
              std::span<const SimEvent> events, std::vector<GameEvent>& out);

  /// The robot that touched the ball last, if any.
  std::optional<RobotId> last_touch() const;

 private:
  struct Touch {
    RobotId robot;
    double time = 0.0;             // [s]
    Vec2 position = Vec2::Zero();  // [m] ball position at the touch
  };

  void on_phase_change(const AutorefView& view, GamePhase previous, const BallState& ball);
  void track_touches(const BallState& ball, std::span<const SimEvent> events);
  void detect_ball_left_field(const AutorefView& view, const BallState& ball,
                              std::span<const RobotState> robots, std::vector<GameEvent>& out);
  void detect_stop_speed(const AutorefView& view, std::span<const RobotState> robots,
                         std::vector<GameEvent>& out);
  void detect_defender_too_close(const AutorefView& view, const BallState& ball,
                                 std::span<const RobotState> robots, std::vector<GameEvent>& out);
  void detect_defense_area_distance(const AutorefView& view, const BallState& ball,
                                    std::span<const RobotState> robots,
                                    std::vector<GameEvent>& out);
  void detect_defense_area_touches(const AutorefView& view, std::span<const RobotState> robots,
                                   std::span<const SimEvent> events, std::vector<GameEvent>& out);
  void detect_crashes(const AutorefView& view, std::span<const SimEvent> events,
                      std::vector<GameEvent>& out);
  void detect_kick_speed(const AutorefView& view, std::span<const SimEvent> events,
                         std::vector<GameEvent>& out);
  void detect_double_touch(const AutorefView& view, const BallState& ball,
                           std::span<const RobotState> robots, std::span<const SimEvent> events,
                           std::vector<GameEvent>& out);
  void detect_dribbling(const AutorefView& view, const BallState& ball,
                        std::span<const RobotState> robots, std::vector<GameEvent>& out);
  void detect_placement(const AutorefView& view, const BallState& ball,
                        std::span<const RobotState> robots, std::vector<GameEvent>& out);

  /// True (and remembers `time`) when the foul `type` with `key` was not reported within the
  /// rules' grace period (rules 8.4.2, 8.4.3).
  bool cooled_down(GameEvent::Type type, int key, double time);
  /// The side (+1, -1) of the goal a team defends.
  int own_side(TeamColor team, const AutorefView& view) const;
  bool enabled(GameEvent::Type type) const;

  RefereeConfig config_;
  double robot_radius_;  // [m] assumed radius for distances (rules 2.1.3)

  // Phase tracking.
  std::optional<GamePhase> phase_;
  std::uint32_t command_counter_ = 0;
  double phase_start_ = 0.0;  // [s]

  // Touches.
  std::optional<Touch> last_touch_;
  std::array<std::optional<Touch>, 2> last_team_touch_;  // by TeamColor
  std::array<double, 2> max_height_since_team_touch_{};  // [m] by TeamColor

  // Ball out of the field.
  std::optional<BallState> previous_ball_;
  bool ball_outside_ = false;

  // Reports of one foul, by (type, key): last report time [s].
  std::map<std::pair<int, int>, double> last_report_;

  // Stop speed: robots already reported in this stoppage, by slot (team * 16 + id).
  std::vector<bool> stop_speed_reported_;

  // Double touch after a kickoff or free kick.
  std::optional<RobotId> kicker_;
  bool kicker_separated_ = false;
  bool double_touch_armed_ = false;
  bool double_touch_reported_ = false;

  // Dribbling: ball position where each robot's contact began, by slot.
  std::vector<std::optional<Vec2>> dribble_start_;

  // Ball placement.
  double placement_start_ = 0.0;              // [s]
  Vec2 placement_start_ball_ = Vec2::Zero();  // [m]
  bool placement_reported_ = false;
  std::vector<std::optional<double>> interference_since_;  // [s] by slot
};

}  // namespace susano::sim
