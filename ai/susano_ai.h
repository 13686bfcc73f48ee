// The Susano team AI as a Controller: each tick it tracks the world from the observation, finds
// the possession (TDP eq. (1)-(8)), predicts the ball, lets the SuperStrategy decide every robot's
// tactic and play, navigates the plays' moves around the other robots and the rules' areas, and
// reports its decisions as annotations.
#pragma once

#include <string>

#include "ai/ai_params.h"
#include "ai/ball_prediction.h"
#include "ai/evaluation/pass_sampler.h"
#include "ai/navigation/navigator.h"
#include "ai/possession.h"
#include "ai/roles/role_assignment.h"
#include "ai/strategies/ball_in_play.h"
#include "ai/strategies/game_memory.h"
#include "ai/strategies/super_strategy.h"
#include "ai/strategies/team_plan.h"
#include "ai/tactics/dribble_guard.h"
#include "ai/tactics/robot_skills.h"
#include "ai/team_frame.h"
#include "ai/tracking/tracker.h"
#include "common/controller.h"

namespace susano::ai {

class SusanoAi : public Controller {
 public:
  explicit SusanoAi(const AiParams& params = {});

  std::string name() const override { return "ai"; }
  /// One tick; allocation-free after the first ticks of each kind of situation.
  void tick(const Observation& observation, TeamCommand& command) override;

  const AiParams& params() const { return params_; }
  /// The world of the last tick as the strategies saw it (tests): the tracker's, with the
  /// situation RUNNING once a set piece's ball has moved.
  const WorldState& world() const { return world_; }
  /// The last tick's decision (team frame; tests).
  const TeamPlan& plan() const { return plan_; }
  const PossessionFinder& possession() const { return possession_; }
  const Navigator& navigator() const { return navigator_; }

 private:
  /// Drops from world_.ours the robots that are not on the field or beyond the referee's
  /// max_allowed_bots, so that no strategy plans for them and no command goes to them.
  void keep_robots_on_field(const Observation& observation);
  void execute(const TeamFrame& frame, TeamCommand& command);
  void annotate(const TeamFrame& frame, TeamCommand& command) const;

  AiParams params_;
  Tracker tracker_;
  WorldState world_;  // the tracker's world with the situation of ball_in_play_
  BallInPlay ball_in_play_;
  PossessionFinder possession_;
  BallPredictor ball_predictor_;
  Navigator navigator_;
  RoleAssigner roles_;
  PassSampler passes_;
  SkillBank skills_;
  GameMemory memory_;
  SuperStrategy super_;
  TeamPlan plan_;
  DribbleGuard dribble_guard_;
};

}  // namespace susano::ai
