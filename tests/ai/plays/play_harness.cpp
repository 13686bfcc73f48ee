#include "play_harness.h"

#include <stdexcept>

#include "ai/navigation/motion_command.h"
#include "sim/camera.h"
#include "sim_teleports.h"

namespace susano::ai::test {

PlayHarness::PlayHarness(Division division, const sim::Realism& realism, std::uint64_t seed)
    : simulator_(sim::SimConfig::for_division(division), realism.robot, seed),
      vision_(sim::default_cameras(simulator_.config().geometry, division), realism.vision,
              simulator_.config().geometry, simulator_.config().ball_model, seed,
              sim::VisionOptions{simulator_.config().robot_specs}),
      radio_(realism.radio, seed),
      navigator_(simulator_.config().specs(TeamColor::kBlue)) {
  observation_.own_color = TeamColor::kBlue;
  observation_.own_goal_on_positive_x = false;
  events_.reserve(64);
  commands_.robots.reserve(16);
}

void PlayHarness::place_robot(std::uint32_t id, const Vec2& position, double orientation,
                              TeamColor team) {
  if (auto error =
          simulator_.teleport_robot(ai::testing::robot_at({team, id}, position, orientation)))
    throw std::logic_error(error->message);
}

void PlayHarness::place_ball(const Vec2& position) {
  if (auto error = simulator_.teleport_ball(ai::testing::ball_at(position)))
    throw std::logic_error(error->message);
}

void PlayHarness::roll_ball(const Vec2& position, const Vec2& velocity) {
  if (auto error = simulator_.teleport_ball(ai::testing::ball_at(position, velocity, true)))
    throw std::logic_error(error->message);
}

void PlayHarness::settle(double duration) {
  const double end = time() + duration;
  while (time() < end - 1e-9) tick([](PlayHarness&) {});
}

void PlayHarness::advance() {
  events_.clear();
  for (int i = 0; i < kStepsPerTick; ++i) {
    radio_.deliver(simulator_.time(), simulator_, errors_);
    simulator_.step();
    const auto e = simulator_.events();
    events_.insert(events_.end(), e.begin(), e.end());
    simulator_.clear_events();
  }
  const double t = simulator_.time();
  vision_.capture(t, simulator_.ball(), simulator_.robots());
  delivered_.clear();
  vision_.deliver(t, delivered_);
  observation_.time = t;
  observation_.geometry_is_new = false;
  std::size_t frames = 0;
  for (const SSL_WrapperPacket& packet : delivered_.packets()) frames += packet.has_detection();
  observation_.detections.resize(frames);
  std::size_t next = 0;
  for (const SSL_WrapperPacket& packet : delivered_.packets()) {
    if (packet.has_detection()) observation_.detections[next++].CopyFrom(packet.detection());
    if (packet.has_geometry()) {
      if (!observation_.geometry) observation_.geometry.emplace();
      observation_.geometry->CopyFrom(packet.geometry());
      observation_.geometry_is_new = true;
    }
  }
  const std::span<const RobotFeedback> reports = radio_.feedback(TeamColor::kBlue);
  observation_.feedback.assign(reports.begin(), reports.end());
  radio_.clear_feedback();
  world_ = &tracker_.update(observation_);
  predictor_.update(*world_);
  trajectory_.emplace(predictor_.trajectory());
}

void PlayHarness::finish_tick() {
  tracker_.set_commands(commands_, simulator_.time());
  radio_.send(TeamColor::kBlue, commands_.robots, simulator_.time(), simulator_, errors_);
  radio_.clear_events();
  if (!errors_.empty()) throw std::logic_error(errors_.front());
}

std::optional<PlayContext> PlayHarness::context(std::uint32_t id) const {
  for (const TrackedRobot& robot : world_->ours) {
    if (robot.id == id) {
      return PlayContext{*world_, robot, *trajectory_, specs(), MotionConstraints{}};
    }
  }
  return std::nullopt;
}

void PlayHarness::execute(std::uint32_t id, const PlayCommand& command) {
  const MotionCommand motion =
      command.motion == PlayMotion::kStop ? navigator_.stop(id) : navigator_.move(id, command.move);
  // The tracker's frame is the field frame for blue on the negative half.
  RobotCommand robot;
  robot.id = id;
  robot.move = GlobalVelocity{motion.velocity.x(), motion.velocity.y(), motion.angular};
  robot.kick_speed = command.kick_speed;
  robot.kick_angle = command.kick_angle;
  robot.dribbler_speed = command.dribbler_speed;
  commands_.robots.push_back(robot);
}

std::optional<sim::RobotState> PlayHarness::truth(std::uint32_t id, TeamColor team) const {
  return simulator_.robot(RobotId{team, id});
}

}  // namespace susano::ai::test
