// Every robot of both teams, known by colour and pattern id: one filter each, fed by every
// camera that sees it, with a gate against misread patterns and a restart when a robot is
// really moved, and the acceleration TDP eq. (13) needs.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "ai/tracking/acceleration_estimator.h"
#include "ai/tracking/ball_tracker.h"
#include "ai/tracking/command_history.h"
#include "ai/tracking/robot_filter.h"
#include "ai/tracking/tracker_params.h"
#include "common/ids.h"
#include "messages_robocup_ssl_detection.pb.h"

namespace susano::ai {

class RobotTracker {
 public:
  /// One slot per colour and pattern id.
  static constexpr std::size_t kSlots = 2 * (kMaxRobotId + 1);
  static constexpr std::size_t slot(TeamColor team, std::uint32_t id) {
    return static_cast<std::size_t>(team) * (kMaxRobotId + 1) + id;
  }

  /// Forgets every robot.
  void reset();
  /// The robot detections of one camera frame captured at `t` [s] (observation clock). A
  /// detection without an id or orientation, with an id above kMaxRobotId or with a non-finite
  /// value is ignored; of two detections of one robot in a frame, the one nearer the
  /// prediction counts. Robots of team `commanded` with a fresh command in `commands` (not
  /// null) are filtered with the acceleration their onboard controller follows it with.
  void observe(const RobotFilterParams& params, const SSL_DetectionFrame& frame, double t,
               const CommandHistory* commands = nullptr, TeamColor commanded = TeamColor::kBlue,
               const CommandPredictionParams& command_params = {});
  /// After a tick's frames: feeds the acceleration estimators and drops robots unseen for
  /// longer than the timeout before `latest` [s], the newest capture time.
  void finish_tick(const RobotFilterParams& params, double latest);
  /// Every slot's robot at `t` [s]: position and velocity extrapolated (at most
  /// max_extrapolation past the last detection) with the filter's acceleration clamped to the
  /// limits; `acceleration` is the windowed estimate (zero until the window is filled). The
  /// robots of team `commanded` are instead run through the onboard controller model with the
  /// commands in `commands` when it is not null and has fresh commands for them.
  void estimate(const RobotFilterParams& params, double t, std::span<RobotSlot> out,
                const CommandHistory* commands = nullptr, TeamColor commanded = TeamColor::kBlue,
                const CommandPredictionParams& command_params = {}) const;
  /// [s] capture time of a slot's last detection (meaningful while it is present).
  double last_seen(std::size_t slot) const { return tracks_[slot].filter.time(); }

 private:
  struct Track {
    bool active = false;
    RobotFilter filter;
    AccelerationEstimator acceleration;
    bool updated = false;  // in this tick
    int outliers = 0;      // consecutive detections outside the gate
    double last_outlier = 0.0;
  };
  struct Candidate {
    int index = -1;         // detection index in the frame
    double distance = 0.0;  // [m] from the prediction
  };
  void observe_team(const RobotFilterParams& params,
                    const google::protobuf::RepeatedPtrField<SSL_DetectionRobot>& detections,
                    TeamColor team, double t, const CommandHistory* commands,
                    const CommandPredictionParams& command_params);
  RobotEstimate extrapolate(const RobotFilterParams& params, const Track& track, double t) const;
  /// The prediction with commands, or nullopt when there is no fresh command at the start.
  std::optional<RobotEstimate> predict_commanded(
      const RobotFilterParams& params, const Track& track, double t, std::uint32_t id,
      const CommandHistory& commands, const CommandPredictionParams& command_params) const;

  std::array<Track, kSlots> tracks_{};
  std::array<Candidate, kMaxRobotId + 1> candidates_{};  // per-frame scratch
};

}  // namespace susano::ai
