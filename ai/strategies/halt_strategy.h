// HALT: every robot brakes to rest as hard as it can (the rules give 2 s).
#pragma once

#include "ai/strategies/strategy.h"

namespace susano::ai {

class HaltStrategy : public Strategy {
 public:
  std::string_view name() const override { return "Halt"; }
  void plan(StrategyContext& context, TeamPlan& plan) override;
};

}  // namespace susano::ai
