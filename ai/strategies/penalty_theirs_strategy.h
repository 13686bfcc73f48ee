// Their penalty kick: the keeper on our goal line across from the ball, the others more than 1 m
// behind the ball.
#pragma once

#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy.h"

namespace susano::ai {

class PenaltyTheirsStrategy : public Strategy {
 public:
  std::string_view name() const override { return "PenaltyTheirs"; }
  void plan(StrategyContext& context, TeamPlan& plan) override;

 private:
  RoleTable table_;
};

}  // namespace susano::ai
