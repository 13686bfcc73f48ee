// JSON Lines reading and writing of traces, with every member checked on the way in.
#include "common/trace.h"

#include <cmath>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/json_writer.h"

#include "ssl_gc_referee_message.pb.h"

namespace susano {
namespace {

// ordered_json keeps the members in the order written (t first) and the notes in insertion order.
using Json = nlohmann::ordered_json;

// The largest count a reader accepts before field_geometry_problem judges it.
constexpr int kMaxRobotsPerTeamLimit = static_cast<int>(kMaxRobotId) + 1;

// The double members of FieldGeometry by their JSON names (all lengths in metres).
// The double members of FieldGeometry by their JSON names (all lengths in metres). A member
// added to FieldGeometry must be added here (trace_test's FieldOfEveryMemberRoundTrips checks).
struct FieldMember {
  const char* name;
  double FieldGeometry::*member;
};
constexpr FieldMember kFieldMembers[] = {
    {"field_length", &FieldGeometry::field_length},
    {"field_width", &FieldGeometry::field_width},
    {"boundary_width", &FieldGeometry::boundary_width},
    {"boundary_width_goal_line", &FieldGeometry::boundary_width_goal_line},
    {"goal_width", &FieldGeometry::goal_width},
    {"goal_depth", &FieldGeometry::goal_depth},
    {"goal_height", &FieldGeometry::goal_height},
    {"goal_wall_thickness", &FieldGeometry::goal_wall_thickness},
    {"defense_area_depth", &FieldGeometry::defense_area_depth},
    {"defense_area_width", &FieldGeometry::defense_area_width},
    {"goal_center_to_penalty_mark", &FieldGeometry::goal_center_to_penalty_mark},
    {"center_circle_radius", &FieldGeometry::center_circle_radius},
    {"line_thickness", &FieldGeometry::line_thickness},
    {"ball_radius", &FieldGeometry::ball_radius},
    {"max_robot_radius", &FieldGeometry::max_robot_radius},
};

// ---------------------------------------------------------------------------------------------
// Writing: straight into a string with JsonWriter (a line is written every tick of every recorded
// match). Member paths for error messages are built only when a number is not finite.

std::string indexed(std::string_view base, std::size_t index) {
  return std::string(base) + "[" + std::to_string(index) + "]";
}

// Where a number sits in the line: `base`, `base.member`, `base[index].member`...
struct Path {
  std::string_view base;
  std::size_t index = kNoIndex;
  static constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

  std::string with(std::string_view member) const {
    std::string path = index == kNoIndex ? std::string(base) : indexed(base, index);
    if (!member.empty()) path += (path.empty() ? "" : ".") + std::string(member);
    return path;
  }
};

double finite(double value, const std::string& path) {
  if (!std::isfinite(value)) throw std::invalid_argument("trace: " + path + " is not finite");
  return value;
}

void number(JsonWriter& w, std::string_view key, double value, const Path& path) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument("trace: " + path.with(key) + " is not finite");
  }
  w.member(key, value);
}

void point(JsonWriter& w, const Vec2& p, const std::string& path) {
  w.begin_array();
  w.value(finite(p.x(), path + "[0]"));
  w.value(finite(p.y(), path + "[1]"));
  w.end_array();
}

void write_field(JsonWriter& w, const FieldGeometry& field) {
  w.begin_object();
  w.member("division", to_string(field.division));
  for (const FieldMember& m : kFieldMembers) number(w, m.name, field.*m.member, {"field"});
  w.member("max_robots_per_team", field.max_robots_per_team);
  w.end_object();
}

