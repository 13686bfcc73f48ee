// The whole realism of a match: ER-Force's realism model (vision, radio) and the robots' own
// imperfections. Presets are named after their sources; every field can be listed and set by its
// protocol name (or its older short name) from the command line and scenario files. Each field's
// unit, default per preset and source are in docs/realism.md.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "sim/radio_link.h"
#include "sim/robot_realism.h"
#include "sim/vision_realism.h"

namespace susano::sim {

/// Vision, radio and robots: everything in which the simulated match departs from an ideal one.
/// The default is the `none` preset.
struct Realism {
  VisionRealism vision;
  RadioRealism radio;
  RobotRealism robot;
};

namespace realism_presets {
/// Ideal: exact detections, every command on time, ideal robots; the delays of ER-Force's
/// "None" preset (a real pipeline is never instantaneous). The default.
Realism none();
/// ER-Force's "Realistic" preset, plus realistic robots (kicker noise, dribbler envelope, drive
/// response).
Realism realistic();
/// ER-Force's "RC2021" preset (the conditions of RoboCup 2021: perfect dribbling), plus the same
/// robots' kicker noise and drive response.
Realism rc2021();
}  // namespace realism_presets

/// The preset with this name ("none", "realistic", "rc2021"), or nullopt.
std::optional<Realism> realism_preset(std::string_view name);
/// The names realism_preset accepts, in a fixed order.
std::span<const std::string_view> realism_preset_names();

/// Which part of the realism a field belongs to.
enum class RealismPart { kVision, kRadio, kRobot };

/// One settable field: its names, unit, accepted range and meaning. Flags (on/off fields) take 0
/// or 1, or the words true and false.
struct RealismField {
  std::string_view name;          // ER-Force's protocol name, or Susano's own for robot fields
  std::string_view alias;         // the older short name also accepted, or empty
  RealismPart part;               // where it lives
  bool flag;                      // an on/off field
  bool erforce;                   // a field of RealismConfigErForce
  std::string_view unit;          // "m", "rad", "s", "probability per frame", ... ("" for flags)
  double min;                     // smallest accepted value (inclusive)
  double max;                     // largest accepted value (inclusive)
  std::string_view description;   // one line for --help and error messages
  double (*get)(const Realism&);  // the current value (flags: 0 or 1)
  void (*set)(Realism&, double value);  // sets it (flags: on for any value but 0)
};

/// Every field, ER-Force's in protocol order first, then Susano's robot fields.
std::span<const RealismField> realism_fields();
/// The field with this name or alias, or nullptr.
const RealismField* find_realism_field(std::string_view name);

/// Sets the field `name` (or alias) to `value` [its unit]. Nothing on success; otherwise an
/// error naming the field and what was expected (an unknown name lists the known ones; a value
/// must be finite and within the field's range, a flag 0 or 1). `realism` is unchanged on error.
std::optional<std::string> set_realism_field(Realism& realism, std::string_view name, double value);
/// Applies one "name=value" override ("stddev_ball_p=0.002", "enable_invisible_ball=false"), as
/// set_realism_field; also reports a missing '=' or a value that is neither a number nor, for a
/// flag, true or false.
std::optional<std::string> apply_realism_override(Realism& realism, std::string_view assignment);

/// Nothing when `realism` is usable, else what is wrong, naming the field: each field finite and
/// within its range, and vision_processing_time <= vision_delay (a frame is sent before it
/// arrives).
std::optional<std::string> realism_problem(const Realism& realism);
/// The same for one part only.
std::optional<std::string> realism_problem(const VisionRealism& vision);
std::optional<std::string> realism_problem(const RadioRealism& radio);
std::optional<std::string> realism_problem(const RobotRealism& robot);

}  // namespace susano::sim
