#include "common/referee_situation.h"

namespace susano {

namespace {

// Millimetres per metre: designated_position is in SSL-Vision coordinates.
constexpr double kMillimetresPerMetre = 1000.0;

bool is_preparation(Referee_Command command) {
  switch (command) {
    case Referee_Command_PREPARE_KICKOFF_BLUE:
    case Referee_Command_PREPARE_KICKOFF_YELLOW:
    case Referee_Command_PREPARE_PENALTY_BLUE:
    case Referee_Command_PREPARE_PENALTY_YELLOW:
      return true;
    default:
      return false;
  }
}

}  // namespace

std::string_view to_string(GameSituation situation) {
  switch (situation) {
    case GameSituation::kHalt:
      return "halt";
    case GameSituation::kStop:
      return "stop";
    case GameSituation::kRunning:
      return "running";
    case GameSituation::kOurKickoffPrepare:
      return "our_kickoff_prepare";
    case GameSituation::kTheirKickoffPrepare:
      return "their_kickoff_prepare";
    case GameSituation::kOurKickoff:
      return "our_kickoff";
    case GameSituation::kTheirKickoff:
      return "their_kickoff";
    case GameSituation::kOurFreeKick:
      return "our_free_kick";
    case GameSituation::kTheirFreeKick:
      return "their_free_kick";
    case GameSituation::kOurPenaltyPrepare:
      return "our_penalty_prepare";
    case GameSituation::kTheirPenaltyPrepare:
      return "their_penalty_prepare";
    case GameSituation::kOurPenalty:
      return "our_penalty";
    case GameSituation::kTheirPenalty:
      return "their_penalty";
    case GameSituation::kOurPlacement:
      return "our_placement";
    case GameSituation::kTheirPlacement:
      return "their_placement";
    case GameSituation::kTimeout:
      return "timeout";
  }
  return "unknown";
}

GameSituation game_situation(const Referee& referee, TeamColor team,
                             std::optional<Referee_Command> last_preparation) {
  const bool blue = team == TeamColor::kBlue;
  // "ours" when the command names our colour.
  const auto pick = [blue](bool for_blue, GameSituation ours, GameSituation theirs) {
    return for_blue == blue ? ours : theirs;
  };
  switch (referee.command()) {
    case Referee_Command_HALT:
      return GameSituation::kHalt;
    case Referee_Command_STOP:
      return GameSituation::kStop;
    case Referee_Command_FORCE_START:
      return GameSituation::kRunning;
    case Referee_Command_NORMAL_START:
      if (last_preparation) {
        switch (*last_preparation) {
          case Referee_Command_PREPARE_KICKOFF_BLUE:
            return pick(true, GameSituation::kOurKickoff, GameSituation::kTheirKickoff);
          case Referee_Command_PREPARE_KICKOFF_YELLOW:
            return pick(false, GameSituation::kOurKickoff, GameSituation::kTheirKickoff);
          case Referee_Command_PREPARE_PENALTY_BLUE:
            return pick(true, GameSituation::kOurPenalty, GameSituation::kTheirPenalty);
          case Referee_Command_PREPARE_PENALTY_YELLOW:
            return pick(false, GameSituation::kOurPenalty, GameSituation::kTheirPenalty);
          default:
            break;
        }
      }
      return GameSituation::kRunning;
    case Referee_Command_PREPARE_KICKOFF_BLUE:
      return pick(true, GameSituation::kOurKickoffPrepare, GameSituation::kTheirKickoffPrepare);
    case Referee_Command_PREPARE_KICKOFF_YELLOW:
      return pick(false, GameSituation::kOurKickoffPrepare, GameSituation::kTheirKickoffPrepare);
    case Referee_Command_PREPARE_PENALTY_BLUE:
      return pick(true, GameSituation::kOurPenaltyPrepare, GameSituation::kTheirPenaltyPrepare);
    case Referee_Command_PREPARE_PENALTY_YELLOW:
      return pick(false, GameSituation::kOurPenaltyPrepare, GameSituation::kTheirPenaltyPrepare);
    case Referee_Command_DIRECT_FREE_BLUE:
      return pick(true, GameSituation::kOurFreeKick, GameSituation::kTheirFreeKick);
    case Referee_Command_DIRECT_FREE_YELLOW:
      return pick(false, GameSituation::kOurFreeKick, GameSituation::kTheirFreeKick);
    case Referee_Command_BALL_PLACEMENT_BLUE:
      return pick(true, GameSituation::kOurPlacement, GameSituation::kTheirPlacement);
    case Referee_Command_BALL_PLACEMENT_YELLOW:
      return pick(false, GameSituation::kOurPlacement, GameSituation::kTheirPlacement);
    case Referee_Command_TIMEOUT_BLUE:
    case Referee_Command_TIMEOUT_YELLOW:
      return GameSituation::kTimeout;
    default:
      // The deprecated commands (indirect free kicks, GOAL_*) are no longer sent by the game
      // controller; treat them as a stop, the safe reading.
      return GameSituation::kStop;
  }
}

void RefereeSituationTracker::update(const Referee& referee) {
  if (!seen_ || referee.command_counter() != last_counter_) {
    // A new command: a preparation is remembered until a command that is neither it nor the
    // NORMAL_START that follows it.
    if (is_preparation(referee.command())) {
      last_preparation_ = referee.command();
    } else if (referee.command() != Referee_Command_NORMAL_START) {
      last_preparation_.reset();
    }
    last_counter_ = referee.command_counter();
    seen_ = true;
  }
  situation_ = game_situation(referee, team_, last_preparation_);
  const Referee_TeamInfo& info = team_ == TeamColor::kBlue ? referee.blue() : referee.yellow();
  own_goalkeeper_ = info.goalkeeper();
  const bool blue_positive = referee.blue_team_on_positive_half();
  own_goal_on_positive_x_ = team_ == TeamColor::kBlue ? blue_positive : !blue_positive;
  if (referee.has_designated_position()) {
    designated_position_ =
        Vec2(referee.designated_position().x(), referee.designated_position().y()) /
        kMillimetresPerMetre;
  } else {
    designated_position_.reset();
  }
}

}  // namespace susano
