#include "sim/kicker.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"
#include "sim/ball.h"
#include "sim/robot.h"

namespace susano::sim {

KickNoise::KickNoise(const RobotRealism& realism, std::uint64_t seed)
    : realism_(realism),
      speed_random_(stream_seed(seed, RandomStream::kKickSpeed)),
      direction_random_(stream_seed(seed, RandomStream::kKickDirection)),
      chip_random_(stream_seed(seed, RandomStream::kChipAngle)) {}

double KickNoise::speed(double speed) {
  const double absolute = realism_.kick_speed_noise;
  const double relative = realism_.kick_speed_noise_relative * speed;
  if (absolute <= 0.0 && relative <= 0.0) return speed;
  // Independent errors: their variances add.
  return std::max(speed + speed_random_.normal(std::hypot(absolute, relative)), 0.0);
}

double KickNoise::direction_error() {
  return direction_random_.normal(realism_.kick_direction_noise);
}

double KickNoise::chip_angle(double angle) {
  if (angle <= 0.0 || realism_.chip_angle_noise <= 0.0) return angle;
  constexpr double kMaxAngle = to_radians(kMaxKickAngle);
  return std::clamp(angle + chip_random_.normal(realism_.chip_angle_noise), 0.0, kMaxAngle);
}

void fire_kickers(std::span<Robot> robots, Ball& ball, double now, const KickerParams& params,
                  KickNoise& noise, std::vector<SimEvent>& events) {
  for (Robot& robot : robots) {
    if (!robot.present() || !robot.wants_kick(now) || !robot.ball_relation().front_contact) {
      continue;
    }
    const double commanded = robot.kick_speed();
    const double speed = noise.speed(commanded);
    const double angle = noise.chip_angle(robot.kick_angle());
    const double error = noise.direction_error();
    const Vec2 direction = error == 0.0 ? robot.heading() : rotate(robot.heading(), error);
    const Vec2 v_xy = robot.velocity() + speed * std::cos(angle) * direction;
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
    event.kick_direction = angle_of(v_xy);
    event.commanded_speed = commanded;
    events.push_back(event);
    // One kick per step: the ball has left every other front.
    return;
  }
}

}  // namespace susano::sim
