// What our team commanded each of its robots in the last ticks, so that the tracker can predict
// our robots over the vision delay with the commands they were executing (as the TIGERs and
// ER-Force trackers do) instead of extrapolating their last acceleration.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "common/ids.h"
#include "common/robot_command.h"

namespace susano::ai {

/// One robot's velocity command as the onboard controller reads it.
struct VelocityCommand {
  double time = 0.0;  // [s] when it was sent (observation clock)
  /// True: `velocity` is in the robot's frame (forward, left), else in the field frame.
  bool local = false;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
  double angular = 0.0;                                // [rad/s]
};

/// The last kDepth commands of each pattern id. Fixed size, no allocation.
class CommandHistory {
 public:
  /// Commands kept per robot: enough for the vision delay and a few lost frames at 66.7 Hz.
  static constexpr std::size_t kDepth = 16;

  /// Forgets everything.
  void clear();
  /// The move commands of `command` (field frame, as sent) at `time` [s]. Robots without a
  /// move command, or with wheel velocities (whose kinematics the tracker does not model), get
  /// no entry: their prediction falls back to the filter's.
  void record(const TeamCommand& command, double time);
  /// The newest command of robot `id` sent at or before `t` [s], if one is at most `timeout`
  /// [s] older than `t` (a robot without a fresh command stops by itself).
  std::optional<VelocityCommand> active(std::uint32_t id, double t, double timeout) const;

 private:
  struct Ring {
    std::array<VelocityCommand, kDepth> commands{};
    std::size_t next = 0;  // where the next command goes
    std::size_t size = 0;
  };
  std::array<Ring, kMaxRobotId + 1> robots_{};
};

}  // namespace susano::ai
