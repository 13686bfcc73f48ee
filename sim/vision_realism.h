// How far simulated vision departs from the truth: position and angle noise, missed and false
// detections, delay (docs/physics.md section 7). Presets are named after their sources; every field
// can be listed and set by name (command line, scenario files).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace susano::sim {

/// Realism of the vision. The defaults are the `none` preset: exact detections, no misses, and
/// the delays of ER-Force's "None" preset (a real pipeline is never instantaneous).
struct VisionRealism {
  double ball_noise = 0.0;         // [m] stddev of each coordinate of a ball detection
  double robot_noise = 0.0;        // [m] stddev of each coordinate of a robot detection
  double robot_angle_noise = 0.0;  // [rad] stddev of a robot's reported orientation
  double missing_ball = 0.0;   // [0-1] probability per camera frame that the ball is not reported
  double missing_robot = 0.0;  // [0-1] probability per camera frame that a robot is not reported
  /// [1/s] rate of false ball detections at a dribbler corner, per robot and camera that sees it
  /// (red light barriers look orange to SSL-Vision).
  double dribbler_ball_detections = 0.0;
  double vision_delay = 0.035;     // [s] from capture (t_capture) to arrival at the receiver
  double processing_time = 0.005;  // [s] from capture to t_sent; at most vision_delay
};

namespace realism_presets {
/// Exact detections; delay 35 ms, processing 5 ms (ER-Force realism preset "None"). The default.
VisionRealism none();
/// ER-Force realism preset "Realistic": noise 1.4 mm (ball), 1.3 mm and 0.01 rad (robots), 5% and
/// 2% missed ball and robot detections, 0.05 false balls per s per robot, delay 35 ms, processing
/// 10 ms.
VisionRealism realistic();
/// ER-Force realism preset "RC2021": as Realistic with 1.0 mm ball noise, no missed robots and
/// 0.02 false balls per s per robot.
VisionRealism rc2021();
}  // namespace realism_presets

/// The preset with this name ("none", "realistic", "rc2021"), or nullopt.
std::optional<VisionRealism> realism_preset(std::string_view name);
/// The names realism_preset accepts, in a fixed order.
std::span<const std::string_view> realism_preset_names();

/// One settable field of VisionRealism: its name, unit, accepted range and meaning.
struct RealismField {
  std::string_view name;          // as accepted by set_realism_field, e.g. "ball_noise"
  double VisionRealism::*member;  // the field it sets
  std::string_view unit;          // "m", "rad", "probability per frame", "1/s", "s"
  double min;                     // smallest accepted value (inclusive)
  double max;                     // largest accepted value (inclusive)
  std::string_view description;   // one line for --help and error messages
};

/// Every field of VisionRealism, in declaration order.
std::span<const RealismField> realism_fields();

/// Sets the field `name` to `value` [its unit]. Nothing on success; otherwise an error naming the
/// field and what was expected (an unknown name lists the known ones; a value must be finite and
/// within the field's range). `realism` is unchanged on error. Relations between fields
/// (processing_time <= vision_delay) are checked by realism_problem.
std::optional<std::string> set_realism_field(VisionRealism& realism, std::string_view name,
                                             double value);
/// Applies one "name=value" override (for example "ball_noise=0.002"), as set_realism_field;
/// also reports a missing '=' or a value that is not a number.
std::optional<std::string> apply_realism_override(VisionRealism& realism,
                                                  std::string_view assignment);

/// Nothing when `realism` is usable, else what is wrong, naming the field: each field finite and
/// within its range, and processing_time <= vision_delay (a frame is sent before it arrives).
std::optional<std::string> realism_problem(const VisionRealism& realism);

}  // namespace susano::sim
