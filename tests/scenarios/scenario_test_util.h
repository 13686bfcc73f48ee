// Observations written by hand for tests of the scripted controllers and ObservedWorld: detection
// frames in millimetres as SSL-Vision sends them, and referee messages.
#pragma once

#include <cstdint>
#include <optional>

#include "common/geometry.h"
#include "common/ids.h"
#include "common/observation.h"
#include "common/robot_command.h"

namespace susano::scenarios::testing {

inline constexpr double kMillimetresPerMetre = 1000.0;

/// An empty detection frame of camera `camera` captured at `t` [s].
inline SSL_DetectionFrame& add_frame(Observation& o, std::uint32_t camera, double t) {
  SSL_DetectionFrame& f = o.detections.emplace_back();
  f.set_frame_number(0);
  f.set_t_capture(t);
  f.set_t_sent(t);
  f.set_camera_id(camera);
  return f;
}

/// A ball detection at `p` [m].
inline void add_ball(SSL_DetectionFrame& f, const Vec2& p) {
  SSL_DetectionBall* b = f.add_balls();
  b->set_confidence(1.0f);
  b->set_x(static_cast<float>(p.x() * kMillimetresPerMetre));
  b->set_y(static_cast<float>(p.y() * kMillimetresPerMetre));
  b->set_pixel_x(0.0f);
  b->set_pixel_y(0.0f);
}

/// A robot detection of `team` with pattern id `id` at `p` [m] facing `orientation` [rad].
inline void add_robot(SSL_DetectionFrame& f, TeamColor team, std::uint32_t id, const Vec2& p,
                      double orientation) {
  SSL_DetectionRobot* r = team == TeamColor::kBlue ? f.add_robots_blue() : f.add_robots_yellow();
  r->set_confidence(1.0f);
  r->set_robot_id(id);
  r->set_x(static_cast<float>(p.x() * kMillimetresPerMetre));
  r->set_y(static_cast<float>(p.y() * kMillimetresPerMetre));
  r->set_orientation(static_cast<float>(orientation));
  r->set_pixel_x(0.0f);
  r->set_pixel_y(0.0f);
}

/// A referee message with `command` as the `counter`th command; keepers are id 0, blue defends
/// -x unless `blue_on_positive_half`.
inline Referee referee(Referee_Command command, std::uint32_t counter,
                       bool blue_on_positive_half = false,
                       std::optional<Vec2> designated = std::nullopt) {
  Referee r;
  r.set_command(command);
  r.set_command_counter(counter);
  r.set_blue_team_on_positive_half(blue_on_positive_half);
  r.mutable_blue()->set_goalkeeper(0);
  r.mutable_yellow()->set_goalkeeper(0);
  if (designated) {
    r.mutable_designated_position()->set_x(
        static_cast<float>(designated->x() * kMillimetresPerMetre));
    r.mutable_designated_position()->set_y(
        static_cast<float>(designated->y() * kMillimetresPerMetre));
  }
  return r;
}

/// The global velocity of a command (zero for another kind of move).
inline GlobalVelocity global_velocity(const RobotCommand& c) {
  if (const auto* v = std::get_if<GlobalVelocity>(&c.move)) return *v;
  return {};
}

/// The command for robot `id` in `command`, or nullptr.
inline const RobotCommand* command_for(const TeamCommand& command, std::uint32_t id) {
  for (const RobotCommand& c : command.robots) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

}  // namespace susano::scenarios::testing
