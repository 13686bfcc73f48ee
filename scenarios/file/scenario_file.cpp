#include "scenarios/file/scenario_file.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "common/geometry.h"
#include "common/text_format_errors.h"

namespace susano::scenarios {

namespace pb = google::protobuf;
namespace sp = susano::scenario;

namespace {

// Plausibility limits that catch unit mix-ups (millimetres for metres, degrees for radians).
constexpr double kMaxTimeLimit = 7200.0;      // [s] two hours of simulated time
constexpr double kMaxBallSpeed = 15.0;        // [m/s] far above any kick
constexpr double kMaxRobotSpeed = 6.0;        // [m/s] above any robot
constexpr double kMaxAngularSpeed = 50.0;     // [rad/s]
constexpr double kMaxBallHeight = 5.0;        // [m]
constexpr double kMaxKickSpeed = 10.0;        // [m/s] the simulator clamps to the robot's limit
constexpr double kMaxDistance = 30.0;         // [m] longer than any field
constexpr double kMaxRpm = 100000.0;          // [rpm]
constexpr double kMaxChipAngle = 80.0;        // [degree]
constexpr double kRobotOverlapSlack = 0.001;  // [m] robots may touch, not overlap
// The deprecated GOAL_YELLOW and GOAL_BLUE commands, by number (ssl_gc_referee_message.proto) so
// that their deprecated names are not used.
constexpr int kGoalYellow = 14;
constexpr int kGoalBlue = 15;

std::string format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string format_point(const Eigen::Vector2d& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.3g, %.3g)", p.x(), p.y());
  return text;
}

/// A message of the file with its parse locations, for messages that point at a field.
class Node {
 public:
  Node(const pb::Message& message, const pb::TextFormat::ParseInfoTree* tree, FileLocation where)
      : message_(&message), tree_(tree), where_(std::move(where)) {}

  const FileLocation& where() const { return where_; }

  /// Where `field` (the `index`th value of a repeated one) was written; this node when unknown.
  FileLocation at(const char* field, int index = -1) const {
    const pb::FieldDescriptor* f = descriptor(field);
    FileLocation l = where_;
    if (tree_ != nullptr) {
      // A repeated field without an index points at its first value.
      const auto loc = tree_->GetLocation(f, f->is_repeated() ? std::max(index, 0) : -1);
      if (loc.line >= 0) {
        l.line = loc.line + 1;
        l.column = loc.column + 1;
      }
    }
    return l;
  }

  /// The nested message `field` (or its `index`th value).
  Node child(const char* field, int index = -1) const {
    const pb::FieldDescriptor* f = descriptor(field);
    const pb::Reflection* r = message_->GetReflection();
    const pb::Message& m =
        f->is_repeated() ? r->GetRepeatedMessage(*message_, f, index) : r->GetMessage(*message_, f);
    const pb::TextFormat::ParseInfoTree* nested =
        tree_ != nullptr ? tree_->GetTreeForNested(f, f->is_repeated() ? std::max(index, 0) : -1)
                         : nullptr;
    return Node(m, nested, at(field, index));
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw ScenarioFileError(where_, message);
  }
  [[noreturn]] void fail(const char* field, const std::string& message, int index = -1) const {
    throw ScenarioFileError(at(field, index), message);
  }

 private:
  const pb::FieldDescriptor* descriptor(const char* field) const {
    const pb::FieldDescriptor* f = message_->GetDescriptor()->FindFieldByName(field);
    if (f == nullptr) {
      throw std::logic_error(std::string("scenario checker: no field ") + field + " in " +
                             message_->GetDescriptor()->name());
    }
    return f;
  }

  const pb::Message* message_;
  const pb::TextFormat::ParseInfoTree* tree_;
  FileLocation where_;
};

std::optional<TeamColor> color_of(::Team team) {
  if (team == ::BLUE) return TeamColor::kBlue;
  if (team == ::YELLOW) return TeamColor::kYellow;
  return std::nullopt;
}

/// Checks everything after the syntax, with the messages' locations.
class Checker {
 public:
  Checker(const sp::Scenario& file, const Node& root, const ControllerRegistry& registry,
          Scenario& out)
      : file_(file), root_(root), registry_(registry), out_(out) {}

  void check() {
    if (!file_.has_name() || file_.name().empty()) root_.fail("a scenario needs a `name`");
    check_field();
    check_ball_model();
    check_realism();
    if (!file_.has_time_limit()) {
      root_.fail("a scenario needs a `time_limit` (simulated seconds after which it ends)");
    }
    time_limit_ = file_.time_limit();
    check_time(root_, "time_limit", time_limit_, true);
    if (time_limit_ > kMaxTimeLimit) {
      root_.fail("time_limit", "time_limit must be at most " + format(kMaxTimeLimit) + " s, got " +
                                   format(time_limit_));
    }
    check_referee();
    // Robots first (expectations and marks refer to them), then controllers and scripts.
    collect_robots(TeamColor::kBlue);
    collect_robots(TeamColor::kYellow);
    check_overlaps();
    check_ball();
    out_.blue = check_team(TeamColor::kBlue);
    out_.yellow = check_team(TeamColor::kYellow);
    for (int i = 0; i < file_.expect_size(); ++i) {
      const Node n = root_.child("expect", i);
      out_.expectation_lines.push_back(n.where().line);
      check_expectation(file_.expect(i), n);
    }
    if (file_.expect_size() == 0 && !file_.expected_to_fail().empty()) return;
    if (file_.expect_size() == 0) {
      root_.fail("a scenario needs at least one `expect` (what must happen)");
    }
  }

 private:
  // ---- numbers and points ----

