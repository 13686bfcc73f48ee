// What the referee's current command means for one team: the situations every controller must
// obey (halt, stop, our or their kickoff / free kick / penalty / placement, running play).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "common/geometry.h"
#include "common/ids.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano {

enum class GameSituation {
  kHalt,               // no robot may move
  kStop,               // slow (< 1.5 m/s) and 0.5 m away from the ball
  kRunning,            // normal play (after NORMAL_START of a free kick, or FORCE_START)
  kOurKickoffPrepare,  // PREPARE_KICKOFF for us: get in position, do not touch the ball yet
  kTheirKickoffPrepare,
  kOurKickoff,     // NORMAL_START after our PREPARE_KICKOFF: take the kick
  kTheirKickoff,   // NORMAL_START after theirs: stay back until the ball moved
  kOurFreeKick,    // DIRECT_FREE for us: take the kick
  kTheirFreeKick,  // keep 0.5 m from the ball
  kOurPenaltyPrepare,
  kTheirPenaltyPrepare,
  kOurPenalty,  // NORMAL_START after our PREPARE_PENALTY
  kTheirPenalty,
  kOurPlacement,    // BALL_PLACEMENT for us: bring the ball to the designated position
  kTheirPlacement,  // keep away from the ball and its path
  kTimeout,
};

std::string_view to_string(GameSituation situation);

/// The situation for `team` given the referee message. A NORMAL_START is read in the light of the
/// preparation command before it (not in the message itself: the caller passes the last
/// preparation command it saw, or nullopt).
GameSituation game_situation(const Referee& referee, TeamColor team,
                             std::optional<Referee_Command> last_preparation);

/// Follows the referee messages for one team, remembering the last preparation command so that
/// NORMAL_START is read right.
class RefereeSituationTracker {
 public:
  explicit RefereeSituationTracker(TeamColor team) : team_(team) {}

  /// Feeds the latest referee message (may be the same as last time).
  void update(const Referee& referee);
  GameSituation situation() const { return situation_; }
  /// Where the ball must be placed [m] (designated_position is in mm), when the referee says.
  std::optional<Vec2> designated_position() const { return designated_position_; }
  /// The referee's goalkeeper id for this team.
  std::uint32_t own_goalkeeper() const { return own_goalkeeper_; }
  /// True when this team's goal is at positive x.
  bool own_goal_on_positive_x() const { return own_goal_on_positive_x_; }

 private:
  TeamColor team_;
  GameSituation situation_ = GameSituation::kHalt;
  std::optional<Referee_Command> last_preparation_;
  std::optional<Vec2> designated_position_;
  std::uint32_t own_goalkeeper_ = 0;
  bool own_goal_on_positive_x_ = false;
  std::uint32_t last_counter_ = 0;
  bool seen_ = false;
};

}  // namespace susano
