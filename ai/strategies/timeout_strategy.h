// A timeout (ours or theirs): every robot drives to a parking line along our touch line.
#pragma once

#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy.h"

namespace susano::ai {

class TimeoutStrategy : public Strategy {
 public:
  std::string_view name() const override { return "Timeout"; }
  void plan(StrategyContext& context, TeamPlan& plan) override;

 private:
  RoleTable table_;
};

}  // namespace susano::ai
