// TEST-ONLY stand-in for the tracker: turns delivered detection frames into a WorldState (team
// frame) by a least-squares line through each robot's last few detections, moved on to the
// tick's time. No filtering of false balls, no identity checks: good enough for navigation tests
// under the `none` and `realistic` vision presets, not for the AI (which uses ai/'s tracker).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "ai/team_frame.h"
#include "ai/world_state.h"
#include "messages_robocup_ssl_wrapper.pb.h"

namespace susano::ai::testing {

struct DetectionWorldParams {
  /// Detections per robot in the fit: 2 is a finite difference (exact detections), more
  /// average noise away at the price of lag.
  int window = 2;
};

class DetectionWorld {
 public:
  DetectionWorld(const FieldGeometry& field, TeamColor own_color, bool own_goal_on_positive_x,
                 DetectionWorldParams params = {});

  /// Takes the frames delivered at `time` [s] and rebuilds the world state for that time.
  void update(std::span<const SSL_WrapperPacket> packets, double time);
  const WorldState& world() const { return world_; }
  WorldState& world() { return world_; }
  const TeamFrame& frame() const { return frame_; }

 private:
  static constexpr int kMaxWindow = 16;
  struct Sample {
    double time = 0.0;
    Vec2 position = Vec2::Zero();  // field frame [m]
    double orientation = 0.0;      // field frame [rad]
    int merged = 0;                // detections averaged into it (cameras that overlap)
  };
  struct Track {
    std::array<Sample, kMaxWindow> samples{};
    int count = 0;  // valid samples, newest at index (next - 1)
    int next = 0;
  };
  void add(Track& track, double time, const Vec2& position, double orientation);
  /// Position, velocity and orientation of `track` moved on to `time`; false when empty.
  bool estimate(const Track& track, double time, Vec2& position, Vec2& velocity,
                double& orientation, double& omega) const;

  DetectionWorldParams params_;
  TeamFrame frame_;
  WorldState world_;
  std::array<std::array<Track, 16>, 2> robots_{};  // [team][id]
  Track ball_;
};

}  // namespace susano::ai::testing
