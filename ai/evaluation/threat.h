// How dangerous each opponent is for our goal: near it, with an open angle on it, able to get
// the ball (or holding it). The defense strategies mark and block the top of this list.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "ai/evaluation/pass_risk.h"
#include "ai/world_state.h"
#include "common/ball_model.h"
#include "common/ids.h"

namespace susano::ai {

/// Most opponents rated (pattern ids 0..15).
inline constexpr int kMaxThreats = static_cast<int>(kMaxRobotId) + 1;

/// The threat terms and their weights. Rationale and sources: docs/ai/evaluation.md.
struct ThreatParams {
  /// [m] From our goal centre: proximity 1 up to near_distance, 0 from far_distance on
  /// (Susano's choice).
  double near_distance = 2.0;
  double far_distance = 7.0;
  /// [rad] Open angle on our goal (past our keeper only) that rates 1, as for our shots.
  double good_open_angle = 0.3;
  /// [m] Aim margin inside our posts, as ShotParams::post_margin.
  double post_margin = 0.04;
  /// [m] An opponent centred this close to the ball (on the ground) holds it: threat 1
  /// (Susano's choice).
  double ball_holder_distance = 0.2;
  /// Weights of proximity, open angle, receiving (normalised by their sum; Susano's choice).
  double proximity_weight = 0.4;
  double angle_weight = 0.3;
  double receive_weight = 0.3;
  /// [m/s] The opponents' pass to it: arriving this fast, kicked at most this fast.
  double receive_speed = 2.5;
  double max_kick_speed = 6.5;
  /// How our robots intercept that pass.
  PassRiskParams interception;
};

/// One opponent's threat and its terms.
struct ThreatRating {
  std::uint32_t id = 0;       // the opponent's id
  int index = -1;             // into WorldState::theirs
  double threat = 0.0;        // [0, 1]
  double proximity = 0.0;     // [0, 1]
  double open_angle = 0.0;    // [rad] widest open interval of our goal past our keeper
  double angle_factor = 0.0;  // min(1, open_angle / good_open_angle)
  double receive = 0.0;       // [0, 1] 1 - the risk that we intercept a pass from the ball to it
  bool has_ball = false;
};

/// Every opponent's rating, most dangerous first (ties by id).
struct Threats {
  std::array<ThreatRating, kMaxThreats> ratings{};
  int count = 0;
  std::span<const ThreatRating> view() const {
    return std::span(ratings).first(static_cast<std::size_t>(count));
  }
};

/// Rates the first kMaxThreats opponents. Our keeper blocks the open angle, the others but
/// `ignore` (e.g. our markers) intercept. Allocation-free.
Threats rate_threats(const WorldState& world, const BallModel& model,
                     const ThreatParams& params = {}, std::span<const std::uint32_t> ignore = {});

}  // namespace susano::ai