  void check_finite(const Node& n, const char* field, double value) const {
    if (!std::isfinite(value)) n.fail(field, std::string(field) + " must be a finite number");
  }

  void check_time(const Node& n, const char* field, double value, bool positive) const {
    check_finite(n, field, value);
    if (value < 0.0 || (positive && value == 0.0)) {
      n.fail(field, std::string(field) + " is a time and must be " +
                        (positive ? "positive" : "zero or positive") + " [s], got " +
                        format(value));
    }
  }

  void check_range(const Node& n, const char* field, double value, double min, double max,
                   const char* unit) const {
    check_finite(n, field, value);
    if (value < min || value > max) {
      n.fail(field, std::string(field) + " must be in [" + format(min) + ", " + format(max) + "] " +
                        unit + ", got " + format(value));
    }
  }

  void check_positive(const Node& n, const char* field, double value, double max,
                      const char* unit) const {
    check_finite(n, field, value);
    if (value <= 0.0 || value > max) {
      n.fail(field, std::string(field) + " must be positive and at most " + format(max) + " " +
                        unit + ", got " + format(value));
    }
  }

  /// A point inside the walls, `margin` [m] in from them; the field's description in the error.
  Eigen::Vector2d point(const Node& parent, const char* field, const sp::Point& p, int index = -1,
                        double margin = 0.0, bool inside_walls = true) const {
    const Node n = parent.child(field, index);
    if (!p.has_x() || !p.has_y()) n.fail(std::string(field) + " needs both x and y [m]");
    check_finite(n, "x", p.x());
    check_finite(n, "y", p.y());
    const Eigen::Vector2d v(p.x(), p.y());
    if (!inside_walls) return v;
    const FieldGeometry& g = out_.field;
    const double hx = g.carpet_half_length() - margin;
    const double hy = g.carpet_half_width() - margin;
    if (std::abs(v.x()) > hx || std::abs(v.y()) > hy) {
      n.fail("point " + format_point(v) + " is outside the field: expected |x| <= " + format(hx) +
             " and |y| <= " + format(hy) + " [m] (inside the walls of this Division " +
             std::string(to_string(g.division)) + " field" +
             (margin >= g.max_robot_radius ? ", a robot radius in"
              : margin > 0.0               ? ", a ball radius in"
                                           : "") +
             ")");
    }
    return v;
  }

  Eigen::Vector2d vector(const Node& parent, const char* field, const sp::Point& p, double max_norm,
                         const char* unit) const {
    const Eigen::Vector2d v = point(parent, field, p, -1, 0.0, false);
    if (v.norm() > max_norm) {
      parent.fail(field, std::string(field) + " must be at most " + format(max_norm) + " " + unit +
                             " long, got " + format(v.norm()));
    }
    return v;
  }

  // ---- field, realism, ball model ----

  void check_field() {
    if (file_.has_geometry()) {
      const sp::Geometry& g = file_.geometry();
      const Node n = root_.child("geometry");
      FieldGeometry f = FieldGeometry::for_division(
          g.has_base() && g.base() == sp::Scenario::A ? Division::kA : Division::kB);
      if (g.has_field_length()) f.field_length = g.field_length();
      if (g.has_field_width()) f.field_width = g.field_width();
      if (g.has_boundary_width()) f.boundary_width = g.boundary_width();
      if (g.has_boundary_width_goal_line())
        f.boundary_width_goal_line = g.boundary_width_goal_line();
      if (g.has_goal_width()) f.goal_width = g.goal_width();
      if (g.has_goal_depth()) f.goal_depth = g.goal_depth();
      if (g.has_defense_area_depth()) f.defense_area_depth = g.defense_area_depth();
      if (g.has_defense_area_width()) f.defense_area_width = g.defense_area_width();
      if (g.has_goal_center_to_penalty_mark()) {
        f.goal_center_to_penalty_mark = g.goal_center_to_penalty_mark();
      }
      if (g.has_center_circle_radius()) f.center_circle_radius = g.center_circle_radius();
      if (g.has_max_robots_per_team()) {
        f.max_robots_per_team = static_cast<int>(std::min<std::uint32_t>(
            g.max_robots_per_team(), static_cast<std::uint32_t>(kMaxRobotId + 1) + 1));
      }
      if (auto problem = field_geometry_problem(f)) {
        const pb::FieldDescriptor* fd = sp::Geometry::descriptor()->FindFieldByName(problem->field);
        const std::string message = "geometry." + problem->field + ": expected " +
                                    problem->expected + ", got " + format(problem->value);
        if (fd != nullptr) n.fail(problem->field.c_str(), message);
        n.fail(message);
      }
      out_.field = f;
    } else {
      out_.field = FieldGeometry::for_division(
          file_.has_division() && file_.division() == sp::Scenario::A ? Division::kA
                                                                      : Division::kB);
    }
  }

  void check_ball_model() {
    out_.ball_model = ball_presets::erforce_field();
    if (!file_.has_ball_model()) return;
    auto preset = ball_model_preset(file_.ball_model());
    if (!preset) {
      std::string names;
      for (std::string_view n : ball_model_preset_names()) {
        names += (names.empty() ? "" : ", ") + std::string(n);
      }
      root_.fail("ball_model", "unknown ball model '" + file_.ball_model() +
                                   "' (expected one of: " + names + ")");
    }
    out_.ball_model = *preset;
  }

