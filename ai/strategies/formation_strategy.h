// The strategies in which we wait for the opponent or the referee (STOP, their kickoff, their
// free kick, their ball placement): the keeper guards the goal, the others take a formation of
// wall, defenders and supporters against the ball (or the placement position) under the rules'
// constraints of the situation.
#pragma once

#include <string_view>

#include "ai/strategies/formation.h"
#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy.h"

namespace susano::ai {

/// Which point the formation forms against.
enum class FormationAnchor {
  kBall,               // the ball
  kPlacementPosition,  // where the ball is being placed (the ball when there is none)
};

class FormationStrategy : public Strategy {
 public:
  /// `name`: static storage ("Stop", "KickoffTheirs", "FreeKickTheirs", "PlacementTheirs").
  /// `walls`: wall robots between the anchor and our goal.
  FormationStrategy(std::string_view name, int walls, FormationAnchor anchor)
      : name_(name), walls_(walls), anchor_(anchor) {}
  std::string_view name() const override { return name_; }
  void plan(StrategyContext& context, TeamPlan& plan) override;

 private:
  std::string_view name_;
  int walls_;
  FormationAnchor anchor_;
  RoleTable table_;
};

}  // namespace susano::ai
