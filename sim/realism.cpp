// Realism presets (ER-Force framework config/simulator-realism, robot figures in
// docs/realism.md) and the table of settable fields.
#include "sim/realism.h"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <type_traits>

namespace susano::sim {

namespace {

// ER-Force realism preset "None": the delays [s]. Susano's `none` keeps its own ideal choices
// where ER-Force's None is not ideal: the ball is never hidden and the camera overlap stays at
// Susano's 0.15 m past each border (0.3 m strips), so that `none` is exactly what it always was.
constexpr double kNoneVisionDelay = 0.035;
constexpr double kNoneProcessingTime = 0.005;

// ER-Force realism preset "Realistic".
constexpr double kRealisticBallNoise = 0.0014;          // [m]
constexpr double kRealisticRobotNoise = 0.0013;         // [m]
constexpr double kRealisticRobotAngleNoise = 0.01;      // [rad]
constexpr double kRealisticBallAreaNoise = 6.5;         // [pixel]
constexpr double kRealisticVisibilityThreshold = 0.4;   // [0-1]
constexpr double kRealisticCameraOverlap = 1.0;         // [m]
constexpr double kRealisticDribblerDetections = 0.05;   // [1/s] per robot
constexpr double kRealisticCameraPositionError = 0.25;  // [m]
constexpr double kRealisticMissingBall = 0.05;          // per frame
constexpr double kRealisticVisionDelay = 0.035;         // [s]
constexpr double kRealisticProcessingTime = 0.010;      // [s]
constexpr double kRealisticObjectOffset = 0.02;         // [m]
constexpr double kRealisticMissingRobot = 0.02;         // per frame
constexpr double kRealisticCommandDelay = 0.003;        // [s]
constexpr double kRealisticCommandLoss = 0.03;          // per command
constexpr double kRealisticResponseLoss = 0.10;         // per report

// ER-Force realism preset "RC2021" (differences from Realistic).
constexpr double kRc2021BallNoise = 0.0010;         // [m]
constexpr double kRc2021DribblerDetections = 0.02;  // [1/s] per robot
constexpr double kRc2021CameraPositionError = 0.0;  // [m]
constexpr double kRc2021ObjectOffset = 0.0;         // [m]
constexpr double kRc2021MissingRobot = 0.0;         // per frame
constexpr double kRc2021CommandDelay = 0.0;         // [s]

// Realistic robots (docs/realism.md, "Robots"). Kick speed: the spread of full-power kicks
// within one team in the 2022 RoboCup logs, SD about 0.45 m/s at 4-6 m/s, split into a relative
// and an absolute part.
constexpr double kRealisticKickSpeedNoise = 0.1;           // [m/s]
constexpr double kRealisticKickSpeedNoiseRelative = 0.08;  // [fraction]
constexpr double kRealisticKickDirectionNoise = 0.035;     // [rad] about 2 degrees
constexpr double kRealisticChipAngleNoise = 0.035;         // [rad] about 2 degrees
constexpr double kRealisticDribblerPullNoise = 0.25;       // [fraction]

// Accepted ranges. The upper bounds only keep values meaningful: noise of a metre or a half turn
// makes detections useless, a rate of 1000/s is a false ball in every frame at any vision rate up
// to 1 kHz, a delay of 10 s keeps the queues small (real pipelines stay below 0.1 s), 20 m of
// overlap covers any field.
constexpr double kMaxPositionNoise = 1.0;                      // [m]
constexpr double kMaxAngleNoise = std::numbers::pi;            // [rad]
constexpr double kMaxAreaNoise = 1000.0;                       // [pixel]
constexpr double kMaxCameraOverlap = 20.0;                     // [m]
constexpr double kMaxFalseDetectionRate = 1000.0;              // [1/s]
constexpr double kMaxCalibrationError = 10.0;                  // [m]
constexpr double kMaxDelay = 10.0;                             // [s]
constexpr double kMaxKickSpeedNoise = 10.0;                    // [m/s]
constexpr double kMaxChipAngleNoise = std::numbers::pi / 2.0;  // [rad]

constexpr std::string_view kProbabilityPerFrame = "probability per frame";

template <auto kPart, auto kMember>
double get_value(const Realism& r) {
  return static_cast<double>((r.*kPart).*kMember);
}

template <auto kPart, auto kMember>
void set_value(Realism& r, double value) {
  using Member = std::remove_cvref_t<decltype((r.*kPart).*kMember)>;
  if constexpr (std::is_same_v<Member, bool>) {
    (r.*kPart).*kMember = value != 0.0;
  } else {
    (r.*kPart).*kMember = value;
  }
}

template <auto kPart>
constexpr RealismPart part_of() {
  if constexpr (std::is_same_v<decltype(kPart), VisionRealism Realism::*>) {
    return RealismPart::kVision;
  } else if constexpr (std::is_same_v<decltype(kPart), RadioRealism Realism::*>) {
    return RealismPart::kRadio;
  } else {
    return RealismPart::kRobot;
  }
}

template <auto kPart, auto kMember>
constexpr RealismField number(std::string_view name, std::string_view alias, bool erforce,
                              std::string_view unit, double min, double max,
                              std::string_view description) {
  return {name,
          alias,
          part_of<kPart>(),
          false,
          erforce,
          unit,
          min,
          max,
          description,
          &get_value<kPart, kMember>,
          &set_value<kPart, kMember>};
}

template <auto kPart, auto kMember>
constexpr RealismField flag(std::string_view name, bool erforce, std::string_view description) {
  return {name,
          "",
          part_of<kPart>(),
          true,
          erforce,
          "",
          0.0,
          1.0,
          description,
          &get_value<kPart, kMember>,
          &set_value<kPart, kMember>};
}

constexpr auto kVision = &Realism::vision;
constexpr auto kRadio = &Realism::radio;
constexpr auto kRobot = &Realism::robot;

constexpr std::array kFields{
    // RealismConfigErForce, in protocol order.
    number<kVision, &VisionRealism::ball_noise>(
        "stddev_ball_p", "ball_noise", true, "m", 0.0, kMaxPositionNoise,
        "standard deviation of each coordinate of a ball detection"),
    number<kVision, &VisionRealism::robot_noise>(
        "stddev_robot_p", "robot_noise", true, "m", 0.0, kMaxPositionNoise,
        "standard deviation of each coordinate of a robot detection"),
    number<kVision, &VisionRealism::robot_angle_noise>(
        "stddev_robot_phi", "robot_angle_noise", true, "rad", 0.0, kMaxAngleNoise,
        "standard deviation of a robot's reported orientation"),
    number<kVision, &VisionRealism::ball_area_noise>(
        "stddev_ball_area", "", true, "pixel", 0.0, kMaxAreaNoise,
        "standard deviation of a ball detection's area"),
    flag<kVision, &VisionRealism::invisible_ball>(
        "enable_invisible_ball", true,
        "a ball hidden behind robots, seen from the camera, is not "
        "reported"),
    number<kVision, &VisionRealism::ball_visibility_threshold>(
        "ball_visibility_threshold", "", true, "fraction of the ball", 0.0, 1.0,
        "smallest visible part of the ball that a camera still reports"),
    number<kVision, &VisionRealism::camera_overlap>(
        "camera_overlap", "", true, "m", 0.0, kMaxCameraOverlap,
        "how far past the border between two cameras' shares each still reports objects"),
    number<kVision, &VisionRealism::dribbler_ball_detections>(
        "dribbler_ball_detections", "", true, "1/s", 0.0, kMaxFalseDetectionRate,
        "false ball detections at a dribbler, per robot and camera"),
    number<kVision, &VisionRealism::camera_position_error>(
        "camera_position_error", "", true, "m", 0.0, kMaxCalibrationError,
        "error of each camera's reported position, in a random direction per camera"),
    number<kRadio, &RadioRealism::command_loss>(
        "robot_command_loss", "", true, "probability per command", 0.0, 1.0,
        "probability that a robot command never reaches the robot"),
    number<kRadio, &RadioRealism::response_loss>(
        "robot_response_loss", "", true, "probability per report", 0.0, 1.0,
        "probability that a robot's report never reaches its team"),
    number<kVision, &VisionRealism::missing_ball>(
        "missing_ball_detections", "missing_ball", true, kProbabilityPerFrame, 0.0, 1.0,
        "probability that a camera frame does not report the ball"),
    number<kVision, &VisionRealism::vision_delay>("vision_delay", "", true, "s", 0.0, kMaxDelay,
                                                  "time from capture to arrival at the receiver"),
    number<kVision, &VisionRealism::processing_time>(
        "vision_processing_time", "processing_time", true, "s", 0.0, kMaxDelay,
        "time from capture to t_sent (at most vision_delay)"),
    flag<kRobot, &RobotRealism::simulate_dribbling>(
        "simulate_dribbling", true,
        "the dribbler holds the ball with a bounded force (off: "
        "perfectly)"),
    number<kVision, &VisionRealism::object_position_offset>(
        "object_position_offset", "", true, "m", 0.0, kMaxPositionNoise,
        "shift of every reported object away from the field's centre towards its camera"),
    number<kVision, &VisionRealism::missing_robot>(
        "missing_robot_detections", "missing_robot", true, kProbabilityPerFrame, 0.0, 1.0,
        "probability that a camera frame does not report a robot"),
    number<kRadio, &RadioRealism::command_delay>(
        "command_delay", "", true, "s", 0.0, kMaxDelay,
        "time from sending a robot command to the robot acting on it"),
    // Susano's robot fields.
    number<kRobot, &RobotRealism::kick_speed_noise>(
        "kick_speed_noise", "", false, "m/s", 0.0, kMaxKickSpeedNoise,
        "absolute part of the standard deviation of a kick's speed"),
    number<kRobot, &RobotRealism::kick_speed_noise_relative>(
        "kick_speed_noise_relative", "", false, "fraction of the kick speed", 0.0, 1.0,
        "relative part of the standard deviation of a kick's speed"),
    number<kRobot, &RobotRealism::kick_direction_noise>(
        "kick_direction_noise", "", false, "rad", 0.0, kMaxAngleNoise,
        "standard deviation of a kick's direction about the robot's heading"),
    number<kRobot, &RobotRealism::chip_angle_noise>(
        "chip_angle_noise", "", false, "rad", 0.0, kMaxChipAngleNoise,
        "standard deviation of a chip kick's angle above the ground"),
    flag<kRobot, &RobotRealism::dribbler_envelope>(
        "dribbler_envelope", false,
        "the dribbler holds the ball within the robot specs' pull "
        "limit and friction cone, and fast balls bounce off it"),
    number<kRobot, &RobotRealism::dribbler_pull_noise>(
        "dribbler_pull_noise", "", false, "fraction of the pull limit", 0.0, 1.0,
        "standard deviation of the dribbler's pull limit, drawn at each capture"),
    flag<kRobot, &RobotRealism::drive_response>(
        "drive_response", false,
        "the wheels follow the onboard controller with the robot "
        "specs' time constant"),
    flag<kRobot, &RobotRealism::jerk_limit>(
        "jerk_limit", false,
        "the onboard controller limits jerk to the robot specs' jerk "
        "limits"),
};

constexpr std::array<std::string_view, 3> kPresetNames{"none", "realistic", "rc2021"};

std::string known_field_names() {
  std::string names;
  for (const RealismField& field : kFields) {
    if (!names.empty()) names += ", ";
    names += field.name;
  }
  return names;
}

/// Nothing when `value` fits `field`, else the complaint, naming the field as `given` (its name
/// or alias) and by its protocol name.
std::optional<std::string> value_problem(const RealismField& field, double value,
                                         std::string_view given) {
  std::ostringstream message;
  message << "realism field " << given;
  if (given != field.name) message << " (" << field.name << ")";
  message << ": " << field.description;
  if (field.flag) {
    if (value == 0.0 || value == 1.0) return std::nullopt;
    message << "; a flag: 0, 1, false or true, got " << value;
    return message.str();
  }
  if (std::isfinite(value) && value >= field.min && value <= field.max) return std::nullopt;
  message << "; must be a finite number in [" << field.min << ", " << field.max << "] "
          << field.unit << ", got " << value;
  return message.str();
}

/// The first field of `part` whose value in `realism` is out of range.
std::optional<std::string> part_problem(const Realism& realism, RealismPart part) {
  for (const RealismField& field : kFields) {
    if (field.part != part) continue;
    if (auto problem = value_problem(field, field.get(realism), field.name)) return problem;
  }
  return std::nullopt;
}

VisionRealism ideal_vision() {
  VisionRealism v;
  v.vision_delay = kNoneVisionDelay;
  v.processing_time = kNoneProcessingTime;
  return v;
}

RobotRealism realistic_robots() {
  RobotRealism r;
  r.kick_speed_noise = kRealisticKickSpeedNoise;
  r.kick_speed_noise_relative = kRealisticKickSpeedNoiseRelative;
  r.kick_direction_noise = kRealisticKickDirectionNoise;
  r.chip_angle_noise = kRealisticChipAngleNoise;
  r.simulate_dribbling = true;
  r.dribbler_envelope = true;
  r.dribbler_pull_noise = kRealisticDribblerPullNoise;
  r.drive_response = true;
  return r;
}

}  // namespace

namespace realism_presets {

Realism none() {
  Realism r;
  r.vision = ideal_vision();
  return r;
}

Realism realistic() {
  Realism r;
  VisionRealism& v = r.vision;
  v.ball_noise = kRealisticBallNoise;
  v.robot_noise = kRealisticRobotNoise;
  v.robot_angle_noise = kRealisticRobotAngleNoise;
  v.ball_area_noise = kRealisticBallAreaNoise;
  v.invisible_ball = true;
  v.ball_visibility_threshold = kRealisticVisibilityThreshold;
  v.camera_overlap = kRealisticCameraOverlap;
  v.dribbler_ball_detections = kRealisticDribblerDetections;
  v.camera_position_error = kRealisticCameraPositionError;
  v.missing_ball = kRealisticMissingBall;
  v.vision_delay = kRealisticVisionDelay;
  v.processing_time = kRealisticProcessingTime;
  v.object_position_offset = kRealisticObjectOffset;
  v.missing_robot = kRealisticMissingRobot;
  r.radio.command_delay = kRealisticCommandDelay;
  r.radio.command_loss = kRealisticCommandLoss;
  r.radio.response_loss = kRealisticResponseLoss;
  r.robot = realistic_robots();
  return r;
}

Realism rc2021() {
  Realism r = realistic();
  r.vision.ball_noise = kRc2021BallNoise;
  r.vision.dribbler_ball_detections = kRc2021DribblerDetections;
  r.vision.camera_position_error = kRc2021CameraPositionError;
  r.vision.object_position_offset = kRc2021ObjectOffset;
  r.vision.missing_robot = kRc2021MissingRobot;
  r.radio.command_delay = kRc2021CommandDelay;
  r.robot.simulate_dribbling = false;
  return r;
}

}  // namespace realism_presets

std::optional<Realism> realism_preset(std::string_view name) {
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

const RealismField* find_realism_field(std::string_view name) {
  for (const RealismField& field : kFields) {
    if (field.name == name || (!field.alias.empty() && field.alias == name)) return &field;
  }
  return nullptr;
}

std::optional<std::string> set_realism_field(Realism& realism, std::string_view name,
                                             double value) {
  const RealismField* field = find_realism_field(name);
  if (field == nullptr) {
    return "unknown realism field '" + std::string(name) + "' (known: " + known_field_names() + ")";
  }
  if (auto problem = value_problem(*field, value, name)) return problem;
  field->set(realism, value);
  return std::nullopt;
}

std::optional<std::string> apply_realism_override(Realism& realism, std::string_view assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    return "realism override '" + std::string(assignment) + "' must have the form name=value";
  }
  const std::string_view name = assignment.substr(0, equals);
  const std::string_view text = assignment.substr(equals + 1);
  const RealismField* field = find_realism_field(name);
  if (field != nullptr && field->flag && (text == "true" || text == "false")) {
    return set_realism_field(realism, name, text == "true" ? 1.0 : 0.0);
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) {
    return "realism override '" + std::string(assignment) + "': '" + std::string(text) +
           "' is not a number" + (field != nullptr && field->flag ? " nor true or false" : "");
  }
  return set_realism_field(realism, name, value);
}

std::optional<std::string> realism_problem(const VisionRealism& vision) {
  Realism realism;
  realism.vision = vision;
  if (auto problem = part_problem(realism, RealismPart::kVision)) return problem;
  if (vision.processing_time > vision.vision_delay) {
    std::ostringstream message;
    message << "realism field vision_processing_time (" << vision.processing_time
            << " s) must not exceed vision_delay (" << vision.vision_delay
            << " s): a frame is sent before it arrives";
    return message.str();
  }
  return std::nullopt;
}

std::optional<std::string> realism_problem(const RadioRealism& radio) {
  Realism realism;
  realism.radio = radio;
  return part_problem(realism, RealismPart::kRadio);
}

std::optional<std::string> realism_problem(const RobotRealism& robot) {
  Realism realism;
  realism.robot = robot;
  return part_problem(realism, RealismPart::kRobot);
}

std::optional<std::string> realism_problem(const Realism& realism) {
  if (auto problem = realism_problem(realism.vision)) return problem;
  if (auto problem = realism_problem(realism.radio)) return problem;
  return realism_problem(realism.robot);
}

}  // namespace susano::sim