  void check_realism() {
    out_.realism = sim::realism_presets::none();
    if (!file_.has_realism()) return;
    const sp::Realism& r = file_.realism();
    const Node n = root_.child("realism");
    if (r.has_preset()) {
      auto preset = sim::realism_preset(r.preset());
      if (!preset) {
        std::string names;
        for (std::string_view p : sim::realism_preset_names()) {
          names += (names.empty() ? "" : ", ") + std::string(p);
        }
        n.fail("preset",
               "unknown realism preset '" + r.preset() + "' (expected one of: " + names + ")");
      }
      out_.realism = *preset;
    }
    for (int i = 0; i < r.set_size(); ++i) {
      const Node s = n.child("set", i);
      if (!r.set(i).has_name() || !r.set(i).has_value())
        s.fail("a realism setting needs a name and a value");
      if (auto error = sim::set_realism_field(out_.realism, r.set(i).name(), r.set(i).value())) {
        s.fail(*error);
      }
    }
    if (auto error = sim::realism_problem(out_.realism)) n.fail(*error);
  }

  // ---- referee ----

  void check_referee() {
    if (!file_.has_referee()) return;
    const sp::RefereeSetup& r = file_.referee();
    const Node n = root_.child("referee");
    game_ = r.game();
    if (r.game() && r.has_command()) {
      n.fail("command", "a `game` starts as a match does: leave out `command` (or `game`)");
    }
    const auto check_command = [&](const char* field, Referee_Command c) {
      if (static_cast<int>(c) == kGoalYellow || static_cast<int>(c) == kGoalBlue) {
        n.fail(field,
               "GOAL_YELLOW and GOAL_BLUE are deprecated commands: the referee gives goals "
               "by game events");
      }
    };
    if (r.has_command()) check_command("command", r.command());
    if (r.has_next_command()) check_command("next_command", r.next_command());
    const bool placement = r.command() == Referee_Command_BALL_PLACEMENT_BLUE ||
                           r.command() == Referee_Command_BALL_PLACEMENT_YELLOW;
    if (placement && !r.has_designated_position()) {
      n.fail("command", "a ball placement needs a `designated_position` (the target) [m]");
    }
    if (r.has_designated_position()) point(n, "designated_position", r.designated_position());
    if (r.has_half_duration()) check_time(n, "half_duration", r.half_duration(), true);
    if (r.has_half_time_duration()) {
      check_time(n, "half_time_duration", r.half_time_duration(), true);
    }
    if (!r.game() &&
        (r.has_half_duration() || r.has_half_time_duration() || r.has_first_kickoff_team())) {
      n.fail("game", "half_duration, half_time_duration and first_kickoff_team need `game: true`");
    }
    if (r.has_first_kickoff_team() && !color_of(r.first_kickoff_team())) {
      n.fail("first_kickoff_team", "first_kickoff_team must be BLUE or YELLOW");
    }
  }

  // ---- robots and teams ----

  struct Placed {
    RobotId id;
    Eigen::Vector2d position;
    FileLocation where;
  };

  const sp::TeamSetup& team_of(TeamColor c) const {
    return c == TeamColor::kBlue ? file_.blue() : file_.yellow();
  }
  const char* team_field(TeamColor c) const { return c == TeamColor::kBlue ? "blue" : "yellow"; }

  void collect_robots(TeamColor color) {
    std::set<std::uint32_t>& ids = ids_[static_cast<int>(color)];
    const sp::TeamSetup& t = team_of(color);
    const bool present = color == TeamColor::kBlue ? file_.has_blue() : file_.has_yellow();
    if (!present) return;
    const Node team = root_.child(team_field(color));
    const double radius = out_.field.max_robot_radius;
    if (t.robot_size() > out_.field.max_robots_per_team) {
      team.fail("robot",
                std::string(team_field(color)) + " has " + std::to_string(t.robot_size()) +
                    " robots: at most " + std::to_string(out_.field.max_robots_per_team) +
                    " per team in this field",
                t.robot_size() - 1);
    }
    for (int i = 0; i < t.robot_size(); ++i) {
      const sp::Robot& r = t.robot(i);
      const Node n = team.child("robot", i);
      if (!r.has_id()) n.fail("a robot needs an `id` (0 to " + std::to_string(kMaxRobotId) + ")");
      if (r.id() > kMaxRobotId) {
        n.fail("id", "robot id " + std::to_string(r.id()) + " is out of range: expected 0 to " +
                         std::to_string(kMaxRobotId));
      }
      if (!ids.insert(r.id()).second) {
        n.fail("id",
               "robot id " + std::to_string(r.id()) + " appears twice in " + team_field(color));
      }
      if (!r.has_position()) n.fail("a robot needs a `position` [m]");
      const Eigen::Vector2d p = point(n, "position", r.position(), -1, radius);
      placed_.push_back({RobotId{color, r.id()}, p, n.where()});
      if (r.has_orientation_deg()) check_finite(n, "orientation_deg", r.orientation_deg());
      if (r.has_velocity()) vector(n, "velocity", r.velocity(), kMaxRobotSpeed, "m/s");
      if (r.has_angular_velocity()) {
        check_range(n, "angular_velocity", r.angular_velocity(), -kMaxAngularSpeed,
                    kMaxAngularSpeed, "rad/s");
      }
    }
    if (t.has_count()) {
      if (!game_)
        team.fail("count",
                  "`count` places robots for a kickoff: only with `referee { game: true }`");
      if (t.robot_size() > 0) team.fail("count", "give either `count` or a list of robots");
      if (t.count() > static_cast<std::uint32_t>(out_.field.max_robots_per_team)) {
        team.fail("count", "count must be at most " +
                               std::to_string(out_.field.max_robots_per_team) + ", got " +
                               std::to_string(t.count()));
      }
    }
    if (t.robot_size() == 0 && game_) {
      const std::uint32_t count =
          t.has_count() ? t.count() : static_cast<std::uint32_t>(out_.field.max_robots_per_team);
      for (std::uint32_t id = 0; id < count; ++id) ids.insert(id);
    }
    if (t.has_goalkeeper() && t.goalkeeper() > kMaxRobotId) {
      team.fail("goalkeeper", "goalkeeper id " + std::to_string(t.goalkeeper()) +
                                  " is out of range: expected 0 to " + std::to_string(kMaxRobotId));
    }
  }

