#include "sim/kicker.h"

#include <cmath>

#include "common/geometry.h"
#include "sim/ball.h"
#include "sim/robot.h"

namespace susano::sim {

void fire_kickers(std::span<Robot> robots, Ball& ball, double now, const KickerParams& params,
                  std::vector<SimEvent>& events) {
  for (Robot& robot : robots) {
    if (!robot.present() || !robot.wants_kick(now) || !robot.ball_relation().front_contact) {
      continue;
    }
    const double speed = robot.kick_speed();
    const double angle = robot.kick_angle();
    const Vec2 v_xy = robot.velocity() + speed * std::cos(angle) * robot.heading();
    const double vz = speed * std::sin(angle);
    ball.kick(v_xy, vz);
    robot.kicked(now, params.recharge_time);
    SimEvent event;
    event.type = SimEventType::kKick;
    event.time = now;
    event.robot = robot.id();
    event.position = ball.position();
    event.speed = std::sqrt(v_xy.squaredNorm() + vz * vz);
    event.kick_angle = angle * 180.0 / kPi;
    events.push_back(event);
    // One kick per step: the ball has left every other front.
    return;
  }
}

}  // namespace susano::sim
