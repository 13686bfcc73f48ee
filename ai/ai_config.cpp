#include "ai/ai_config.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "ai_config.pb.h"
#include "common/text_format_errors.h"

namespace susano::ai {

namespace {

namespace pb = google::protobuf;

/// One settable field: its path in the file ("possession.alpha"), its range and where it goes.
struct FieldRule {
  std::string_view path;
  double min;
  double max;
  std::function<void(AiParams&, double)> apply;
};

const std::vector<FieldRule>& rules() {
  static const std::vector<FieldRule> r = {
      {"possession.alpha", 0.0, 1.0, [](AiParams& p, double v) { p.possession.alpha = v; }},
      {"possession.time_constant", 0.0, 10.0,
       [](AiParams& p, double v) { p.possession.time_constant = v; }},
      {"possession.stop_speed", 0.0, 6.5,
       [](AiParams& p, double v) { p.possession.stop_speed = v; }},
      {"possession.distance_limit", 0.01, 5.0,
       [](AiParams& p, double v) { p.possession.distance_limit = v; }},
      {"possession.angle_limit_deg", 1.0, 180.0,
       [](AiParams& p, double v) { p.possession.angle_limit = to_radians(v); }},
      {"possession.evaluation_threshold", 0.0, 1.0,
       [](AiParams& p, double v) { p.possession.evaluation_threshold = v; }},
      {"robot.acceleration", 0.1, 20.0,
       [](AiParams& p, double v) { p.robot.limits.acc_speedup_absolute_max = v; }},
      {"robot.braking", 0.1, 20.0,
       [](AiParams& p, double v) { p.robot.limits.acc_brake_absolute_max = v; }},
      {"robot.max_speed", 0.1, 10.0,
       [](AiParams& p, double v) { p.robot.limits.vel_absolute_max = v; }},
      {"navigation.robot_margin", 0.0, 0.5,
       [](AiParams& p, double v) { p.navigation.obstacles.robot_margin = v; }},
      {"navigation.rule_margin", 0.0, 0.5,
       [](AiParams& p, double v) { p.navigation.obstacles.rule_margin = v; }},
      {"navigation.approach_contact_speed", 0.0, 3.0,
       [](AiParams& p, double v) { p.navigation.approach.contact_speed = v; }},
      {"navigation.approach_closing_speed", 0.0, 6.0,
       [](AiParams& p, double v) { p.navigation.approach.closing_speed = v; }},
      {"navigation.approach_deceleration", 0.1, 20.0,
       [](AiParams& p, double v) { p.navigation.approach.deceleration = v; }},
      {"roles.switch_margin", 0.0, 10.0, [](AiParams& p, double v) { p.roles.switch_margin = v; }},
      {"plays.shot_speed", 0.5, 6.5, [](AiParams& p, double v) { p.kick.shot_speed = v; }},
      {"plays.min_pass_speed", 0.1, 6.5, [](AiParams& p, double v) { p.kick.min_pass_speed = v; }},
      {"plays.pass_receive_speed", 0.1, 6.5,
       [](AiParams& p, double v) { p.pass.pass.receive_speed = v; }},
      {"plays.dribble_max_speed", 0.1, 3.0, [](AiParams& p, double v) { p.dribble.max_speed = v; }},
      {"goalie.max_depth", 0.0, 2.0, [](AiParams& p, double v) { p.goalie.max_depth = v; }},
      {"goalie.clear_max_speed", 0.0, 6.5,
       [](AiParams& p, double v) { p.goalie.clear_max_speed = v; }},
      {"strategies.defenders_defending", 0.0, 10.0,
       [](AiParams& p, double v) { p.strategies.defenders_defending = static_cast<int>(v); }},
      {"strategies.defenders_attacking", 0.0, 10.0,
       [](AiParams& p, double v) { p.strategies.defenders_attacking = static_cast<int>(v); }},
      {"strategies.set_piece_max_speed", 0.1, 1.5,
       [](AiParams& p, double v) { p.strategies.set_piece_max_speed = v; }},
      {"strategies.min_shot_rating", 0.0, 1.0,
       [](AiParams& p, double v) { p.strategies.attack.min_shot_rating = v; }},
      {"strategies.min_pass_rating", 0.0, 1.0,
       [](AiParams& p, double v) { p.strategies.attack.min_pass_rating = v; }},
      {"strategies.wall_distance", 0.6, 3.0,
       [](AiParams& p, double v) { p.strategies.formation.wall_distance = v; }},
      {"strategies.contest_distance", 0.0, 2.0,
       [](AiParams& p, double v) { p.strategies.attack.contest_distance = v; }},
  };
  return r;
}

std::string format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

AiConfigError::AiConfigError(const std::string& path, int line, int column,
                             const std::string& message)
    : std::runtime_error(path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": error: " + message),
      line_(line),
      column_(column) {}

AiParams parse_ai_config(std::string_view text, const std::string& path) {
  susano::ai_config::AiConfig file;
  TextFormatFirstError errors;
  pb::TextFormat::ParseInfoTree tree;
  pb::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(&tree);
  if (!parser.ParseFromString(std::string(text), &file)) {
    throw AiConfigError(path, errors.line + 1, errors.column + 1,
                        errors.found ? explain_text_format_error(errors.message)
                                     : "not an AI config in protobuf text format");
  }
  AiParams params;
  const pb::Reflection* top = file.GetReflection();
  std::vector<const pb::FieldDescriptor*> sections;
  top->ListFields(file, &sections);
  for (const pb::FieldDescriptor* section : sections) {
    const pb::Message& sub = top->GetMessage(file, section);
    const pb::TextFormat::ParseInfoTree* subtree = tree.GetTreeForNested(section, -1);
    std::vector<const pb::FieldDescriptor*> fields;
    sub.GetReflection()->ListFields(sub, &fields);
    for (const pb::FieldDescriptor* field : fields) {
      const std::string name = section->name() + "." + field->name();
      const pb::TextFormat::ParseLocation at =
          subtree != nullptr ? subtree->GetLocation(field, -1) : pb::TextFormat::ParseLocation{};
      const double value = field->cpp_type() == pb::FieldDescriptor::CPPTYPE_INT32
                               ? sub.GetReflection()->GetInt32(sub, field)
                               : sub.GetReflection()->GetDouble(sub, field);
      const FieldRule* rule = nullptr;
      for (const FieldRule& r : rules()) {
        if (r.path == name) rule = &r;
      }
      if (rule == nullptr) {
        throw AiConfigError(path, at.line + 1, at.column + 1, name + " is not a parameter");
      }
      if (!std::isfinite(value) || value < rule->min || value > rule->max) {
        throw AiConfigError(path, at.line + 1, at.column + 1,
                            name + " must be in [" + format(rule->min) + ", " + format(rule->max) +
                                "], got " + format(value));
      }
      rule->apply(params, value);
    }
  }
  return params;
}

AiParams load_ai_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AiConfigError(path, 0, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw AiConfigError(path, 0, 0, "cannot read the file");
  return parse_ai_config(text.str(), path);
}

}  // namespace susano::ai
