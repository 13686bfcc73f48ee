#include "tracker_harness.h"

#include <stdexcept>

#include "sim/camera.h"
#include "sim_teleports.h"

namespace susano::ai::test {

namespace {
sim::SimConfig config_for(Division division) {
  return sim::SimConfig::for_division(division);
}
}  // namespace

TrackerHarness::TrackerHarness(Division division, const sim::VisionRealism& realism,
                               std::uint64_t seed, TrackerParams params,
                               std::optional<BallModelParams> published_ball_model)
    : simulator_(config_for(division)),
      vision_(sim::default_cameras(simulator_.config().geometry, division), realism,
              simulator_.config().geometry,
              published_ball_model.value_or(simulator_.config().ball_model), seed,
              sim::VisionOptions{simulator_.config().robot_specs}),
      tracker_(params) {
  observation_.own_color = TeamColor::kBlue;
  observation_.own_goal_on_positive_x = false;
}

void TrackerHarness::place_robot(RobotId id, const Vec2& position, double orientation) {
  if (auto error = simulator_.teleport_robot(ai::testing::robot_at(id, position, orientation)))
    throw std::logic_error(error->message);
}

void TrackerHarness::place_ball(const Vec2& position) {
  if (auto error = simulator_.teleport_ball(ai::testing::ball_at(position)))
    throw std::logic_error(error->message);
}

void TrackerHarness::kick_ball(const Vec2& velocity, double vz) {
  sim::BallTeleport t;
  t.vx = velocity.x();
  t.vy = velocity.y();
  t.vz = vz;
  if (auto error = simulator_.teleport_ball(t)) throw std::logic_error(error->message);
}

void TrackerHarness::roll_ball(const Vec2& position, const Vec2& velocity) {
  if (auto error = simulator_.teleport_ball(ai::testing::ball_at(position, velocity, true)))
    throw std::logic_error(error->message);
}

void TrackerHarness::drive(RobotId id, const Vec2& velocity, double angular) {
  RobotCommand command;
  command.id = id.id;
  command.move = GlobalVelocity{velocity.x(), velocity.y(), angular};
  if (auto error = simulator_.command(id.team, command)) throw std::logic_error(error->message);
  if (id.team == TeamColor::kBlue) blue_commands_.robots.push_back(command);
}

const WorldState& TrackerHarness::tick() {
  // Sent now, executed during the coming steps: what a controller tells its tracker.
  tracker_.set_commands(blue_commands_, simulator_.time());
  blue_commands_.clear();
  return tracker_.update(advance());
}

const Observation& TrackerHarness::advance() {
  for (int i = 0; i < kStepsPerTick; ++i) {
    simulator_.step();
    simulator_.clear_events();
  }
  const double t = simulator_.time();
  vision_.capture(t, simulator_.ball(), simulator_.robots());
  delivered_.clear();
  vision_.deliver(t, delivered_);

  observation_.time = t;
  observation_.geometry_is_new = false;
  // Every blue robot reports whether the ball is on its dribbler, as over a lossless radio.
  observation_.feedback.clear();
  for (const sim::RobotState& r : simulator_.robots()) {
    if (r.id.team == TeamColor::kBlue) {
      observation_.feedback.push_back(RobotFeedback{r.id.id, r.dribbler_ball_contact});
    }
  }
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
  return observation_;
}

void TrackerHarness::run(double duration) {
  const double end = time() + duration;
  while (time() < end - 1e-9) tick();
}

}  // namespace susano::ai::test
