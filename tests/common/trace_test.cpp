// Trace JSON Lines: round trips, the field on the first line only, and errors that name the
// file, the line and the member.
#include "common/trace.h"
#include "common/geometry.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace susano {
namespace {

TraceFrame full_frame() {
  TraceFrame f;
  f.t = 12.345678901234567;
  f.ball = TraceBall{0.1 + 0.2, -1.25, 0.05, 3.5, -0.5, 1.0};
  f.robots.push_back({TeamColor::kBlue, 3, 1.0, 2.0, 0.5, 0.1, 0.2, 0.3, true});
  f.robots.push_back({TeamColor::kYellow, 15, -4.0, -2.5, -3.0, 0.0, 0.0, 0.0, false});
  f.referee.stage = "NORMAL_FIRST_HALF";
  f.referee.command = "BALL_PLACEMENT_BLUE";
  f.referee.blue_score = 2;
  f.referee.yellow_score = 1;
  f.referee.designated_position = Vec2(1.5, -2.0);
  f.referee.stage_time_left = 123.5;
  f.events.push_back({"kick", 12.3, TeamColor::kBlue, 3u, 5.5, ""});
  f.events.push_back(
      {"foul", 12.31, TeamColor::kYellow, std::nullopt, std::nullopt, "BOT_CRASH_UNIQUE"});
  f.events.push_back({"command", 12.32, std::nullopt, std::nullopt, std::nullopt, "STOP"});
  Annotations& a = f.blue_annotations;
  a.strategy = "PassShoot";
  a.possession = "friend";
  a.robots.push_back({3, "SendPass", "Pass_kick", Vec2(2.0, 1.0)});
  a.robots.push_back({4, "ReceiveBall", "", std::nullopt});
  a.pass_line = std::pair{Vec2(1.0, 2.0), Vec2(3.0, -1.0)};
  a.intercept_point = Vec2(2.5, 0.25);
  a.notes = {{"zeta", "last"}, {"alpha", "first?"}};
  f.yellow_annotations.strategy = "Man2Man";
  return f;
}

void expect_same(const Annotations& a, const Annotations& b) {
  EXPECT_EQ(a.strategy, b.strategy);
  EXPECT_EQ(a.possession, b.possession);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].id, b.robots[i].id);
    EXPECT_EQ(a.robots[i].tactic, b.robots[i].tactic);
    EXPECT_EQ(a.robots[i].play, b.robots[i].play);
    EXPECT_EQ(a.robots[i].target, b.robots[i].target);
  }
  EXPECT_EQ(a.pass_line, b.pass_line);
  EXPECT_EQ(a.intercept_point, b.intercept_point);
  EXPECT_EQ(a.notes, b.notes);
}

void expect_same(const TraceFrame& a, const TraceFrame& b) {
  EXPECT_EQ(a.t, b.t);
  ASSERT_EQ(a.ball.has_value(), b.ball.has_value());
  if (a.ball) {
    EXPECT_EQ(a.ball->x, b.ball->x);
    EXPECT_EQ(a.ball->y, b.ball->y);
    EXPECT_EQ(a.ball->z, b.ball->z);
    EXPECT_EQ(a.ball->vx, b.ball->vx);
    EXPECT_EQ(a.ball->vy, b.ball->vy);
    EXPECT_EQ(a.ball->vz, b.ball->vz);
  }
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const TraceRobot& r = a.robots[i];
    const TraceRobot& s = b.robots[i];
    EXPECT_EQ(r.team, s.team);
    EXPECT_EQ(r.id, s.id);
    EXPECT_EQ(r.x, s.x);
    EXPECT_EQ(r.y, s.y);
    EXPECT_EQ(r.theta, s.theta);
    EXPECT_EQ(r.vx, s.vx);
    EXPECT_EQ(r.vy, s.vy);
    EXPECT_EQ(r.omega, s.omega);
    EXPECT_EQ(r.ball_contact, s.ball_contact);
  }
  EXPECT_EQ(a.referee.stage, b.referee.stage);
  EXPECT_EQ(a.referee.command, b.referee.command);
  EXPECT_EQ(a.referee.blue_score, b.referee.blue_score);
  EXPECT_EQ(a.referee.yellow_score, b.referee.yellow_score);
  EXPECT_EQ(a.referee.designated_position, b.referee.designated_position);
  EXPECT_EQ(a.referee.stage_time_left, b.referee.stage_time_left);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].type, b.events[i].type);
    EXPECT_EQ(a.events[i].t, b.events[i].t);
    EXPECT_EQ(a.events[i].team, b.events[i].team);
    EXPECT_EQ(a.events[i].id, b.events[i].id);
    EXPECT_EQ(a.events[i].speed, b.events[i].speed);
    EXPECT_EQ(a.events[i].detail, b.events[i].detail);
  }
  expect_same(a.blue_annotations, b.blue_annotations);
  expect_same(a.yellow_annotations, b.yellow_annotations);
}

