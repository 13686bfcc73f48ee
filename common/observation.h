// What a controller sees each tick: exactly what a team receives from SSL-Vision and the game
// controller, plus which team it is.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/ids.h"
#include "messages_robocup_ssl_detection.pb.h"
#include "messages_robocup_ssl_geometry.pb.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano {

/// What one robot reports back over the radio when a command reaches it (the simulation
/// protocol's RobotFeedback). Some reports are lost on the way (realism robot_response_loss).
struct RobotFeedback {
  std::uint32_t id = 0;                // the robot's id in the own team
  bool dribbler_ball_contact = false;  // the ball touches the dribbler (the light barrier)
};

struct Observation {
  double time = 0.0;  // [s] simulated time of this tick
  TeamColor own_color = TeamColor::kBlue;
  /// True when this team's goal is at positive x (from the referee's blue_team_on_positive_half).
  bool own_goal_on_positive_x = false;
  /// Detection frames that arrived since the last tick (one per camera and vision frame).
  std::vector<SSL_DetectionFrame> detections;
  /// The latest geometry packet, once one has been received.
  std::optional<SSL_GeometryData> geometry;
  /// True on the ticks at which a new geometry packet arrived, so that a controller need not
  /// re-read an unchanged one.
  bool geometry_is_new = false;
  /// The latest referee message, once one has been received.
  std::optional<Referee> referee;
  /// Reports of the own team's robots that arrived since the last tick, in arrival order.
  std::vector<RobotFeedback> feedback;
};

}  // namespace susano
