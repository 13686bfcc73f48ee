// Mapping between commands with a team and the Referee message's commands.
#include "sim/referee/game_state.h"

namespace susano::sim {

namespace {

// Deprecated commands, by number (PROTOCOLS.md section 3.1) so that their deprecated names are
// not used.
constexpr int kIndirectFreeYellow = 10;
constexpr int kIndirectFreeBlue = 11;

Referee_Command by_team(const Command& c, Referee_Command blue, Referee_Command yellow) {
  return c.team.value_or(TeamColor::kBlue) == TeamColor::kBlue ? blue : yellow;
}

}  // namespace

Referee_Command to_proto(const Command& c) {
  switch (c.type) {
    case CommandType::kHalt:
      return Referee_Command_HALT;
    case CommandType::kStop:
      return Referee_Command_STOP;
    case CommandType::kNormalStart:
      return Referee_Command_NORMAL_START;
    case CommandType::kForceStart:
      return Referee_Command_FORCE_START;
    case CommandType::kDirect:
      return by_team(c, Referee_Command_DIRECT_FREE_BLUE, Referee_Command_DIRECT_FREE_YELLOW);
    case CommandType::kKickoff:
      return by_team(c, Referee_Command_PREPARE_KICKOFF_BLUE,
                     Referee_Command_PREPARE_KICKOFF_YELLOW);
    case CommandType::kPenalty:
      return by_team(c, Referee_Command_PREPARE_PENALTY_BLUE,
                     Referee_Command_PREPARE_PENALTY_YELLOW);
    case CommandType::kTimeout:
      return by_team(c, Referee_Command_TIMEOUT_BLUE, Referee_Command_TIMEOUT_YELLOW);
    case CommandType::kBallPlacement:
      return by_team(c, Referee_Command_BALL_PLACEMENT_BLUE, Referee_Command_BALL_PLACEMENT_YELLOW);
  }
  return Referee_Command_HALT;
}

std::optional<Command> command_from_proto(Referee_Command command) {
  constexpr auto kBlue = TeamColor::kBlue;
  constexpr auto kYellow = TeamColor::kYellow;
  switch (command) {
    case Referee_Command_HALT:
      return Command{CommandType::kHalt, std::nullopt};
    case Referee_Command_STOP:
      return Command{CommandType::kStop, std::nullopt};
    case Referee_Command_NORMAL_START:
      return Command{CommandType::kNormalStart, std::nullopt};
    case Referee_Command_FORCE_START:
      return Command{CommandType::kForceStart, std::nullopt};
    case Referee_Command_PREPARE_KICKOFF_YELLOW:
      return Command{CommandType::kKickoff, kYellow};
    case Referee_Command_PREPARE_KICKOFF_BLUE:
      return Command{CommandType::kKickoff, kBlue};
    case Referee_Command_PREPARE_PENALTY_YELLOW:
      return Command{CommandType::kPenalty, kYellow};
    case Referee_Command_PREPARE_PENALTY_BLUE:
      return Command{CommandType::kPenalty, kBlue};
    case Referee_Command_DIRECT_FREE_YELLOW:
      return Command{CommandType::kDirect, kYellow};
    case Referee_Command_DIRECT_FREE_BLUE:
      return Command{CommandType::kDirect, kBlue};
    case Referee_Command_TIMEOUT_YELLOW:
      return Command{CommandType::kTimeout, kYellow};
    case Referee_Command_TIMEOUT_BLUE:
      return Command{CommandType::kTimeout, kBlue};
    case Referee_Command_BALL_PLACEMENT_YELLOW:
      return Command{CommandType::kBallPlacement, kYellow};
    case Referee_Command_BALL_PLACEMENT_BLUE:
      return Command{CommandType::kBallPlacement, kBlue};
    default:
      break;
  }
  if (static_cast<int>(command) == kIndirectFreeYellow)
    return Command{CommandType::kDirect, kYellow};
  if (static_cast<int>(command) == kIndirectFreeBlue) return Command{CommandType::kDirect, kBlue};
  return std::nullopt;  // GOAL_* (deprecated) or not a command
}

bool needs_team(CommandType type) {
  switch (type) {
    case CommandType::kDirect:
    case CommandType::kKickoff:
    case CommandType::kPenalty:
    case CommandType::kTimeout:
    case CommandType::kBallPlacement:
      return true;
    default:
      return false;
  }
}

bool is_running(CommandType type) {
  return type == CommandType::kDirect || type == CommandType::kNormalStart ||
         type == CommandType::kForceStart;
}

bool is_prepare(CommandType type) {
  return type == CommandType::kKickoff || type == CommandType::kPenalty;
}

bool ball_may_be_played(GamePhase phase) {
  return phase == GamePhase::kKickoff || phase == GamePhase::kFreeKick ||
         phase == GamePhase::kPenalty || phase == GamePhase::kRunning;
}

::Team to_proto(TeamColor team) {
  return team == TeamColor::kBlue ? ::Team::BLUE : ::Team::YELLOW;
}

std::optional<TeamColor> team_from_proto(::Team team) {
  if (team == ::Team::BLUE) return TeamColor::kBlue;
  if (team == ::Team::YELLOW) return TeamColor::kYellow;
  return std::nullopt;
}

}  // namespace susano::sim