  void check_overlaps() const {
    const double min_gap = 2.0 * out_.field.max_robot_radius - kRobotOverlapSlack;
    for (std::size_t i = 0; i < placed_.size(); ++i) {
      for (std::size_t j = i + 1; j < placed_.size(); ++j) {
        const double d = (placed_[i].position - placed_[j].position).norm();
        if (d < min_gap) {
          throw ScenarioFileError(placed_[j].where,
                                  "robots " + std::string(to_string(placed_[i].id.team)) + " " +
                                      std::to_string(placed_[i].id.id) + " and " +
                                      std::string(to_string(placed_[j].id.team)) + " " +
                                      std::to_string(placed_[j].id.id) +
                                      " overlap: their centres are " + format(d) +
                                      " m apart, at least " + format(min_gap) + " m expected");
        }
      }
    }
  }

  void check_ball() const {
    if (!file_.has_ball()) return;
    const sp::Ball& b = file_.ball();
    const Node n = root_.child("ball");
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    if (b.has_position()) p = point(n, "position", b.position(), -1, out_.field.ball_radius);
    if (b.has_velocity()) vector(n, "velocity", b.velocity(), kMaxBallSpeed, "m/s");
    if (b.has_height()) check_range(n, "height", b.height(), 0.0, kMaxBallHeight, "m");
    if (b.has_vertical_velocity()) {
      check_range(n, "vertical_velocity", b.vertical_velocity(), -kMaxBallSpeed, kMaxBallSpeed,
                  "m/s");
    }
    // A ball inside a robot's hull would be pushed out violently at the first step.
    constexpr double kCentreToFront = 0.075;  // [m] the default robot specs' flat front
    const double min_distance = kCentreToFront + out_.field.ball_radius - kRobotOverlapSlack;
    if (b.height() > 0.0) return;
    for (const Placed& r : placed_) {
      if ((r.position - p).norm() < min_distance) {
        n.fail("position", "the ball " + format_point(p) + " lies inside robot " +
                               std::string(to_string(r.id.team)) + " " + std::to_string(r.id.id) +
                               " at " + format_point(r.position) + ": put it at least " +
                               format(min_distance) +
                               " m from the robot's centre (on its front: 0.0965 m)");
      }
    }
  }

  TeamPlan check_team(TeamColor color) {
    TeamPlan plan;
    const bool present = color == TeamColor::kBlue ? file_.has_blue() : file_.has_yellow();
    if (!present) return plan;
    const sp::TeamSetup& t = team_of(color);
    const Node team = root_.child(team_field(color));
    if (t.has_controller()) {
      const sp::Controller& c = t.controller();
      const Node cn = team.child("controller");
      if (!c.has_name()) cn.fail("a controller needs a `name` (one of: " + registry_.names() + ")");
      for (int i = 0; i < t.robot_size(); ++i) {
        if (t.robot(i).action_size() > 0) {
          team.child("robot", i)
              .fail("action",
                    "robot actions are for a team without a "
                    "controller: remove the `controller` or the "
                    "actions");
        }
      }
      plan.controller = registry_.find(c.name());
      if (plan.controller == nullptr) {
        const std::string message =
            "unknown controller '" + c.name() + "' (expected one of: " + registry_.names() + ")";
        if (!file_.expected_to_fail().empty()) {
          out_.warnings.push_back(cn.at("name").to_string() + ": warning: " + message +
                                  "; the scenario is expected to fail");
          plan.missing_controller = c.name();
          return plan;
        }
        cn.fail("name", message);
      }
      for (int i = 0; i < c.param_size(); ++i) {
        const sp::Param& p = c.param(i);
        const Node pn = cn.child("param", i);
        if (!p.has_name()) pn.fail("a param needs a `name`");
        ParamSetting s{p.name(), 0.0};
        switch (p.value_case()) {
          case sp::Param::kNumber:
            s.value = p.number();
            break;
          case sp::Param::kFlag:
            s.value = p.flag();
            break;
          case sp::Param::kText:
            s.value = p.text();
            break;
          default:
            pn.fail("a param needs a value: `number`, `flag` or `text`");
        }
        plan.settings.push_back(s);
        const auto checked = registry_.check_params(*plan.controller, std::span(&s, 1));
        if (const std::string* error = std::get_if<std::string>(&checked)) pn.fail(*error);
      }
      return plan;
    }
    for (int i = 0; i < t.robot_size(); ++i) {
      RobotScript script;
      script.id = t.robot(i).id();
      const Node rn = team.child("robot", i);
      double previous_at = 0.0;
      for (int k = 0; k < t.robot(i).action_size(); ++k) {
        script.actions.push_back(check_action(t.robot(i).action(k), rn.child("action", k), color,
                                              script.id, previous_at));
      }
      plan.scripts.push_back(std::move(script));
    }
    return plan;
  }

  // ---- scripts ----

