// Our ball placement: the robot nearest the ball dribbles it to the referee's position (within 0.15
// m) and backs off; the others keep 0.5 m off the line from the ball to the target.
#pragma once

#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy.h"

namespace susano::ai {

class PlacementOursStrategy : public Strategy {
 public:
  std::string_view name() const override { return "PlaceBall"; }
  void plan(StrategyContext& context, TeamPlan& plan) override;

 private:
  RoleTable table_;
};

}  // namespace susano::ai
