// Our penalty kick: the kicker lines up behind the ball and, after NORMAL_START, shoots at the open
// side of the goal; the others wait more than 1 m behind the ball.
#pragma once

#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy.h"

namespace susano::ai {

class PenaltyOursStrategy : public Strategy {
 public:
  std::string_view name() const override { return "PenaltyOurs"; }
  void plan(StrategyContext& context, TeamPlan& plan) override;

 private:
  RoleTable table_;
};

}  // namespace susano::ai