  ScriptAction check_action(const sp::Action& a, const Node& n, TeamColor color,
                            std::uint32_t script_id, double& previous_at) const {
    ScriptAction out;
    if (a.has_at()) {
      check_time(n, "at", a.at(), false);
      if (a.at() < previous_at) {
        n.fail("at", "actions run in order: this one starts at " + format(a.at()) +
                         " s, before the one above it (" + format(previous_at) + " s)");
      }
      if (a.at() > time_limit_) {
        n.fail("at", "the action starts at " + format(a.at()) + " s, after the time limit (" +
                         format(time_limit_) + " s)");
      }
      previous_at = a.at();
      out.at = a.at();
    }
    const double radius = out_.field.max_robot_radius;
    switch (a.kind_case()) {
      case sp::Action::kHold: {
        const Node h = n.child("hold");
        HoldAction hold;
        if (a.hold().has_position())
          hold.position = point(h, "position", a.hold().position(), -1, radius);
        if (a.hold().has_orientation_deg()) {
          check_finite(h, "orientation_deg", a.hold().orientation_deg());
          hold.orientation = to_radians(a.hold().orientation_deg());
        }
        hold.face_ball = a.hold().face_ball();
        out.kind = hold;
        break;
      }
      case sp::Action::kWaypoints: {
        const Node w = n.child("waypoints");
        WaypointsAction way;
        if (a.waypoints().waypoint_size() == 0) w.fail("waypoints need at least one `waypoint`");
        double last = -1.0;
        for (int i = 0; i < a.waypoints().waypoint_size(); ++i) {
          const auto& wp = a.waypoints().waypoint(i);
          const Node wn = w.child("waypoint", i);
          if (!wp.has_position() || !wp.has_time())
            wn.fail("a waypoint needs a `position` and a `time`");
          check_time(wn, "time", wp.time(), false);
          if (wp.time() <= last) wn.fail("time", "waypoint times must increase");
          last = wp.time();
          way.waypoints.emplace_back(point(wn, "position", wp.position(), -1, radius), wp.time());
        }
        out.kind = way;
        break;
      }
      case sp::Action::kPath: {
        const Node p = n.child("path");
        PathAction path;
        if (a.path().point_size() == 0) p.fail("a path needs at least one `point`");
        for (int i = 0; i < a.path().point_size(); ++i) {
          path.points.push_back(point(p, "point", a.path().point(i), i, radius));
        }
        if (a.path().has_speed()) {
          check_positive(p, "speed", a.path().speed(), kMaxRobotSpeed, "m/s");
          path.speed = a.path().speed();
        }
        path.loop = a.path().loop();
        out.kind = path;
        break;
      }
      case sp::Action::kChaseBall: {
        ChaseBallAction chase;
        if (a.chase_ball().has_dribbler_rpm()) {
          check_range(n.child("chase_ball"), "dribbler_rpm", a.chase_ball().dribbler_rpm(), 0.0,
                      kMaxRpm, "rpm");
          chase.dribbler_rpm = a.chase_ball().dribbler_rpm();
        }
        out.kind = chase;
        break;
      }
      case sp::Action::kMark: {
        const Node m = n.child("mark");
        MarkAction mark;
        if (!a.mark().has_robot()) m.fail("mark needs the `robot` to mark");
        mark.robot = robot_ref(m, "robot", a.mark().robot());
        if (mark.robot == RobotId{color, script_id}) m.fail("robot", "a robot cannot mark itself");
        if (a.mark().has_distance()) {
          check_positive(m, "distance", a.mark().distance(), kMaxDistance, "m");
          mark.distance = a.mark().distance();
        }
        mark.block_ball = a.mark().block_ball();
        out.kind = mark;
        break;
      }
      case sp::Action::kKick: {
        const Node k = n.child("kick");
        KickAction kick;
        if (!a.kick().has_target()) k.fail("kick needs a `target` [m]");
        kick.target = point(k, "target", a.kick().target());
        if (a.kick().has_speed() && a.kick().has_arrival_speed()) {
          k.fail("arrival_speed", "give either `speed` or `arrival_speed`, not both");
        }
        if (a.kick().has_speed()) {
          check_positive(k, "speed", a.kick().speed(), kMaxKickSpeed, "m/s");
          kick.speed = a.kick().speed();
        }
        if (a.kick().has_arrival_speed()) {
          check_range(k, "arrival_speed", a.kick().arrival_speed(), 0.0, kMaxKickSpeed, "m/s");
          kick.arrival_speed = a.kick().arrival_speed();
        }
        if (a.kick().has_chip_angle_deg()) {
          check_range(k, "chip_angle_deg", a.kick().chip_angle_deg(), 0.0, kMaxChipAngle, "degree");
          kick.chip_angle = a.kick().chip_angle_deg();
          if (kick.arrival_speed) {
            k.fail("arrival_speed", "a chip lands at its target: give `speed` or nothing");
          }
        }
        out.kind = kick;
        break;
      }
      case sp::Action::kDribble: {
        const Node d = n.child("dribble");
        DribbleAction dribble;
        if (!a.dribble().has_target()) d.fail("dribble needs a `target` [m]");
        dribble.target = point(d, "target", a.dribble().target(), -1, out_.field.ball_radius);
        if (a.dribble().has_speed()) {
          check_positive(d, "speed", a.dribble().speed(), kMaxRobotSpeed, "m/s");
          dribble.speed = a.dribble().speed();
        }
        if (a.dribble().has_dribbler_rpm()) {
          check_range(d, "dribbler_rpm", a.dribble().dribbler_rpm(), 0.0, kMaxRpm, "rpm");
          dribble.dribbler_rpm = a.dribble().dribbler_rpm();
        }
        out.kind = dribble;
        break;
      }
      case sp::Action::kReceive: {
        ReceiveAction receive;
        if (a.receive().has_dribbler_rpm()) {
          check_range(n.child("receive"), "dribbler_rpm", a.receive().dribbler_rpm(), 0.0, kMaxRpm,
                      "rpm");
          receive.dribbler_rpm = a.receive().dribbler_rpm();
        }
        out.kind = receive;
        break;
      }
      default:
        n.fail(
            "an action needs one of: hold, waypoints, path, chase_ball, mark, kick, dribble, "
            "receive");
    }
    return out;
  }