void write_annotations(JsonWriter& w, const Annotations& a, const std::string& path) {
  w.begin_object();
  if (!a.strategy.empty()) w.member("strategy", a.strategy);
  if (!a.possession.empty()) w.member("possession", a.possession);
  if (!a.robots.empty()) {
    w.key("robots");
    w.begin_array();
    for (std::size_t i = 0; i < a.robots.size(); ++i) {
      const RobotAnnotation& r = a.robots[i];
      w.begin_object();
      w.member("id", r.id);
      if (!r.tactic.empty()) w.member("tactic", r.tactic);
      if (!r.play.empty()) w.member("play", r.play);
      if (r.target) {
        w.key("target");
        point(w, *r.target, indexed(path + ".robots", i) + ".target");
      }
      w.end_object();
    }
    w.end_array();
  }
  if (a.pass_line) {
    w.key("pass_line");
    w.begin_array();
    point(w, a.pass_line->first, path + ".pass_line[0]");
    point(w, a.pass_line->second, path + ".pass_line[1]");
    w.end_array();
  }
  if (a.intercept_point) {
    w.key("intercept_point");
    point(w, *a.intercept_point, path + ".intercept_point");
  }
  if (!a.notes.empty()) {
    w.key("notes");
    w.begin_object();
    for (const auto& [key, value] : a.notes) w.member(key, value);
    w.end_object();
  }
  w.end_object();
}

// ---------------------------------------------------------------------------------------------
// Reading: every accessor names the member it looks at, so an error says exactly where.

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw TraceError("", 0, path, reason);
}