// A scratch file in the test's temporary directory, removed at the end of the test.
class TempFile {
 public:
  explicit TempFile(const std::string& name)
      : path_((std::filesystem::temp_directory_path() /
               ("susano_trace_test_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {}
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }
  void write(const std::string& text) const { std::ofstream(path_, std::ios::binary) << text; }

 private:
  std::string path_;
};

std::string valid_line() {
  return to_json_line(full_frame(), nullptr);
}

// Parses `line` and returns the error's member path; fails the test if it parses.
std::string error_field(const std::string& line) {
  try {
    parse_json_line(line);
  } catch (const TraceError& e) {
    return e.field();
  }
  ADD_FAILURE() << "parsed without error: " << line;
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

TEST(Trace, RoundTripOfEveryMemberIsExact) {
  const TraceFrame frame = full_frame();
  const std::string line = to_json_line(frame, nullptr);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  expect_same(frame, parse_json_line(line));
}

TEST(Trace, RoundTripOfAnEmptyFrame) {
  TraceFrame frame;
  const std::string line = to_json_line(frame, nullptr);
  EXPECT_EQ(line.find("annotations"), std::string::npos);
  EXPECT_EQ(line.find("ball"), std::string::npos);
  expect_same(frame, parse_json_line(line));
}

TEST(Trace, MembersAreNamedAsDocumented) {
  const std::string line = valid_line();
  for (const char* key : {"\"t\":",
                          "\"ball\":{\"x\":",
                          "\"robots\":[{\"team\":\"blue\",\"id\":3",
                          "\"theta\":",
                          "\"omega\":",
                          "\"ball_contact\":true",
                          "\"stage\":\"NORMAL_FIRST_HALF\"",
                          "\"command\":\"BALL_PLACEMENT_BLUE\"",
                          "\"blue_score\":2",
                          "\"yellow_score\":1",
                          "\"designated_position\":[1.5,-2.0]",
                          "\"stage_time_left\":123.5",
                          "\"type\":\"kick\"",
                          "\"speed\":5.5",
                          "\"detail\":\"BOT_CRASH_UNIQUE\"",
                          "\"annotations\":{\"blue\":{\"strategy\":\"PassShoot\"",
                          "\"possession\":\"friend\"",
                          "\"tactic\":\"SendPass\"",
                          "\"target\":[2.0,1.0]",
                          "\"pass_line\":[[1.0,2.0],[3.0,-1.0]]",
                          "\"intercept_point\":[2.5,0.25]",
                          "\"notes\":{\"zeta\":\"last\",\"alpha\":\"first?\"}",
                          "\"yellow\":{\"strategy\":\"Man2Man\"}"}) {
    EXPECT_NE(line.find(key), std::string::npos) << key << " in " << line;
  }
  // Empty members are omitted: robot 4 has no play and no target.
  EXPECT_NE(line.find("{\"id\":4,\"tactic\":\"ReceiveBall\"}"), std::string::npos) << line;
}

TEST(Trace, WriterPutsTheFieldOnTheFirstLineOnly) {
  std::ostringstream out;
  TraceWriter writer(out, FieldGeometry::division_a());
  TraceFrame frame = full_frame();
  writer.write(frame);
  frame.t += 0.015;
  writer.write(frame);
  EXPECT_EQ(writer.lines_written(), 2u);

  std::istringstream in(out.str());
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_NE(first.find("\"field\":{\"division\":\"A\",\"field_length\":12.0"), std::string::npos)
      << first;
  EXPECT_EQ(second.find("\"field\""), std::string::npos);
}

TEST(Trace, FileRoundTripKeepsTheField) {
  TempFile file("roundtrip.jsonl");
  FieldGeometry field = FieldGeometry::division_a();
  field.field_length = 11.5;  // a venue that differs from the preset
  {
    TraceWriter writer(file.path(), field);
    for (int i = 0; i < 3; ++i) {
      TraceFrame frame = full_frame();
      frame.t = i * 0.015;
      writer.write(frame);
    }
  }
  const Trace trace = read_trace(file.path());
  ASSERT_TRUE(trace.field);
  EXPECT_EQ(trace.field->division, Division::kA);
  EXPECT_EQ(trace.field->field_length, 11.5);
  EXPECT_EQ(trace.field->defense_area_width, field.defense_area_width);
  EXPECT_EQ(trace.field->max_robots_per_team, field.max_robots_per_team);
  ASSERT_EQ(trace.frames.size(), 3u);
  EXPECT_EQ(trace.frames[2].t, 2 * 0.015);
  TraceFrame expected = full_frame();
  expected.t = trace.frames[1].t;
  expect_same(expected, trace.frames[1]);
}

TEST(Trace, FieldOfEveryMemberRoundTrips) {
  // Every member differs from both presets, so a member missing from the writer or the reader
  // (the preset would fill it in) fails the equality.
  FieldGeometry field = FieldGeometry::division_a();
  field.field_length = 11.9;
  field.field_width = 8.9;
  field.boundary_width = 0.31;
  field.boundary_width_goal_line = 0.59;
  field.goal_width = 1.79;
  field.goal_depth = 0.179;
  field.goal_height = 0.159;
  field.goal_wall_thickness = 0.021;
  field.defense_area_depth = 1.79;
  field.defense_area_width = 3.59;
  field.goal_center_to_penalty_mark = 7.9;
  field.center_circle_radius = 0.49;
  field.line_thickness = 0.011;
  field.ball_radius = 0.0214;
  field.max_robot_radius = 0.089;
  field.max_robots_per_team = 10;
  std::optional<FieldGeometry> read;
  parse_json_line(to_json_line(TraceFrame{}, &field), &read);
  ASSERT_TRUE(read);
  EXPECT_TRUE(*read == field);
}

TEST(Trace, PartialFieldTakesTheDivisionPreset) {
  std::optional<FieldGeometry> field;
  parse_json_line(
      R"({"t":0,"field":{"division":"A","goal_width":2.0},"robots":[],)"
      R"("referee":{"stage":"NORMAL_FIRST_HALF","command":"HALT","blue_score":0,"yellow_score":0}})",
      &field);
  ASSERT_TRUE(field);
  EXPECT_EQ(field->division, Division::kA);
  EXPECT_EQ(field->goal_width, 2.0);
  EXPECT_EQ(field->field_length, FieldGeometry::division_a().field_length);
}

TEST(Trace, BlankLinesAndCrLfAreAccepted) {
  TempFile file("blank.jsonl");
  file.write("\n" + valid_line() + "\r\n\n  \n" + valid_line() + "\n");
  TraceReader reader(file.path());
  TraceFrame frame;
  ASSERT_TRUE(reader.next(frame));
  EXPECT_EQ(reader.line_number(), 2u);
  ASSERT_TRUE(reader.next(frame));
  EXPECT_EQ(reader.line_number(), 5u);
  EXPECT_FALSE(reader.next(frame));
}

TEST(Trace, ErrorsNameTheMember) {
  const std::string line = valid_line();
  EXPECT_EQ(error_field(replace(line, "\"t\":12.345678901234567,", "")), "t");
  EXPECT_EQ(error_field(replace(line, "\"theta\":0.5", "\"theta\":\"east\"")), "robots[0].theta");
  EXPECT_EQ(error_field(replace(line, "\"theta\":-3.0", "\"theta\":null")), "robots[1].theta");
  EXPECT_EQ(error_field(replace(line, ",\"vz\":1.0", "")), "ball.vz");
  EXPECT_EQ(error_field(replace(line, "\"team\":\"blue\"", "\"team\":\"green\"")),
            "robots[0].team");
  EXPECT_EQ(error_field(replace(line, "\"id\":15", "\"id\":16")), "robots[1].id");
  EXPECT_EQ(error_field(replace(line, "\"id\":15", "\"id\":-1")), "robots[1].id");
  EXPECT_EQ(error_field(replace(line, "\"id\":15", "\"id\":1.5")), "robots[1].id");
  EXPECT_EQ(error_field(replace(line, "\"ball_contact\":true", "\"ball_contact\":1")),
            "robots[0].ball_contact");
  EXPECT_EQ(error_field(replace(line, "\"command\":\"BALL_PLACEMENT_BLUE\",", "")),
            "referee.command");
  EXPECT_EQ(error_field(replace(line, "\"BALL_PLACEMENT_BLUE\"", "\"STOPP\"")), "referee.command");
  EXPECT_EQ(error_field(replace(line, "\"NORMAL_FIRST_HALF\"", "\"FIRST_HALF\"")), "referee.stage");
  EXPECT_EQ(error_field(replace(line, "\"blue_score\":2", "\"blue_score\":-2")),
            "referee.blue_score");
  EXPECT_EQ(error_field(replace(line, "[1.5,-2.0]", "[1.5]")), "referee.designated_position");
  EXPECT_EQ(error_field(replace(line, "\"speed\":5.5", "\"speed\":\"fast\"")), "events[0].speed");
  EXPECT_EQ(error_field(replace(line, "\"type\":\"kick\"", "\"type\":\"\"")), "events[0].type");
  EXPECT_EQ(error_field(replace(line, "\"target\":[2.0,1.0]", "\"target\":[2.0,\"x\"]")),
            "annotations.blue.robots[0].target[1]");
  EXPECT_EQ(error_field(replace(line, "\"zeta\":\"last\"", "\"zeta\":[1]")),
            "annotations.blue.notes.zeta");
  EXPECT_EQ(error_field(replace(line, "\"robots\":[{", "\"robots\":{\"a\":[{") + "}"), "robots");
  EXPECT_EQ(error_field(replace(line, "\"t\":12.345678901234567",
                                "\"t\":1,\"field\":{\"division\":\"C\"}")),
            "field.division");
  EXPECT_EQ(error_field(
                replace(line, "\"t\":12.345678901234567", "\"t\":1,\"field\":{\"goal_width\":-1}")),
            "field.goal_width");
}

TEST(Trace, ErrorsNameTheFileAndTheLine) {
  TempFile file("bad.jsonl");
  file.write(valid_line() + "\n" + valid_line() + "\n" +
             replace(valid_line(), "\"x\":1.0", "\"x\":true") + "\n");
  TraceReader reader(file.path());
  TraceFrame frame;
  ASSERT_TRUE(reader.next(frame));
  ASSERT_TRUE(reader.next(frame));
  try {
    reader.next(frame);
    FAIL() << "the third line is bad";
  } catch (const TraceError& e) {
    EXPECT_EQ(e.file(), file.path());
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.field(), "robots[0].x");
    const std::string what = e.what();
    EXPECT_NE(what.find(file.path() + ":3: robots[0].x: expected a finite number"),
              std::string::npos)
        << what;
  }
}

TEST(Trace, NotJsonIsAnErrorOfTheLine) {
  TempFile file("garbage.jsonl");
  file.write(valid_line() + "\n{\"t\": 1,,}\n");
  try {
    read_trace(file.path());
    FAIL();
  } catch (const TraceError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_TRUE(e.field().empty());
    EXPECT_NE(std::string(e.what()).find("not a valid JSON object"), std::string::npos);
  }
  EXPECT_THROW(parse_json_line("[1,2,3]"), TraceError);
  // JSON has no NaN or infinity; a number too large for a double is an error too.
  try {
    parse_json_line(replace(valid_line(), "\"vz\":1.0", "\"vz\":1e999"));
    FAIL();
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("number overflow"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_json_line(replace(valid_line(), "\"vz\":1.0", "\"vz\":NaN")), TraceError);
  EXPECT_THROW(parse_json_line("\"t\""), TraceError);
}

TEST(Trace, MissingFileIsAnErrorNamingIt) {
  try {
    TraceReader reader("/nonexistent/dir/trace.jsonl");
    FAIL();
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/trace.jsonl"), std::string::npos);
  }
}

TEST(Trace, EveryPrefixOfALineIsHandled) {
  // Truncated lines (a crashed writer) and deep nesting give errors, never a crash.
  const std::string line = valid_line();
  for (std::size_t n = 0; n < line.size(); ++n) {
    EXPECT_THROW(parse_json_line(line.substr(0, n)), TraceError) << n;
  }
  EXPECT_THROW(parse_json_line(std::string(100000, '[') + std::string(100000, ']')), TraceError);
}

TEST(Trace, WriterRejectsNonFiniteNumbers) {
  TraceFrame frame = full_frame();
  frame.robots[1].vy = std::numeric_limits<double>::quiet_NaN();
  try {
    to_json_line(frame, nullptr);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robots[1].vy"), std::string::npos) << e.what();
  }
  frame = full_frame();
  frame.blue_annotations.intercept_point = Vec2(INFINITY, 0.0);
  EXPECT_THROW(to_json_line(frame, nullptr), std::invalid_argument);
}

TEST(Trace, WriterToAnUnwritablePathNamesIt) {
  try {
    TraceWriter writer("/nonexistent/dir/out.jsonl", std::nullopt);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/out.jsonl"), std::string::npos);
  }
}

// ---- gzip-compressed traces ---------------------------------------------------------------------

TEST(Trace, GzipNameWritesACompressedFileThatReadsBack) {
  TempFile file("roundtrip.jsonl.gz");
  {
    TraceWriter writer(file.path(), FieldGeometry::division_b());
    for (int i = 0; i < 200; ++i) {
      TraceFrame frame = full_frame();
      frame.t = i * 0.015;
      writer.write(frame);
    }
  }
  std::ifstream raw(file.path(), std::ios::binary);
  unsigned char magic[2] = {0, 0};
  raw.read(reinterpret_cast<char*>(magic), 2);
  EXPECT_EQ(magic[0], 0x1f);  // gzip's magic number (RFC 1952)
  EXPECT_EQ(magic[1], 0x8b);

  const Trace trace = read_trace(file.path());
  ASSERT_TRUE(trace.field);
  EXPECT_EQ(trace.field->division, Division::kB);
  ASSERT_EQ(trace.frames.size(), 200u);
  TraceFrame expected = full_frame();
  expected.t = 199 * 0.015;
  expect_same(expected, trace.frames[199]);
  // Compressed it is several times smaller than the same lines in a plain file.
  EXPECT_LT(std::filesystem::file_size(file.path()) * 4, 200 * valid_line().size());
}

TEST(Trace, PlainFileIsReadWhateverItsName) {
  TempFile file("plain_named.jsonl.gz");
  file.write(valid_line() + "\n");
  const Trace trace = read_trace(file.path());
  ASSERT_EQ(trace.frames.size(), 1u);
  expect_same(full_frame(), trace.frames[0]);
}

TEST(Trace, TruncatedGzipFileIsAnErrorNamingTheFile) {
  TempFile file("cut.jsonl.gz");
  {
    TraceWriter writer(file.path(), std::nullopt);
    for (int i = 0; i < 500; ++i) writer.write(full_frame());
  }
  const auto size = std::filesystem::file_size(file.path());
  std::filesystem::resize_file(file.path(), size / 2);
  try {
    read_trace(file.path());
    FAIL() << "a cut-off compressed trace was read";
  } catch (const TraceError& e) {
    EXPECT_EQ(e.file(), file.path());
    EXPECT_GT(e.line(), 0u);
  }
}

TEST(Trace, WriterLeavesNoHalfLineWhenANumberIsNotFinite) {
  std::ostringstream out;
  {
    TraceWriter writer(out, std::nullopt);
    writer.write(full_frame());
    TraceFrame bad = full_frame();
    bad.robots[1].vx = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(writer.write(bad), std::invalid_argument);
    writer.write(full_frame());
    writer.flush();
  }
  std::istringstream in(out.str());
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    EXPECT_NO_THROW(parse_json_line(line)) << line;
    ++lines;
  }
  EXPECT_EQ(lines, 2);
}

TEST(Trace, NonFiniteNumberNamesItsMember) {
  TraceFrame frame = full_frame();
  frame.robots[1].omega = std::numeric_limits<double>::infinity();
  try {
    to_json_line(frame, nullptr);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robots[1].omega"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace susano
