// `idle`: robots hold a formation in their own half and the keeper follows the ball on its goal
// line. Useful as an opponent that never attacks, and for demos. Obeys HALT and the STOP distance.
#pragma once

#include <string>

#include "common/controller.h"
#include "scenarios/observed_world.h"
#include "scenarios/scripted/motion.h"

namespace susano::scenarios {

class IdleController : public Controller {
 public:
  explicit IdleController(TeamColor team, MotionLimits motion = {});

  std::string name() const override { return "idle"; }
  void tick(const Observation& observation, TeamCommand& command) override;

 private:
  ObservedWorld world_;
  MotionLimits motion_;
};

/// Formation spot `index` (0-based, field robots only) for a team whose goal is on `side`, as
/// fractions of the half length and half width turned into metres. Spots cycle for big teams.
Eigen::Vector2d formation_spot(const FieldGeometry& field, int side, int index);

}  // namespace susano::scenarios