std::string json_kind(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

const Json* find(const Json& obj, std::string_view key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const Json& require(const Json& obj, std::string_view key, const std::string& path) {
  const Json* v = find(obj, key);
  if (v == nullptr) fail(join(path, key), "missing");
  return *v;
}

void expect_object(const Json& v, const std::string& path) {
  if (!v.is_object()) fail(path, "expected an object, got " + json_kind(v));
}

const Json& expect_array(const Json& v, const std::string& path) {
  if (!v.is_array()) fail(path, "expected an array, got " + json_kind(v));
  return v;
}

double read_number(const Json& v, const std::string& path) {
  if (!v.is_number()) fail(path, "expected a finite number, got " + json_kind(v));
  const double value = v.get<double>();
  if (!std::isfinite(value)) fail(path, "expected a finite number");
  return value;
}

double read_number(const Json& obj, std::string_view key, const std::string& path) {
  return read_number(require(obj, key, path), join(path, key));
}

std::uint64_t read_unsigned(const Json& v, const std::string& path, std::uint64_t max) {
  if (!v.is_number_integer()) fail(path, "expected a non-negative integer, got " + json_kind(v));
  if (v.is_number_unsigned()) {
    const auto value = v.get<std::uint64_t>();
    if (value <= max) return value;
  } else if (v.get<std::int64_t>() >= 0) {
    const auto value = static_cast<std::uint64_t>(v.get<std::int64_t>());
    if (value <= max) return value;
  }
  fail(path, "expected an integer from 0 to " + std::to_string(max) + ", got " + v.dump());
}

std::uint32_t read_robot_id(const Json& v, const std::string& path) {
  return static_cast<std::uint32_t>(read_unsigned(v, path, kMaxRobotId));
}

bool read_bool(const Json& v, const std::string& path) {
  if (!v.is_boolean()) fail(path, "expected true or false, got " + json_kind(v));
  return v.get<bool>();
}

std::string read_string(const Json& v, const std::string& path, bool allow_empty = true) {
  if (!v.is_string()) fail(path, "expected a string, got " + json_kind(v));
  std::string s = v.get<std::string>();
  if (!allow_empty && s.empty()) fail(path, "expected a non-empty string");
  return s;
}

TeamColor read_team(const Json& v, const std::string& path) {
  const std::string name = read_string(v, path);
  const auto team = team_color_from_string(name);
  if (!team) fail(path, "expected \"blue\" or \"yellow\", got \"" + name + "\"");
  return *team;
}

Vec2 read_point(const Json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2) fail(path, "expected [x, y], got " + v.dump());
  return {read_number(v[0], path + "[0]"), read_number(v[1], path + "[1]")};
}

TraceBall read_ball(const Json& v, const std::string& path) {
  expect_object(v, path);
  TraceBall b;
  b.x = read_number(v, "x", path);
  b.y = read_number(v, "y", path);
  b.z = read_number(v, "z", path);
  b.vx = read_number(v, "vx", path);
  b.vy = read_number(v, "vy", path);
  b.vz = read_number(v, "vz", path);
  return b;
}

TraceRobot read_robot(const Json& v, const std::string& path) {
  expect_object(v, path);
  TraceRobot r;
  r.team = read_team(require(v, "team", path), join(path, "team"));
  r.id = read_robot_id(require(v, "id", path), join(path, "id"));
  r.x = read_number(v, "x", path);
  r.y = read_number(v, "y", path);
  r.theta = read_number(v, "theta", path);
  r.vx = read_number(v, "vx", path);
  r.vy = read_number(v, "vy", path);
  r.omega = read_number(v, "omega", path);
  r.ball_contact = read_bool(require(v, "ball_contact", path), join(path, "ball_contact"));
  return r;
}

TraceReferee read_referee(const Json& v, const std::string& path) {
  expect_object(v, path);
  TraceReferee r;
  // Empty names mean "not known" (an SSL log without referee messages); others must be the
  // protobuf enum names.
  r.stage = read_string(require(v, "stage", path), join(path, "stage"));
  Referee::Stage stage{};
  if (!r.stage.empty() && !Referee::Stage_Parse(r.stage, &stage)) {
    fail(join(path, "stage"), "\"" + r.stage + "\" is not a Referee.Stage name");
  }
  r.command = read_string(require(v, "command", path), join(path, "command"));
  Referee::Command command{};
  if (!r.command.empty() && !Referee::Command_Parse(r.command, &command)) {
    fail(join(path, "command"), "\"" + r.command + "\" is not a Referee.Command name");
  }
  constexpr std::uint64_t kMaxScore = std::numeric_limits<std::uint32_t>::max();
  r.blue_score = static_cast<std::uint32_t>(
      read_unsigned(require(v, "blue_score", path), join(path, "blue_score"), kMaxScore));
  r.yellow_score = static_cast<std::uint32_t>(
      read_unsigned(require(v, "yellow_score", path), join(path, "yellow_score"), kMaxScore));
  if (const Json* p = find(v, "designated_position")) {
    r.designated_position = read_point(*p, join(path, "designated_position"));
  }
  if (const Json* s = find(v, "stage_time_left")) {
    r.stage_time_left = read_number(*s, join(path, "stage_time_left"));
  }
  return r;
}

TraceEvent read_event(const Json& v, const std::string& path) {
  expect_object(v, path);
  TraceEvent e;
  e.type = read_string(require(v, "type", path), join(path, "type"), false);
  e.t = read_number(v, "t", path);
  if (const Json* team = find(v, "team")) e.team = read_team(*team, join(path, "team"));
  if (const Json* id = find(v, "id")) e.id = read_robot_id(*id, join(path, "id"));
  if (const Json* speed = find(v, "speed")) e.speed = read_number(*speed, join(path, "speed"));
  if (const Json* detail = find(v, "detail")) e.detail = read_string(*detail, join(path, "detail"));
  return e;
}

Annotations read_annotations(const Json& v, const std::string& path) {
  expect_object(v, path);
  Annotations a;
  if (const Json* s = find(v, "strategy")) a.strategy = read_string(*s, join(path, "strategy"));
  if (const Json* p = find(v, "possession"))
    a.possession = read_string(*p, join(path, "possession"));
  if (const Json* robots = find(v, "robots")) {
    const std::string rpath = join(path, "robots");
    expect_array(*robots, rpath);
    for (std::size_t i = 0; i < robots->size(); ++i) {
      const Json& rj = (*robots)[i];
      const std::string ipath = indexed(rpath, i);
      expect_object(rj, ipath);
      RobotAnnotation r;
      r.id = read_robot_id(require(rj, "id", ipath), join(ipath, "id"));
      if (const Json* t = find(rj, "tactic")) r.tactic = read_string(*t, join(ipath, "tactic"));
      if (const Json* p = find(rj, "play")) r.play = read_string(*p, join(ipath, "play"));
      if (const Json* t = find(rj, "target")) r.target = read_point(*t, join(ipath, "target"));
      a.robots.push_back(std::move(r));
    }
  }
  if (const Json* line = find(v, "pass_line")) {
    const std::string lpath = join(path, "pass_line");
    if (!line->is_array() || line->size() != 2) fail(lpath, "expected [[x, y], [x, y]]");
    a.pass_line =
        std::pair{read_point((*line)[0], lpath + "[0]"), read_point((*line)[1], lpath + "[1]")};
  }
  if (const Json* p = find(v, "intercept_point")) {
    a.intercept_point = read_point(*p, join(path, "intercept_point"));
  }
  if (const Json* notes = find(v, "notes")) {
    const std::string npath = join(path, "notes");
    expect_object(*notes, npath);
    for (const auto& [key, value] : notes->items()) {
      // Notes are free-form: strings, numbers and booleans are kept as text.
      if (value.is_string()) {
        a.notes.emplace_back(key, value.get<std::string>());
      } else if (value.is_number() || value.is_boolean()) {
        if (value.is_number_float()) read_number(value, join(npath, key));
        a.notes.emplace_back(key, value.dump());
      } else {
        fail(join(npath, key), "expected a string, a number or a boolean, got " + json_kind(value));
      }
    }
  }
  return a;
}

FieldGeometry read_field(const Json& v, const std::string& path) {
  expect_object(v, path);
  Division division = Division::kB;
  if (const Json* d = find(v, "division")) {
    const std::string name = read_string(*d, join(path, "division"));
    const auto parsed = division_from_string(name);
    if (!parsed) fail(join(path, "division"), "expected \"A\" or \"B\", got \"" + name + "\"");
    division = *parsed;
  }
  // Members that are absent keep the division's preset, so a hand-written trace may say only
  // {"division": "A"}.
  FieldGeometry field = FieldGeometry::for_division(division);
  for (const FieldMember& m : kFieldMembers) {
    if (const Json* value = find(v, m.name))
      field.*m.member = read_number(*value, join(path, m.name));
  }
  if (const Json* n = find(v, "max_robots_per_team")) {
    field.max_robots_per_team = static_cast<int>(
        read_unsigned(*n, join(path, "max_robots_per_team"), kMaxRobotsPerTeamLimit));
  }
  // Sizes must be plausible and consistent (the same check as for geometry packets).
  if (const auto problem = field_geometry_problem(field)) {
    std::ostringstream value;
    value << problem->value;
    fail(join(path, problem->field), "expected " + problem->expected + ", got " + value.str());
  }
  return field;
}

bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

}  // namespace

