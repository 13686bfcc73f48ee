// The rating of one pass from the ball to a receive point (Thunderbots' product of terms, TIGERs'
// axes): can it be passed, how likely it is intercepted, can a receiver be there, can it score.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

#include "ai/evaluation/pass_path.h"
#include "ai/evaluation/pass_risk.h"
#include "ai/evaluation/shot.h"
#include "ai/world_state.h"
#include "common/ball_model.h"
#include "common/geometry.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// On the ground or over the robots.
enum class PassKind { kStraight, kChip };
std::string_view to_string(PassKind kind);

/// How passes are chosen and judged. Rationale and sources: docs/ai/evaluation.md.
struct PassParams {
  /// [s] From now until the kick: 0 for a pass now, the planned wait for a later one
  /// (Thunderbots give each pass a start time).
  double kick_delay = 0.0;
  /// [m/s] Wanted arrival speed: fast against interceptors, slow enough to trap (the seed's
  /// Pass_kick aims at a receivable speed; the value is Susano's choice).
  double receive_speed = 2.5;
  /// [m/s] A straight pass arriving slower than this is refused (it dies on the way).
  double min_receive_speed = 0.3;
  /// [m/s] Our straight and chip kick limits (RobotSpecs defaults: the rules' 6.5, 5.0).
  double max_kick_speed = 6.5;
  double max_chip_speed = 5.0;
  /// [rad] Chip angle above the ground (45 degrees: the longest flight per speed).
  double chip_angle = to_radians(45.0);
  /// A chip's first touchdown at this fraction of the distance: it has hopped low by the
  /// receiver (Susano's choice).
  double chip_touchdown_fraction = 0.6;
  /// [m] A chip must be at most this high at the receiver (about the dribbler's height).
  double max_receive_height = 0.05;
  /// [m] Robots cannot touch a chipped ball higher than this (RobotSpecs default height).
  double robot_height = 0.15;
  /// [m] Shorter passes are refused (Thunderbots: "not too close"; gains nothing).
  double min_pass_distance = 0.5;
  /// [m] Receive points stay this far inside the field lines and outside both defense areas.
  double field_margin = 0.2;
  double defense_area_margin = 0.2;
  /// Interceptors: the opponents, as pass_risk judges them.
  PassRiskParams risk;
  /// Our receiver's limits for its time to the receive point (stopping there).
  RobotLimits receiver_limits;
  /// [s] The receiver should be there this long before the ball (InterceptionParams.min_slack).
  double receiver_min_slack = 0.1;
  /// [s] Its term falls from 1 to 0 as it is this much later than that (Susano's choice).
  double receiver_late_tolerance = 0.5;
  /// Shot term: shot_floor + (1 - shot_floor) * the shot's rating from the receive point, so
  /// that a safe pass without a shot still counts (Susano's choice).
  double shot_floor = 0.3;
  /// How the shot from the receive point is judged.
  ShotParams shot;
  /// Ratings below this count as 0; rating stops once the terms so far fall below it.
  double min_rating = 0.05;
};

/// One pass with the terms of its rating.
struct PassRating {
  PassKind kind = PassKind::kStraight;
  Vec2 from = Vec2::Zero();               // [m] the kick point
  Vec2 to = Vec2::Zero();                 // [m] the receive point
  std::optional<std::uint32_t> receiver;  // our robot's id, when one was given
  double distance = 0.0;                  // [m]
  double kick_speed = 0.0;                // [m/s] straight: the kick; chip: the 3D chip speed
  double arrival_speed = 0.0;             // [m/s] horizontal, at the receive point
  /// [s] from now (kick_delay included) to the receive point
  double ball_time = std::numeric_limits<double>::infinity();
  double receiver_time = 0.0;    // [s] the receiver's time there (0 without one)
  PassRisk risk;                 // the most dangerous opponent
  Shot shot;                     // from the receive point
  bool feasible = false;         // the kick limits allow it and it arrives receivable
  double position_factor = 0.0;  // 1 in the field, out of the defense areas, far enough
  double safety_factor = 0.0;    // 1 - risk.risk (1 until rated)
  double receiver_factor = 0.0;  // 1 when the receiver is there in time
  double shot_factor = 0.0;      // shot_floor .. 1 (1 until rated)
  bool risk_rated = false;       // `risk` and safety_factor are filled in
  bool shot_rated = false;       // `shot` and shot_factor are filled in
  /// Product of the four factors in [0, 1] (0: infeasible or below min_rating); an upper bound
  /// while terms are unrated.
  double rating = 0.0;
};

/// The pass of `kind` from `from` [m] to `to` [m] for our robot `receiver` (nullptr: no
/// receiver term) against `world`'s opponents. Allocation-free.
PassRating rate_pass(const WorldState& world, const BallModel& model, const Vec2& from,
                     const Vec2& to, const TrackedRobot* receiver, PassKind kind,
                     const PassParams& params = {});

/// The stages of rate_pass for a sampler: the cheap terms (the others count as 1), the risk, the
/// shot (the same for every pass to a point). A stage does nothing once the rating is 0.
PassRating plan_pass(const WorldState& world, const BallModel& model, const Vec2& from,
                     const Vec2& to, const TrackedRobot* receiver, PassKind kind,
                     const PassParams& params = {});
void add_risk_term(PassRating& pass, const WorldState& world, const BallModel& model,
                   const PassParams& params = {});
void add_shot_term(PassRating& pass, const Shot& shot, const PassParams& params = {});

}  // namespace susano::ai
