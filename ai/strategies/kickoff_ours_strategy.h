// Our kickoff, prepare and start: the kicker waits behind the ball in the centre and kicks (a pass
// or a shot) after NORMAL_START; the others wait in our half.
#pragma once

#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy.h"

namespace susano::ai {

class KickoffOursStrategy : public Strategy {
 public:
  std::string_view name() const override { return "KickoffOurs"; }
  void plan(StrategyContext& context, TeamPlan& plan) override;

 private:
  RoleTable table_;
};

}  // namespace susano::ai
