#include "sim/sim_config.h"

#include <cmath>
#include <string>

#include "common/geometry.h"
#include "common/number_checks.h"

namespace susano::sim {

SimConfig SimConfig::for_division(Division division) {
  SimConfig config;
  config.geometry = FieldGeometry::for_division(division);
  return config;
}

namespace {

std::optional<std::string> fraction(const char* name, double value) {
  if (std::isfinite(value) && value >= 0.0 && value <= 1.0) return std::nullopt;
  return std::string(name) + " must be between 0 and 1, got " + number_text(value);
}

std::optional<std::string> check_specs(const RobotSpecs& s) {
  for (const auto& [name, value] :
       {std::pair{"robot radius", s.radius},
        {"robot height", s.height},
        {"robot mass", s.mass},
        {"center_to_dribbler", s.center_to_dribbler},
        {"acc_speedup_absolute_max", s.limits.acc_speedup_absolute_max},
        {"acc_speedup_angular_max", s.limits.acc_speedup_angular_max},
        {"acc_brake_absolute_max", s.limits.acc_brake_absolute_max},
        {"acc_brake_angular_max", s.limits.acc_brake_angular_max},
        {"vel_absolute_max", s.limits.vel_absolute_max},
        {"vel_angular_max", s.limits.vel_angular_max},
        {"jerk_absolute_max", s.limits.jerk_absolute_max},
        {"jerk_angular_max", s.limits.jerk_angular_max},
        {"dribbler max_pull_acceleration", s.dribbler.max_pull_acceleration}}) {
    if (auto p = positive_problem(name, value)) return p;
  }
  if (!(s.dribbler.max_retaining_angle > 0.0 && s.dribbler.max_retaining_angle < kPi / 2.0)) {
    return "dribbler max_retaining_angle must be between 0 and pi/2 rad, got " +
           number_text(s.dribbler.max_retaining_angle);
  }
  if (auto p = non_negative_problem("dribbler bounce_speed", s.dribbler.bounce_speed)) return p;
  if (auto p = fraction("dribbler roller_restitution", s.dribbler.roller_restitution)) return p;
  if (auto p = non_negative_problem("drive_time_constant", s.drive_time_constant)) return p;
  if (auto p = non_negative_problem("max_linear_kick_speed", s.max_linear_kick_speed)) return p;
  if (auto p = non_negative_problem("max_chip_kick_speed", s.max_chip_kick_speed)) return p;
  if (s.center_to_dribbler >= s.radius) {
    return std::string("center_to_dribbler must be smaller than the robot radius");
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> SimConfig::validate() const {
  if (auto p = positive_problem("dt", dt)) return p;
  if (velocity_iterations < 1 || position_iterations < 1) {
    return std::string("solver iterations must be at least 1");
  }
  if (auto p = positive_problem("ball_mass", ball_mass)) return p;
  if (auto p = positive_problem("ball_radius", ball_radius)) return p;
  if (auto p = ball_model_params_problem(ball_model)) return "ball model: " + *p;
  for (const RobotSpecs& specs : robot_specs) {
    if (auto p = check_specs(specs)) return p;
  }
  for (const auto& [name, value] :
       {std::pair{"ball_robot_restitution", contacts.ball_robot_restitution},
        {"ball_front_restitution", contacts.ball_front_restitution},
        {"ball_front_restitution_dribbling", contacts.ball_front_restitution_dribbling},
        {"ball_wall_restitution", contacts.ball_wall_restitution},
        {"ball_goal_restitution", contacts.ball_goal_restitution},
        {"ball_goal_back_restitution", contacts.ball_goal_back_restitution},
        {"robot_robot_restitution", contacts.robot_robot_restitution},
        {"robot_wall_restitution", contacts.robot_wall_restitution}}) {
    if (auto p = fraction(name, value)) return p;
  }
  if (auto p = non_negative_problem("dribbler grip_force", dribbler.grip_force)) return p;
  if (auto p = positive_problem("dribbler centring_time", dribbler.centring_time)) return p;
  if (auto p = positive_problem("command_timeout", drive.command_timeout)) return p;
  if (auto p = positive_problem("wheel_distance", drive.wheel_distance)) return p;
  if (auto p = non_negative_problem("kicker recharge_time", kicker.recharge_time)) return p;
  if (const auto problem = field_geometry_problem(geometry))
    return "geometry." + to_string(*problem);
  return std::nullopt;
}

}  // namespace susano::sim
