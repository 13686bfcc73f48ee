// The AI's world model: turns each tick's Observation (detection frames of every camera, the
// geometry packet, the referee message) into the WorldState, in the team frame and predicted to
// the observation's time so that the vision delay is cancelled.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ai/team_frame.h"
#include "ai/tracking/ball_tracker.h"
#include "ai/tracking/camera_model.h"
#include "ai/tracking/capture_clock.h"
#include "ai/tracking/command_history.h"
#include "ai/tracking/robot_tracker.h"
#include "ai/tracking/tracker_params.h"
#include "ai/world_state.h"
#include "common/ball_model.h"
#include "common/observation.h"
#include "common/referee_situation.h"
#include "common/robot_command.h"

namespace susano::ai {

/// Counters of what the tracker saw and set aside, for tests and annotations.
struct TrackerStats {
  std::uint64_t frames = 0;           // detection frames used
  std::uint64_t late_frames = 0;      // frames captured before one already used (dropped)
  std::uint64_t bad_frames = 0;       // frames with a non-finite capture time (dropped)
  std::uint64_t geometry_errors = 0;  // geometry packets that could not be read (ignored)
  std::string last_geometry_error;    // what was wrong with the last one
};

/// Use: one Tracker per team, `const WorldState& world = tracker.update(observation)` at the
/// start of every controller tick. The tracker keeps its state between ticks and allocates
/// nothing per tick once it has seen a tick like this one.
class Tracker {
 public:
  explicit Tracker(TrackerParams params = {});

  /// One tick: uses every detection frame of `observation` (in capture order, on the
  /// observation's clock), reads a new geometry packet and the referee message, and returns the
  /// world at observation.time. The reference is valid until the next update.
  const WorldState& update(const Observation& observation);
  /// What this team commanded its robots at `time` [s] (the observation's time of the tick
  /// that decided it): the next updates predict our robots over the vision delay with these
  /// commands. Call it after every tick's decision; allocation-free.
  void set_commands(const TeamCommand& command, double time) { commands_.record(command, time); }
  /// The world of the last update.
  const WorldState& world() const { return world_; }
  /// The world of the last update with the ball and the robots predicted to `t` [s] instead of
  /// the observation's time (a time before a track's last detection gives its state then:
  /// filters do not run backwards). Allocation-free once `out` has held a world.
  void predict(double t, WorldState& out) const;
  /// [s] capture time of the newest detection frame used (observation clock), if any.
  std::optional<double> latest_capture() const { return latest_capture_; }
  const TrackerParams& params() const { return params_; }
  const TrackerStats& stats() const { return stats_; }
  /// The cameras known from the geometry packet.
  const CameraSet& cameras() const { return cameras_; }
  /// The ball tracks (for tests and annotations).
  const BallTracker& balls() const { return balls_; }
  /// Forgets every track, the clock and the geometry, as before the first update.
  void reset();

 private:
  void read_geometry(const Observation& observation);
  void read_referee(const Observation& observation);
  void process_frames(const Observation& observation);
  void write_objects(double t, std::span<RobotSlot> robots, WorldState& out) const;
  BallContext ball_context() const;
  /// Marks our robots whose latest report says the ball is on the dribbler.
  void mark_ball_contact(std::span<RobotSlot> robots) const;

  TrackerParams params_;
  WorldState world_;
  TeamFrame frame_;
  BallModel ball_model_;
  CameraSet cameras_;
  CaptureClock clock_;
  RobotTracker robots_;
  BallTracker balls_;
  RefereeSituationTracker referee_;
  CommandHistory commands_;
  TrackerStats stats_;
  std::vector<const SSL_DetectionFrame*> frames_;             // this tick's, in capture order
  std::array<RobotSlot, RobotTracker::kSlots> at_capture_{};  // robots at the newest capture
  std::array<RobotSlot, RobotTracker::kSlots> at_now_{};      // robots at the observation time
  /// Per id of ours: the latest report's dribbler_ball_contact (a lost report keeps the last).
  std::array<bool, kRobotIdsPerTeam> ball_contact_{};
  std::optional<double> latest_capture_;  // [s] newest capture time used (observation clock)
  // The last geometry packet read, serialised: a packet with the same bytes (SSL-Vision sends
  // the same one every second or so) is not read again, which would allocate.
  std::vector<std::uint8_t> geometry_bytes_;
  std::vector<std::uint8_t> incoming_bytes_;
};

}  // namespace susano::ai
