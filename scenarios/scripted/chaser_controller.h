// `chaser`: every field robot goes for the ball and kicks it towards the opponent goal; the
// keeper guards its goal. It obeys the referee (halt, stop distance and speed, kickoff and free
// kick positions) so that matches between chasers flow, but plays no tactics at all.
#pragma once

#include <string>

#include "scenarios/scripted/scripted_team.h"

namespace susano::scenarios {

using ChaserParams = ScriptedTeamParams;

class ChaserController : public ScriptedTeam {
 public:
  explicit ChaserController(TeamColor team, ChaserParams params = {});

  std::string name() const override { return "chaser"; }

 protected:
  RobotCommand play_robot(const SeenRobot& robot) override;
};

}  // namespace susano::scenarios