// -----------------------------------------------------------------------------------------------

namespace {
std::string trace_error_message(const std::string& file, std::size_t line, const std::string& field,
                                const std::string& reason) {
  std::string msg;
  if (!file.empty()) msg += file + ":";
  if (line > 0) msg += std::to_string(line) + ":";
  if (!msg.empty()) msg += " ";
  if (!field.empty()) msg += field + ": ";
  return msg + reason;
}
}  // namespace

TraceError::TraceError(std::string file, std::size_t line, std::string field,
                       const std::string& reason)
    : std::runtime_error(trace_error_message(file, line, field, reason)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      reason_(reason) {}

void append_json_line(const TraceFrame& frame, const FieldGeometry* field_on_first_line,
                      std::string& out) {
  JsonWriter w(out);
  w.begin_object();
  number(w, "t", frame.t, {});
  if (field_on_first_line != nullptr) {
    w.key("field");
    write_field(w, *field_on_first_line);
  }
  if (frame.ball) {
    const TraceBall& b = *frame.ball;
    const Path path{"ball"};
    w.key("ball");
    w.begin_object();
    number(w, "x", b.x, path);
    number(w, "y", b.y, path);
    number(w, "z", b.z, path);
    number(w, "vx", b.vx, path);
    number(w, "vy", b.vy, path);
    number(w, "vz", b.vz, path);
    w.end_object();
  }
  w.key("robots");
  w.begin_array();
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const TraceRobot& r = frame.robots[i];
    const Path path{"robots", i};
    w.begin_object();
    w.member("team", to_string(r.team));
    w.member("id", r.id);
    number(w, "x", r.x, path);
    number(w, "y", r.y, path);
    number(w, "theta", r.theta, path);
    number(w, "vx", r.vx, path);
    number(w, "vy", r.vy, path);
    number(w, "omega", r.omega, path);
    w.member("ball_contact", r.ball_contact);
    w.end_object();
  }
  w.end_array();

  const TraceReferee& ref = frame.referee;
  w.key("referee");
  w.begin_object();
  w.member("stage", ref.stage);
  w.member("command", ref.command);
  w.member("blue_score", ref.blue_score);
  w.member("yellow_score", ref.yellow_score);
  if (ref.designated_position) {
    w.key("designated_position");
    point(w, *ref.designated_position, "referee.designated_position");
  }
  if (ref.stage_time_left) number(w, "stage_time_left", *ref.stage_time_left, {"referee"});
  w.end_object();

  w.key("events");
  w.begin_array();
  for (std::size_t i = 0; i < frame.events.size(); ++i) {
    const TraceEvent& e = frame.events[i];
    const Path path{"events", i};
    w.begin_object();
    w.member("type", e.type);
    number(w, "t", e.t, path);
    if (e.team) w.member("team", to_string(*e.team));
    if (e.id) w.member("id", *e.id);
    if (e.speed) number(w, "speed", *e.speed, path);
    if (!e.detail.empty()) w.member("detail", e.detail);
    w.end_object();
  }
  w.end_array();

  if (!frame.blue_annotations.empty() || !frame.yellow_annotations.empty()) {
    w.key("annotations");
    w.begin_object();
    if (!frame.blue_annotations.empty()) {
      w.key("blue");
      write_annotations(w, frame.blue_annotations, "annotations.blue");
    }
    if (!frame.yellow_annotations.empty()) {
      w.key("yellow");
      write_annotations(w, frame.yellow_annotations, "annotations.yellow");
    }
    w.end_object();
  }
  w.end_object();
}