  // ---- robots referred to ----

  TeamColor team_color(const Node& n, const char* field, bool has, ::Team team) const {
    if (!has) n.fail("expected a `team` (BLUE or YELLOW)");
    const auto c = color_of(team);
    if (!c) n.fail(field, "team must be BLUE or YELLOW");
    return *c;
  }

  void check_robot_exists(const Node& n, const char* field, TeamColor color, std::uint32_t id,
                          int index = -1) const {
    if (id > kMaxRobotId) {
      n.fail(field,
             "robot id " + std::to_string(id) + " is out of range: expected 0 to " +
                 std::to_string(kMaxRobotId),
             index);
    }
    const std::set<std::uint32_t>& ids = ids_[static_cast<int>(color)];
    if (!ids.count(id)) {
      std::string known;
      for (std::uint32_t i : ids) known += (known.empty() ? "" : ", ") + std::to_string(i);
      n.fail(field,
             "there is no robot " + std::string(to_string(color)) + " " + std::to_string(id) +
                 " in this scenario (" + std::string(to_string(color)) +
                 " robots: " + (known.empty() ? "none" : known) + ")",
             index);
    }
  }

  RobotId robot_ref(const Node& parent, const char* field, const sp::RobotRef& r) const {
    const Node n = parent.child(field);
    const TeamColor c = team_color(n, "team", r.has_team(), r.team());
    if (!r.has_id()) n.fail("expected an `id`");
    check_robot_exists(n, "id", c, r.id());
    return {c, r.id()};
  }

  void robots(const Node& parent, const char* field, const sp::Robots& r) const {
    const Node n = parent.child(field);
    const TeamColor c = team_color(n, "team", r.has_team(), r.team());
    if (r.has_id() && r.ids_size() > 0) n.fail("ids", "give either `id` or `ids`");
    if (r.has_id()) check_robot_exists(n, "id", c, r.id());
    for (int i = 0; i < r.ids_size(); ++i) check_robot_exists(n, "ids", c, r.ids(i), i);
  }

  void optional_team(const Node& n, bool has, ::Team team) const {
    if (has && !color_of(team)) n.fail("team", "team must be BLUE or YELLOW");
  }

  // ---- expectations ----

  void check_expectation(const sp::Expectation& e, const Node& n) const {
    if (e.has_from()) check_time(n, "from", e.from(), false);
    if (e.has_until()) {
      check_time(n, "until", e.until(), false);
      if (e.until() <= e.from()) n.fail("until", "until must come after from");
    }
    if (e.has_after()) check_predicate(e.after(), n.child("after"));
    switch (e.form_case()) {
      case sp::Expectation::kEventually:
        check_predicate(e.eventually(), n.child("eventually"));
        break;
      case sp::Expectation::kAlways:
        check_predicate(e.always(), n.child("always"));
        break;
      case sp::Expectation::kNever:
        check_predicate(e.never(), n.child("never"));
        break;
      case sp::Expectation::kWithin: {
        const Node w = n.child("within");
        if (!e.within().has_seconds()) w.fail("within needs `seconds` (the deadline)");
        check_time(w, "seconds", e.within().seconds(), true);
        if (!e.within().has_holds()) w.fail("within needs `holds` (what must become true)");
        check_predicate(e.within().holds(), w.child("holds"));
        break;
      }
      default:
        n.fail("an expectation needs one of: eventually, always, never, within");
    }
  }

  void check_region(const sp::Region& r, const Node& n) const {
    switch (r.shape_case()) {
      case sp::Region::kRectangle: {
        const Node rn = n.child("rectangle");
        if (!r.rectangle().has_min() || !r.rectangle().has_max()) {
          rn.fail("a rectangle needs `min` and `max` corners [m]");
        }
        const Eigen::Vector2d lo = point(rn, "min", r.rectangle().min(), -1, 0.0, false);
        const Eigen::Vector2d hi = point(rn, "max", r.rectangle().max(), -1, 0.0, false);
        if (lo.x() >= hi.x() || lo.y() >= hi.y()) {
          rn.fail("max", "max must be above and to the right of min (larger x and y)");
        }
        break;
      }
      case sp::Region::kCircle: {
        const Node cn = n.child("circle");
        if (!r.circle().has_center() || !r.circle().has_radius()) {
          cn.fail("a circle needs a `center` and a `radius` [m]");
        }
        point(cn, "center", r.circle().center());
        check_positive(cn, "radius", r.circle().radius(), kMaxDistance, "m");
        break;
      }
      case sp::Region::kArea:
        break;
      default:
        n.fail("a region needs one of: rectangle, circle, area");
    }
  }

