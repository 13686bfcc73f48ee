// The referee's commands with their team (as ssl-game-controller models them) and the game state
// they lead to (rules appendix B), with conversions to and from the Referee message's commands.
#pragma once

#include <optional>

#include "common/ids.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano::sim {

/// A command without its team, as the game controller's Command.type.
enum class CommandType {
  kHalt,
  kStop,
  kNormalStart,
  kForceStart,
  kDirect,         // DIRECT_FREE_*
  kKickoff,        // PREPARE_KICKOFF_*
  kPenalty,        // PREPARE_PENALTY_*
  kTimeout,        // TIMEOUT_*
  kBallPlacement,  // BALL_PLACEMENT_*
};

/// A command with the team it is for (only the team commands have one).
struct Command {
  CommandType type = CommandType::kHalt;
  std::optional<TeamColor> team;

  bool operator==(const Command&) const = default;
};

/// The Referee message's command for a command; a team command needs its team.
Referee_Command to_proto(const Command& command);
/// The command of a Referee message's command; nullopt for the deprecated GOAL_* commands.
/// The deprecated INDIRECT_FREE_* become direct free kicks (rules 5.3.3 has only one kind).
std::optional<Command> command_from_proto(Referee_Command command);

/// True for the commands that need a team.
bool needs_team(CommandType type);
/// The ball is in play or about to be brought into play (GC Command.IsRunning).
bool is_running(CommandType type);
/// Kickoff and penalty preparation (GC Command.IsPrepare).
bool is_prepare(CommandType type);

/// Where the game is, finer than the command: after NORMAL_START or a free kick the ball is not
/// in play until it moved (rules 5.4).
enum class GamePhase {
  kHalt,
  kTimeout,
  kStop,
  kBallPlacement,
  kPrepareKickoff,
  kPreparePenalty,
  kKickoff,   // NORMAL_START after a kickoff preparation, ball not yet in play
  kFreeKick,  // DIRECT_FREE, ball not yet in play
  kPenalty,   // NORMAL_START after a penalty preparation, until the game is stopped
  kRunning,   // ball in play
};

struct GameState {
  GamePhase phase = GamePhase::kHalt;
  std::optional<TeamColor> team;  // the team the phase is for (kicker, placer, ...)

  bool operator==(const GameState&) const = default;
};

/// The ball is in play in this phase or may be brought into play (free kick, kickoff, penalty).
bool ball_may_be_played(GamePhase phase);

/// The SSL protocol's team of a colour, and back (UNKNOWN is nullopt).
::Team to_proto(TeamColor team);
std::optional<TeamColor> team_from_proto(::Team team);

}  // namespace susano::sim