std::string to_json_line(const TraceFrame& frame, const FieldGeometry* field_on_first_line) {
  std::string line;
  append_json_line(frame, field_on_first_line, line);
  return line;
}

TraceFrame parse_json_line(std::string_view line, std::optional<FieldGeometry>* field) {
  Json j;
  try {
    j = Json::parse(line.begin(), line.end());
  } catch (const Json::exception& e) {
    // Syntax errors and numbers out of range. nlohmann's message starts with
    // "[json.exception.parse_error.101] "; keep what follows.
    const std::string what = e.what();
    const auto pos = what.find("] ");
    fail("", "not a valid JSON object (" +
                 (pos == std::string::npos ? what : what.substr(pos + 2)) + ")");
  }
  if (!j.is_object()) fail("", "expected a JSON object, got " + json_kind(j));

  TraceFrame frame;
  frame.t = read_number(j, "t", "");
  if (const Json* f = find(j, "field")) {
    FieldGeometry g = read_field(*f, "field");
    if (field != nullptr) *field = g;
  }
  if (const Json* b = find(j, "ball")) frame.ball = read_ball(*b, "ball");
  const Json& robots = expect_array(require(j, "robots", ""), "robots");
  frame.robots.reserve(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    frame.robots.push_back(read_robot(robots[i], indexed("robots", i)));
  }
  frame.referee = read_referee(require(j, "referee", ""), "referee");
  if (const Json* events = find(j, "events")) {
    expect_array(*events, "events");
    for (std::size_t i = 0; i < events->size(); ++i) {
      frame.events.push_back(read_event((*events)[i], indexed("events", i)));
    }
  }
  if (const Json* a = find(j, "annotations")) {
    expect_object(*a, "annotations");
    if (const Json* blue = find(*a, "blue")) {
      frame.blue_annotations = read_annotations(*blue, "annotations.blue");
    }
    if (const Json* yellow = find(*a, "yellow")) {
      frame.yellow_annotations = read_annotations(*yellow, "annotations.yellow");
    }
  }
  return frame;
}

