// The ball among several candidates: every ball detection of every camera is given to the
// track it fits (its gate), or starts a new track; the ball is the track that continues the
// ball's history (a kick or a bounce starts a new track where the old one ended), and a ball
// that vanishes next to a robot is taken to be hidden by it and moves with it.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "ai/tracking/ball_track.h"
#include "ai/tracking/robot_filter.h"
#include "messages_robocup_ssl_detection.pb.h"

namespace susano::ai {

/// A robot as the ball tracker needs it: where it is (for a ball hidden behind it).
struct RobotSlot {
  bool present = false;  // tracked now
  RobotEstimate estimate;
  /// Our robot's latest radio report says the ball touches its dribbler (light barrier).
  bool ball_contact = false;
};

/// The ball as the tracker reports it (field frame).
struct BallReport {
  bool known = false;     // some ball track has been chosen once
  bool visible = false;   // seen within visible_timeout, or hidden by a robot within max_occlusion
                          // (or for as long as that robot reports the ball on its dribbler)
  bool occluded = false;  // not seen, assumed at a robot (moving with it)
  BallTrackEstimate estimate;
  double last_seen = 0.0;  // [s] capture time of the latest detection of the chosen track
};

class BallTracker {
 public:
  /// Tracks kept at once; beyond that, a new detection replaces the longest-unseen track.
  static constexpr std::size_t kMaxTracks = 8;
  /// Ball detections considered per camera frame (SSL-Vision reports a handful at most).
  static constexpr int kMaxBallsPerFrame = 16;

  /// Forgets every track.
  void reset();
  /// The ball detections of one camera frame captured at `t` [s] (observation clock), from
  /// `camera` (null when its calibration is unknown).
  void observe(const BallContext& context, const SSL_DetectionFrame& frame, double t,
               const TrackingCamera* camera);
  /// After a tick's frames: drops stale tracks and chooses the ball. `latest` [s] is the
  /// newest capture time seen; `robots` the robot slots estimated at `latest`, `robot_radius`
  /// [m] their hull radius.
  void select(const BallContext& context, double latest, std::span<const RobotSlot> robots,
              double robot_radius);
  /// The ball at `t` [s]; `robots` estimated at `t` (for a hidden ball).
  BallReport report(const BallContext& context, double t, std::span<const RobotSlot> robots) const;

  /// Tracks alive now (the ball and other candidates), for tests and annotations.
  std::size_t track_count() const;
  /// Index of the chosen track, or nullopt.
  std::optional<std::size_t> chosen() const { return main_; }

 private:
  struct Slot {
    bool active = false;
    BallTrack track;
  };
  struct Occlusion {
    std::size_t robot = 0;                             // slot index of the hiding robot
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // [m] ball centre in the robot's frame
    double since = 0.0;                                // [s] capture time it was last seen
  };

  std::size_t new_track_slot() const;
  /// Where the ball was, when a detection at `seen` [m] and `t` [s] may be the ball after a
  /// kick or an impact (within reach of the chosen ball's last estimate).
  std::optional<KickOrigin> kick_origin(const BallContext& context, const Eigen::Vector2d& seen,
                                        double t) const;

  std::array<Slot, kMaxTracks> slots_{};
  std::optional<std::size_t> main_;
  std::optional<Occlusion> occlusion_;
  /// [m] where the chosen ball was at the last select (its track, or the robot hiding it), and
  /// [s] when: new tracks that begin near it continue it.
  Eigen::Vector2d reference_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d reference_velocity_ = Eigen::Vector2d::Zero();  // [m/s] its velocity then
  double reference_time_ = 0.0;
  double latest_ = 0.0;
  // Per-frame scratch for the assignment of detections to tracks.
  std::array<bool, kMaxBallsPerFrame> assigned_{};
  std::array<bool, kMaxTracks> track_taken_{};
};

}  // namespace susano::ai
