// Our free kick: the robot that gets to the ball first kicks it (a pass to a free team mate or a
// shot when the shot is open); the keeper takes a ball in our defense area; the others spread for
// passes.
#pragma once

#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy.h"

namespace susano::ai {

class FreeKickOursStrategy : public Strategy {
 public:
  std::string_view name() const override { return "FreeKickOurs"; }
  void plan(StrategyContext& context, TeamPlan& plan) override;

 private:
  RoleTable table_;
};

}  // namespace susano::ai
