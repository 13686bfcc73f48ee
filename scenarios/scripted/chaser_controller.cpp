#include "scenarios/scripted/chaser_controller.h"

namespace susano::scenarios {

ChaserController::ChaserController(TeamColor team, ChaserParams params)
    : ScriptedTeam(team, params) {}

RobotCommand ChaserController::play_robot(const SeenRobot& robot) {
  return kick_ball_towards(robot, world().ball()->position, world().opponent_goal(),
                           team_params().kick_speed);
}

}  // namespace susano::scenarios
