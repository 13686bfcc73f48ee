#include "ai/strategies/super_strategy.h"

namespace susano::ai {

namespace {
/// Wall robots between the ball and our goal while the opponent may kick (Susano's choice: two
/// cover most of the goal from 0.7 m; one at their kickoff, from the centre).
constexpr int kFreeKickWall = 2;
constexpr int kKickoffWall = 1;
constexpr int kStopWall = 2;
}  // namespace

SuperStrategy::SuperStrategy()
    : stop_("Stop", kStopWall, FormationAnchor::kBall),
      kickoff_theirs_("KickoffTheirs", kKickoffWall, FormationAnchor::kBall),
      free_kick_theirs_("FreeKickTheirs", kFreeKickWall, FormationAnchor::kBall),
      placement_theirs_("PlacementTheirs", kFreeKickWall, FormationAnchor::kPlacementPosition) {}

Strategy& SuperStrategy::select(GameSituation situation, Possession possession) {
  // Normal play has one placeholder strategy for every possession until the attack and defense
  // strategies come; the possession estimate shapes its formation.
  (void)possession;
  switch (situation) {
    case GameSituation::kHalt:
      return halt_;
    case GameSituation::kStop:
      return stop_;
    case GameSituation::kRunning:
      return running_;
    case GameSituation::kOurKickoffPrepare:
    case GameSituation::kOurKickoff:
      return kickoff_ours_;
    case GameSituation::kTheirKickoffPrepare:
    case GameSituation::kTheirKickoff:
      return kickoff_theirs_;
    case GameSituation::kOurFreeKick:
      return free_kick_ours_;
    case GameSituation::kTheirFreeKick:
      return free_kick_theirs_;
    case GameSituation::kOurPenaltyPrepare:
    case GameSituation::kOurPenalty:
      return penalty_ours_;
    case GameSituation::kTheirPenaltyPrepare:
    case GameSituation::kTheirPenalty:
      return penalty_theirs_;
    case GameSituation::kOurPlacement:
      return placement_ours_;
    case GameSituation::kTheirPlacement:
      return placement_theirs_;
    case GameSituation::kTimeout:
      return timeout_;
  }
  return halt_;
}

void SuperStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  plan.clear();
  Strategy& s = select(context.world.situation, context.possession);
  if (&s != current_) {
    current_ = &s;
    s.enter(context);
  }
  plan.strategy = s.name();
  s.plan(context, plan);
}

}  // namespace susano::ai
