// RUNNING (normal play), the placeholder until the seed's attack and defense strategies
// (PassShoot, DribbleShoot, Man2Man, Zone) come: the robot that gets to the ball first takes it
// (traps it if it moves, then shoots at the widest open angle or passes when the shot is poor and
// a pass rates well), a pass's receiver waits for it, the others hold a formation of defenders
// between the ball and our goal and supporters spread for passes, more forward when the
// possession finder gives us the ball.
#pragma once

#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy.h"

namespace susano::ai {

class RunningStrategy : public Strategy {
 public:
  std::string_view name() const override { return "Running"; }
  void enter(StrategyContext& context) override;
  void plan(StrategyContext& context, TeamPlan& plan) override;

 private:
  RoleTable table_;
};

}  // namespace susano::ai