// -----------------------------------------------------------------------------------------------

TraceWriter::TraceWriter(std::ostream& out, std::optional<FieldGeometry> field)
    : out_(&out), name_("trace output"), field_(std::move(field)) {}

TraceWriter::TraceWriter(const std::string& path, std::optional<FieldGeometry> field)
    : name_(path), field_(std::move(field)) {
  try {
    file_ = std::make_unique<LineFileWriter>(path);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("cannot create trace file '" + path + "'");
  }
}

TraceWriter::~TraceWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // A destructor must not throw; callers that care call close() themselves.
  }
}

namespace {
// Lines are collected and handed to the file in blocks of about this size.
constexpr std::size_t kWriteBlockBytes = 1u << 16;
}  // namespace

void TraceWriter::write(const TraceFrame& frame) {
  const FieldGeometry* field = (lines_ == 0 && field_) ? &*field_ : nullptr;
  const std::size_t start = buffer_.size();
  try {
    append_json_line(frame, field, buffer_);
  } catch (...) {
    buffer_.resize(start);  // no half line stays behind
    throw;
  }
  buffer_.push_back('\n');
  ++lines_;
  // A stream has a buffer of its own: hand it each line at once.
  if (!file_ || buffer_.size() >= kWriteBlockBytes) write_buffer();
}

void TraceWriter::write_buffer() {
  if (buffer_.empty()) return;
  if (file_) {
    file_->write(buffer_);
  } else {
    out_->write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    if (!*out_) throw std::runtime_error("cannot write to '" + name_ + "'");
  }
  buffer_.clear();
}

void TraceWriter::flush() {
  write_buffer();
  if (out_ != nullptr) {
    out_->flush();
    if (!*out_) throw std::runtime_error("cannot write to '" + name_ + "'");
  }
}

void TraceWriter::close() {
  write_buffer();
  if (file_) {
    file_->close();
  } else if (out_ != nullptr) {
    flush();
  }
}

TraceReader::TraceReader(const std::string& path) : path_(path) {
  try {
    in_ = std::make_unique<LineFileReader>(path);
  } catch (const std::runtime_error&) {
    throw TraceError(path, 0, "", "cannot open the file");
  }
}

bool TraceReader::next(TraceFrame& frame) {
  bool too_long = false;
  for (;;) {
    bool more = false;
    try {
      more = in_->read_line(line_, kMaxTraceLineBytes, too_long);
    } catch (const std::runtime_error& e) {
      throw TraceError(path_, line_number_ + 1, "", e.what());
    }
    if (!more) return false;
    ++line_number_;
    if (too_long) {
      throw TraceError(path_, line_number_, "",
                       "line longer than " + std::to_string(kMaxTraceLineBytes) + " bytes");
    }
    if (is_blank(line_)) continue;
    try {
      frame = parse_json_line(line_, &field_);
    } catch (const TraceError& e) {
      throw TraceError(path_, line_number_, e.field(), e.reason());
    }
    return true;
  }
}

Trace read_trace(const std::string& path) {
  TraceReader reader(path);
  Trace trace;
  TraceFrame frame;
  while (reader.next(frame)) trace.frames.push_back(std::move(frame));
  trace.field = reader.field();
  return trace;
}

}  // namespace susano