  void check_predicate(const sp::Predicate& p, const Node& n) const {
    using P = sp::Predicate;
    switch (p.kind_case()) {
      case P::kPassCompleted: {
        const Node c = n.child("pass_completed");
        if (p.pass_completed().has_from()) robots(c, "from", p.pass_completed().from());
        if (p.pass_completed().has_to()) robots(c, "to", p.pass_completed().to());
        if (p.pass_completed().has_min_length()) {
          check_positive(c, "min_length", p.pass_completed().min_length(), kMaxDistance, "m");
        }
        break;
      }
      case P::kPassIntercepted: {
        const Node c = n.child("pass_intercepted");
        if (p.pass_intercepted().has_from()) robots(c, "from", p.pass_intercepted().from());
        if (p.pass_intercepted().has_by()) robots(c, "by", p.pass_intercepted().by());
        break;
      }
      case P::kBallIntercepted: {
        const Node c = n.child("ball_intercepted");
        const auto& b = p.ball_intercepted();
        if (!b.has_by()) c.fail("ball_intercepted needs `by` (the team or robots)");
        robots(c, "by", b.by());
        if (b.has_before_time()) check_time(c, "before_time", b.before_time(), true);
        if (b.has_before_line()) {
          const Node l = c.child("before_line");
          if (!b.before_line().has_a() || !b.before_line().has_b())
            l.fail("a line needs `a` and `b`");
          const Eigen::Vector2d a = point(l, "a", b.before_line().a());
          const Eigen::Vector2d bb = point(l, "b", b.before_line().b());
          if ((a - bb).norm() <= 0.0) l.fail("the line's ends must differ");
        }
        break;
      }
      case P::kShot:
        if (p.shot().has_by()) robots(n.child("shot"), "by", p.shot().by());
        break;
      case P::kGoal:
        optional_team(n.child("goal"), p.goal().has_team(), p.goal().team());
        break;
      case P::kTouch:
        if (p.touch().has_by()) robots(n.child("touch"), "by", p.touch().by());
        break;
      case P::kKick:
        if (p.kick().has_by()) robots(n.child("kick"), "by", p.kick().by());
        break;
      case P::kBallIn: {
        const Node c = n.child("ball_in");
        if (!p.ball_in().has_region()) c.fail("ball_in needs a `region`");
        check_region(p.ball_in().region(), c.child("region"));
        break;
      }
      case P::kRobotNear: {
        const Node c = n.child("robot_near");
        const auto& r = p.robot_near();
        if (!r.has_robot()) c.fail("robot_near needs `robot` (the team or robots)");
        robots(c, "robot", r.robot());
        switch (r.target_case()) {
          case sp::RobotNear::kPoint:
            point(c, "point", r.point());
            break;
          case sp::RobotNear::kOther:
            robots(c, "other", r.other());
            break;
          case sp::RobotNear::kBall:
            break;
          default:
            c.fail("robot_near needs one of: point, other, ball");
        }
        if (!r.has_distance()) c.fail("robot_near needs a `distance` [m]");
        check_positive(c, "distance", r.distance(), kMaxDistance, "m");
        break;
      }
      case P::kHasBall: {
        const Node c = n.child("has_ball");
        if (!p.has_ball().has_robot()) c.fail("has_ball needs `robot` (the team or robots)");
        robots(c, "robot", p.has_ball().robot());
        break;
      }
      case P::kLastTouch: {
        const Node c = n.child("last_touch");
        if (!p.last_touch().has_by()) c.fail("last_touch needs `by` (the team or robots)");
        robots(c, "by", p.last_touch().by());
        break;
      }
      case P::kBallSpeed: {
        const Node c = n.child("ball_speed");
        if (!p.ball_speed().has_min() && !p.ball_speed().has_max()) {
          c.fail("ball_speed needs `min`, `max` or both [m/s]");
        }
        if (p.ball_speed().has_min()) {
          check_range(c, "min", p.ball_speed().min(), 0.0, kMaxBallSpeed, "m/s");
        }
        if (p.ball_speed().has_max()) {
          check_range(c, "max", p.ball_speed().max(), 0.0, kMaxBallSpeed, "m/s");
        }
        break;
      }
      case P::kBallHeight: {
        const Node c = n.child("ball_height");
        if (!p.ball_height().has_min() && !p.ball_height().has_max()) {
          c.fail("ball_height needs `min`, `max` or both [m]");
        }
        if (p.ball_height().has_min()) {
          check_range(c, "min", p.ball_height().min(), 0.0, kMaxBallHeight, "m");
        }
        if (p.ball_height().has_max()) {
          check_range(c, "max", p.ball_height().max(), 0.0, kMaxBallHeight, "m");
        }
        break;
      }
      case P::kBallLanded:
        if (p.ball_landed().has_region()) {
          const Node c = n.child("ball_landed");
          check_region(p.ball_landed().region(), c.child("region"));
        }
        break;
      case P::kBallFollowsModel: {
        const Node c = n.child("ball_follows_model");
        if (!p.ball_follows_model().has_tolerance())
          c.fail("ball_follows_model needs a `tolerance` [m]");
        check_positive(c, "tolerance", p.ball_follows_model().tolerance(), kMaxDistance, "m");
        break;
      }
      case P::kPossession: {
        const Node c = n.child("possession");
        const auto& q = p.possession();
        team_color(c, "team", q.has_team(), q.team());
        if (q.estimate() != "friend" && q.estimate() != "opponent" && q.estimate() != "ambiguous") {
          c.fail("estimate", "estimate must be \"friend\", \"opponent\" or \"ambiguous\"");
        }
        break;
      }
      case P::kStopRules: {
        const Node c = n.child("stop_rules");
        optional_team(c, p.stop_rules().has_team(), p.stop_rules().team());
        if (p.stop_rules().has_grace()) check_time(c, "grace", p.stop_rules().grace(), false);
        break;
      }
      case P::kHaltRules: {
        const Node c = n.child("halt_rules");
        optional_team(c, p.halt_rules().has_team(), p.halt_rules().team());
        if (p.halt_rules().has_grace()) check_time(c, "grace", p.halt_rules().grace(), false);
        if (p.halt_rules().has_speed()) {
          check_positive(c, "speed", p.halt_rules().speed(), kMaxRobotSpeed, "m/s");
        }
        break;
      }
      case P::kNoCollisionAbove: {
        const Node c = n.child("no_collision_above");
        if (!p.no_collision_above().has_speed()) c.fail("no_collision_above needs a `speed` [m/s]");
        check_range(c, "speed", p.no_collision_above().speed(), 0.0, kMaxRobotSpeed * 2.0, "m/s");
        optional_team(c, p.no_collision_above().has_team(), p.no_collision_above().team());
        break;
      }
      case P::kRefereeCommand:
        if (!p.referee_command().has_command()) {
          n.child("referee_command").fail("referee_command needs a `command` (e.g. STOP)");
        }
        break;
      case P::kGameEvent: {
        const Node c = n.child("game_event");
        if (!p.game_event().has_type()) c.fail("game_event needs a `type` (e.g. BOT_CRASH_UNIQUE)");
        optional_team(c, p.game_event().has_team(), p.game_event().team());
        break;
      }
      case P::kStrategy: {
        const Node c = n.child("strategy");
        team_color(c, "team", p.strategy().has_team(), p.strategy().team());
        if (p.strategy().name().empty()) c.fail("strategy needs a `name`");
        break;
      }
      case P::kTactic: {
        const Node c = n.child("tactic");
        if (!p.tactic().has_robot()) c.fail("tactic needs a `robot`");
        robot_ref(c, "robot", p.tactic().robot());
        if (p.tactic().name().empty()) c.fail("tactic needs a `name`");
        break;
      }
      case P::kPlay: {
        const Node c = n.child("play");
        if (!p.play().has_robot()) c.fail("play needs a `robot`");
        robot_ref(c, "robot", p.play().robot());
        if (p.play().name().empty()) c.fail("play needs a `name`");
        break;
      }
      case P::kAll: {
        const Node c = n.child("all");
        if (p.all().of_size() == 0) c.fail("all needs at least one `of`");
        for (int i = 0; i < p.all().of_size(); ++i)
          check_predicate(p.all().of(i), c.child("of", i));
        break;
      }
      case P::kAny: {
        const Node c = n.child("any");
        if (p.any().of_size() == 0) c.fail("any needs at least one `of`");
        for (int i = 0; i < p.any().of_size(); ++i)
          check_predicate(p.any().of(i), c.child("of", i));
        break;
      }
      case P::kNot:
        check_predicate(p.not_(), n.child("not"));
        break;
      case P::kEver:
        check_predicate(p.ever(), n.child("ever"));
        break;
      default: {
        std::string kinds;
        const pb::OneofDescriptor* o = P::descriptor()->FindOneofByName("kind");
        for (int i = 0; i < o->field_count(); ++i) {
          kinds += (kinds.empty() ? "" : ", ") + o->field(i)->name();
        }
        n.fail("expected a predicate: one of " + kinds);
      }
    }
  }

