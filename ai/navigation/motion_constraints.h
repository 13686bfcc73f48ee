// The rules as constraints on one robot's motion, which a strategy switches on per robot: areas
// to stay out of, distances to keep, a speed cap. rule_constraints() gives the ones the referee's
// situation asks of every robot; tactics add or lift single ones (the keeper, the kicker).
#pragma once

#include <optional>

#include "ai/world_state.h"
#include "common/geometry.h"
#include "common/referee_situation.h"

namespace susano::ai {

/// Where the field ends for a robot.
enum class FieldBound {
  kNone,              // anywhere (the walls still stop it)
  kFieldAndBoundary,  // inside the walls: the field and its boundary (the default)
  kField,             // inside the field lines (the ball is out when it leaves them)
};

/// A segment to keep away from, e.g. the line from the ball to the placement position.
struct KeepOffSegment {
  Segment segment;        // [m] team frame
  double distance = 0.5;  // [m] from the segment to the robot's side
};

/// Constraints on one robot's motion. Distances are to the robot's side (its radius is added
/// by the navigation), as the rules measure them.
struct MotionConstraints {
  /// Stay out of our defense area: every robot but the keeper (rules 8.4.1 Multiple Defenders).
  bool avoid_own_defense_area = true;
  /// Stay out of the opponent's defense area (rules 8.4.2: touching the ball partly inside it is
  /// a foul; keeping the whole robot out is simplest).
  bool avoid_opponent_defense_area = true;
  /// [m] kept from the opponent's defense area: 0.2 in STOP and free kicks (rules 8.4.1).
  double opponent_defense_area_distance = 0.0;
  /// [m] kept from our own defense area when avoiding it.
  double own_defense_area_distance = 0.0;
  FieldBound field_bound = FieldBound::kFieldAndBoundary;
  /// [m] from the ball centre to the robot's side: 0.5 in STOP, for the defenders at free kicks
  /// and kickoffs (rules 5.1.1, 5.3.3).
  std::optional<double> ball_distance;
  /// Do not touch the ball on the way (a moving obstacle of the ball's size).
  bool avoid_ball = false;
  /// The robot plays the ball (a kick's approach and strike): opponents next to the ball are
  /// kept at touching distance only, without margin or growth, so that an opponent standing by
  /// the ball does not keep the robot from it. A slow contact is no crash (rules 8.4.2 judge
  /// the crash by the robots' speed).
  bool contest_ball = false;
  /// [m/s] the speed the rules allow: 1.5 in STOP (rules 5.1.1). The navigation keeps below it
  /// by its speed_cap_margin.
  std::optional<double> max_speed;
  /// The ball placement corridor: 0.5 m from the line from ball to target (rules 8.4.3).
  std::optional<KeepOffSegment> keep_off;
  /// [m] the robot's side stays at x <= max_x (team frame): our own half at kickoffs is 0
  /// (rules 5.3.2), 1 m behind the ball at a penalty (rules 5.3.5).
  std::optional<double> max_x;
  /// [m] the robot's side stays at x >= min_x (team frame): behind the ball at their penalty.
  std::optional<double> min_x;
};

/// The rules' distances and speeds (SSL rules 2026; the same values as the referee's).
struct RuleDistances {
  double stop_max_speed = 1.5;               // [m/s] rules 5.1.1
  double stop_ball_distance = 0.5;           // [m] rules 5.1.1
  double defender_ball_distance = 0.5;       // [m] rules 5.3.3
  double defense_area_distance = 0.2;        // [m] rules 8.4.1
  double penalty_behind_distance = 1.0;      // [m] rules 5.3.5
  double placement_corridor_distance = 0.5;  // [m] rules 8.4.3
};
/// The constraints the rules put on every robot of ours in `situation` (the keeper when
/// `keeper`), given the ball and the placement position in `world`:
/// - always: the defense areas (ours except for the keeper), the field and boundary;
/// - STOP: 1.5 m/s, 0.5 m from the ball, 0.2 m from the opponent's defense area (rules 5.1.1,
///   8.4.1);
/// - their kickoff: own half and 0.5 m from the ball (outside the centre circle); ours: own half
///   (rules 5.3.2), lifted for the kicker by its tactic;
/// - their free kick: 0.5 m from the ball, 0.2 m from the opponent's defense area; ours: 0.2 m
///   from the opponent's defense area (rules 5.3.3, 8.4.1);
/// - penalties: 1 m behind the ball, the keeper excepted (rules 5.3.5);
/// - their ball placement: 0.5 m from the line from the ball to the target (rules 8.4.3).
/// The distances come from `rules`.
MotionConstraints rule_constraints(GameSituation situation, bool keeper, const WorldState& world,
                                   const RuleDistances& rules = {});

}  // namespace susano::ai
