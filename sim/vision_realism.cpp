// Realism presets (ER-Force framework config/simulator-realism, docs/physics.md section 7) and the
// table of settable fields.
#include "sim/vision_realism.h"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

#include "common/number_checks.h"

namespace susano::sim {

namespace {

// ER-Force realism preset "None" [s].
constexpr double kNoneVisionDelay = 0.035;
constexpr double kNoneProcessingTime = 0.005;

// ER-Force realism preset "Realistic".
constexpr double kRealisticBallNoise = 0.0014;         // [m]
constexpr double kRealisticRobotNoise = 0.0013;        // [m]
constexpr double kRealisticRobotAngleNoise = 0.01;     // [rad]
constexpr double kRealisticMissingBall = 0.05;         // per frame
constexpr double kRealisticMissingRobot = 0.02;        // per frame
constexpr double kRealisticDribblerDetections = 0.05;  // [1/s] per robot
constexpr double kRealisticVisionDelay = 0.035;        // [s]
constexpr double kRealisticProcessingTime = 0.010;     // [s]

// ER-Force realism preset "RC2021" (differences from Realistic).
constexpr double kRc2021BallNoise = 0.0010;         // [m]
constexpr double kRc2021MissingRobot = 0.0;         // per frame
constexpr double kRc2021DribblerDetections = 0.02;  // [1/s] per robot

// Accepted ranges. The upper bounds only keep values meaningful: noise of a metre or a half turn
// makes detections useless, a rate of 1000/s is a false ball in every frame at any vision rate up
// to 1 kHz, and a delay of 10 s keeps the frame queue small (real pipelines stay below 0.1 s).
constexpr double kMaxPositionNoise = 1.0;            // [m]
constexpr double kMaxAngleNoise = std::numbers::pi;  // [rad]
constexpr double kMaxFalseDetectionRate = 1000.0;    // [1/s]
constexpr double kMaxDelay = 10.0;                   // [s]

constexpr std::array<RealismField, 8> kFields{{
    {"ball_noise", &VisionRealism::ball_noise, "m", 0.0, kMaxPositionNoise,
     "standard deviation of each coordinate of a ball detection"},
    {"robot_noise", &VisionRealism::robot_noise, "m", 0.0, kMaxPositionNoise,
     "standard deviation of each coordinate of a robot detection"},
    {"robot_angle_noise", &VisionRealism::robot_angle_noise, "rad", 0.0, kMaxAngleNoise,
     "standard deviation of a robot's reported orientation"},
    {"missing_ball", &VisionRealism::missing_ball, "probability per frame", 0.0, 1.0,
     "probability that a camera frame does not report the ball"},
    {"missing_robot", &VisionRealism::missing_robot, "probability per frame", 0.0, 1.0,
     "probability that a camera frame does not report a robot"},
    {"dribbler_ball_detections", &VisionRealism::dribbler_ball_detections, "1/s", 0.0,
     kMaxFalseDetectionRate, "false ball detections at a dribbler, per robot and camera"},
    {"vision_delay", &VisionRealism::vision_delay, "s", 0.0, kMaxDelay,
     "time from capture to arrival at the receiver"},
    {"processing_time", &VisionRealism::processing_time, "s", 0.0, kMaxDelay,
     "time from capture to t_sent (at most vision_delay)"},
}};

constexpr std::array<std::string_view, 3> kPresetNames{"none", "realistic", "rc2021"};

const RealismField* find_field(std::string_view name) {
  for (const RealismField& field : kFields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

std::string known_field_names() {
  std::string names;
  for (const RealismField& field : kFields) {
    if (!names.empty()) names += ", ";
    names += field.name;
  }
  return names;
}

/// Nothing when `value` fits `field`, else the complaint.
std::optional<std::string> value_problem(const RealismField& field, double value) {
  if (std::isfinite(value) && value >= field.min && value <= field.max) return std::nullopt;
  return "realism field " + std::string(field.name) + " (" + std::string(field.description) +
         ") must be a finite number in [" + number_text(field.min) + ", " + number_text(field.max) +
         "] " + std::string(field.unit) + ", got " + number_text(value);
}

}  // namespace

namespace realism_presets {

VisionRealism none() {
  VisionRealism r;
  r.vision_delay = kNoneVisionDelay;
  r.processing_time = kNoneProcessingTime;
  return r;
}

VisionRealism realistic() {
  VisionRealism r;
  r.ball_noise = kRealisticBallNoise;
  r.robot_noise = kRealisticRobotNoise;
  r.robot_angle_noise = kRealisticRobotAngleNoise;
  r.missing_ball = kRealisticMissingBall;
  r.missing_robot = kRealisticMissingRobot;
  r.dribbler_ball_detections = kRealisticDribblerDetections;
  r.vision_delay = kRealisticVisionDelay;
  r.processing_time = kRealisticProcessingTime;
  return r;
}

VisionRealism rc2021() {
  VisionRealism r = realistic();
  r.ball_noise = kRc2021BallNoise;
  r.missing_robot = kRc2021MissingRobot;
  r.dribbler_ball_detections = kRc2021DribblerDetections;
  return r;
}

}  // namespace realism_presets

std::optional<VisionRealism> realism_preset(std::string_view name) {
  if (name == "none") return realism_presets::none();
  if (name == "realistic") return realism_presets::realistic();
  if (name == "rc2021") return realism_presets::rc2021();
  return std::nullopt;
}

std::span<const std::string_view> realism_preset_names() {
  return kPresetNames;
}

std::span<const RealismField> realism_fields() {
  return kFields;
}

std::optional<std::string> set_realism_field(VisionRealism& realism, std::string_view name,
                                             double value) {
  const RealismField* field = find_field(name);
  if (field == nullptr) {
    return "unknown realism field '" + std::string(name) + "' (known: " + known_field_names() + ")";
  }
  if (auto problem = value_problem(*field, value)) return problem;
  realism.*(field->member) = value;
  return std::nullopt;
}

std::optional<std::string> apply_realism_override(VisionRealism& realism,
                                                  std::string_view assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    return "realism override '" + std::string(assignment) + "' must have the form name=value";
  }
  const std::string_view name = assignment.substr(0, equals);
  const std::string_view text = assignment.substr(equals + 1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) {
    return "realism override '" + std::string(assignment) + "': '" + std::string(text) +
           "' is not a number";
  }
  return set_realism_field(realism, name, value);
}

std::optional<std::string> realism_problem(const VisionRealism& realism) {
  for (const RealismField& field : kFields) {
    if (auto problem = value_problem(field, realism.*(field.member))) return problem;
  }
  if (realism.processing_time > realism.vision_delay) {
    return "realism field processing_time (" + number_text(realism.processing_time) +
           " s) must not exceed vision_delay (" + number_text(realism.vision_delay) +
           " s): a frame is sent before it arrives";
  }
  return std::nullopt;
}

}  // namespace susano::sim