  const sp::Scenario& file_;
  const Node& root_;
  const ControllerRegistry& registry_;
  Scenario& out_;
  double time_limit_ = 0.0;
  bool game_ = false;
  std::array<std::set<std::uint32_t>, 2> ids_;  // robot ids per team
  std::vector<Placed> placed_;
};

}  // namespace

std::string FileLocation::to_string() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  return s;
}

ScenarioFileError::ScenarioFileError(FileLocation where, const std::string& message)
    : std::runtime_error(where.to_string() + ": error: " + message),
      where_(std::move(where)),
      message_(message) {}

Scenario parse_scenario(std::string_view text, const std::string& path,
                        const ControllerRegistry& registry) {
  Scenario out;
  out.path = path;
  TextFormatFirstError errors;
  pb::TextFormat::ParseInfoTree tree;
  pb::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(&tree);
  parser.AllowPartialMessage(true);
  if (!parser.ParseFromString(std::string(text), &out.file)) {
    FileLocation where{path, errors.line + 1, errors.column + 1};
    throw ScenarioFileError(where, errors.found ? explain_text_format_error(errors.message)
                                                : "not a scenario in protobuf text format");
  }
  const Node root(out.file, &tree, FileLocation{path, 1, 1});
  Checker(out.file, root, registry, out).check();
  return out;
}

Scenario load_scenario(const std::string& path, const ControllerRegistry& registry) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioFileError(FileLocation{path, 0, 0}, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioFileError(FileLocation{path, 0, 0}, "cannot read the file");
  return parse_scenario(text.str(), path, registry);
}

std::vector<std::string> find_scenario_files(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
      throw ScenarioFileError(FileLocation{path, 0, 0}, "no such file or directory");
    }
    if (!fs::is_directory(status)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    for (auto it = fs::recursive_directory_iterator(path, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->is_regular_file() && it->path().extension() == ".scenario") {
        found.push_back(it->path().string());
      }
    }
    if (ec) throw ScenarioFileError(FileLocation{path, 0, 0}, "cannot read the directory");
    if (found.empty()) {
      throw ScenarioFileError(FileLocation{path, 0, 0},
                              "no scenario files (*.scenario) in this directory");
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

std::string describe(const sp::Predicate& predicate) {
  pb::TextFormat::Printer printer;
  printer.SetSingleLineMode(true);
  std::string text;
  printer.PrintToString(predicate, &text);
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

std::string describe(const sp::Expectation& e) {
  std::string text;
  if (e.has_after()) text += "after { " + describe(e.after()) + " } ";
  switch (e.form_case()) {
    case sp::Expectation::kEventually:
      text += "eventually " + describe(e.eventually());
      break;
    case sp::Expectation::kAlways:
      text += "always " + describe(e.always());
      break;
    case sp::Expectation::kNever:
      text += "never " + describe(e.never());
      break;
    case sp::Expectation::kWithin:
      text += "within " + format(e.within().seconds()) + " s " + describe(e.within().holds());
      break;
    default:
      break;
  }
  if (e.has_from() || e.has_until()) {
    text += " (from " + format(e.from()) + " s" +
            (e.has_until() ? " until " + format(e.until()) + " s" : std::string()) + ")";
  }
  return text;
}

}  // namespace susano::scenarios
