// Tests of `susano ball`: the JSON Lines it prints (model line, then a state every 10 ms) and
// that the simulated ball it reports follows the closed-form model of common/ball_model.h.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "tests/cli/susano_process.h"

namespace susano::cli_test {
namespace {

using nlohmann::json;

constexpr double kOutputInterval = 0.01;  // [s] between state lines
constexpr double kTimeEpsilon = 1e-6;     // [s] output time is printed with 3 decimals
constexpr double kPrintedEpsilon = 2e-5;  // [m], [m/s] states are printed with 5 decimals
constexpr double kPhysicsStep = 0.005;    // [s] SimConfig's default dt
// Issue 3: the simulated stop matches the closed form within 1%, or 2 cm / 2 steps when larger;
// the output has one line per 10 ms, so time is allowed 10 ms.
constexpr double kStopRelTolerance = 0.01;
constexpr double kStopDistanceTolerance = 0.02;  // [m]
constexpr double kStopTimeTolerance = 0.01;      // [s]
// Issue 3: first touchdown of a chip within 2% of the closed form.
constexpr double kTouchdownRelTolerance = 0.02;

// The defaults issue 2 names for erforce_field; as on the wire, decelerations are negative.
constexpr double kDefaultAccSlide = -2.79;  // [m/s^2]
constexpr double kDefaultAccRoll = -0.33;   // [m/s^2]
constexpr double kDefaultKSwitch = 0.70;
constexpr double kDefaultDampingXy = 0.6;
constexpr double kDefaultDampingZ = 0.7;

double deg_to_rad(double degree) {
  return degree * std::numbers::pi / 180.0;
}

/// One state line of `susano ball`.
struct BallLine {
  double t = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;     // [m]
  double vx = 0.0, vy = 0.0, vz = 0.0;  // [m/s]
  std::string phase;
};

/// Everything one run printed, parsed.
struct BallOutput {
  json model;  // the object under the first line's "model"
  std::vector<BallLine> lines;

  const BallLine& last() const { return lines.back(); }
  /// Horizontal distance [m] of line `i` from the kick point.
  double distance(std::size_t i) const {
    return std::hypot(lines[i].x - lines[0].x, lines[i].y - lines[0].y);
  }
};

/// Runs `susano ball ARGS...`; reports a failure (and returns nothing) when it does not exit 0
/// or prints anything but a model line followed by complete state lines.
std::optional<BallOutput> run_ball(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"ball"};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult r = run_susano(argv);
  if (r.exit_code != 0) {
    ADD_FAILURE() << "susano ball failed: " << r.describe();
    return std::nullopt;
  }
  const std::vector<json> values = parse_json_lines(r.out);
  if (values.size() < 2) {
    ADD_FAILURE() << "expected a model line and state lines, got: " << r.out;
    return std::nullopt;
  }
  BallOutput output;
  if (!values[0].is_object() || !values[0].contains("model") || !values[0]["model"].is_object()) {
    ADD_FAILURE() << "first line is not {\"model\": {...}}: " << values[0].dump();
    return std::nullopt;
  }
  output.model = values[0]["model"];
  for (std::size_t i = 1; i < values.size(); ++i) {
    const json& v = values[i];
    if (v.is_discarded()) {
      ADD_FAILURE() << "line " << i + 1 << " is not JSON";
      return std::nullopt;
    }
    for (const char* key : {"t", "x", "y", "z", "vx", "vy", "vz"}) {
      if (!v.contains(key) || !v[key].is_number()) {
        ADD_FAILURE() << "line " << i + 1 << " has no number \"" << key << "\": " << v.dump();
        return std::nullopt;
      }
    }
    if (!v.contains("phase") || !v["phase"].is_string()) {
      ADD_FAILURE() << "line " << i + 1 << " has no string \"phase\": " << v.dump();
      return std::nullopt;
    }
    output.lines.push_back(
        {v["t"], v["x"], v["y"], v["z"], v["vx"], v["vy"], v["vz"], v["phase"].get<std::string>()});
  }
  return output;
}

/// The phases in the order they occur, each run of equal phases once.
std::vector<std::string> phase_sequence(const BallOutput& output) {
  std::vector<std::string> phases;
  for (const BallLine& line : output.lines) {
    if (phases.empty() || phases.back() != line.phase) phases.push_back(line.phase);
  }
  return phases;
}

void expect_model_line(const json& model, const BallModelParams& params) {
  EXPECT_EQ(model.value("name", ""), params.name);
  EXPECT_DOUBLE_EQ(model.value("acc_slide", 0.0), -params.straight.acc_slide);
  EXPECT_DOUBLE_EQ(model.value("acc_roll", 0.0), -params.straight.acc_roll);
  EXPECT_DOUBLE_EQ(model.value("k_switch", 0.0), params.straight.k_switch);
  EXPECT_DOUBLE_EQ(model.value("damping_xy_first_hop", 0.0), params.chip.damping_xy_first_hop);
  EXPECT_DOUBLE_EQ(model.value("damping_xy_other_hops", 0.0), params.chip.damping_xy_other_hops);
  EXPECT_DOUBLE_EQ(model.value("damping_z", 0.0), params.chip.damping_z);
}

/// The stop of a straight kick at `speed` agrees with the closed form of `params`.
void expect_stop_matches_model(const BallOutput& output, double speed,
                               const BallModelParams& params) {
  const BallModel model(params);
  ASSERT_EQ(output.last().phase, "stopped");
  const double distance = output.distance(output.lines.size() - 1);
  const double expected_distance = model.stop_distance(speed);
  EXPECT_NEAR(distance, expected_distance,
              std::max(kStopRelTolerance * expected_distance, kStopDistanceTolerance));
  const double expected_time = model.stop_time(speed);
  EXPECT_NEAR(output.last().t, expected_time,
              std::max(kStopRelTolerance * expected_time, kStopTimeTolerance));
}

TEST(BallCommand, FirstLineIsTheDefaultModel) {
  const auto output = run_ball({"--speed", "2"});
  ASSERT_TRUE(output);
  const json& m = output->model;
  EXPECT_EQ(m.value("name", ""), "erforce_field");
  EXPECT_DOUBLE_EQ(m.value("acc_slide", 0.0), kDefaultAccSlide);
  EXPECT_DOUBLE_EQ(m.value("acc_roll", 0.0), kDefaultAccRoll);
  EXPECT_DOUBLE_EQ(m.value("k_switch", 0.0), kDefaultKSwitch);
  EXPECT_DOUBLE_EQ(m.value("damping_xy_first_hop", 0.0), kDefaultDampingXy);
  EXPECT_DOUBLE_EQ(m.value("damping_xy_other_hops", 0.0), kDefaultDampingXy);
  EXPECT_DOUBLE_EQ(m.value("damping_z", 0.0), kDefaultDampingZ);
  expect_model_line(m, ball_presets::erforce_field());
}

TEST(BallCommand, StateLinesEvery10msFromTheKick) {
  const double speed = 2.0;
  const auto output = run_ball({"--speed", "2"});
  ASSERT_TRUE(output);
  const BallLine& first = output->lines.front();
  EXPECT_NEAR(first.t, 0.0, kTimeEpsilon);
  EXPECT_NEAR(first.x, 0.0, kPrintedEpsilon);
  EXPECT_NEAR(first.y, 0.0, kPrintedEpsilon);
  EXPECT_NEAR(first.z, 0.0, kPrintedEpsilon);
  EXPECT_NEAR(first.vx, speed, kPrintedEpsilon);
  EXPECT_NEAR(first.vy, 0.0, kPrintedEpsilon);
  EXPECT_NEAR(first.vz, 0.0, kPrintedEpsilon);
  EXPECT_EQ(first.phase, "sliding");
  for (std::size_t i = 1; i < output->lines.size(); ++i) {
    const double dt = output->lines[i].t - output->lines[i - 1].t;
    const bool last = i + 1 == output->lines.size();
    if (last) {
      // The line of the stop comes at the step it happens, at most one interval later.
      EXPECT_GT(dt, 0.0);
      EXPECT_LE(dt, kOutputInterval + kTimeEpsilon);
    } else {
      ASSERT_NEAR(dt, kOutputInterval, kTimeEpsilon) << "between lines " << i << " and " << i + 1;
    }
  }
}

TEST(BallCommand, PhasesGoSlidingRollingStopped) {
  const auto output = run_ball({"--speed", "2"});
  ASSERT_TRUE(output);
  EXPECT_EQ(phase_sequence(*output), (std::vector<std::string>{"sliding", "rolling", "stopped"}));
  // The switch to rolling is where the closed form puts it, within one output interval. The
  // simulator labels a step by the speed it started with, so the label may lag one physics step.
  const BallModel model;
  const auto rolling = std::find_if(output->lines.begin(), output->lines.end(),
                                    [](const BallLine& l) { return l.phase == "rolling"; });
  ASSERT_NE(rolling, output->lines.end());
  EXPECT_GE(rolling->t, model.slide_duration(2.0));
  EXPECT_LE(rolling->t, model.slide_duration(2.0) + kOutputInterval + kPhysicsStep + kTimeEpsilon);
  // A ball on the ground stays on the ground and keeps its line.
  for (const BallLine& line : output->lines) {
    EXPECT_NEAR(line.z, 0.0, kPrintedEpsilon);
    EXPECT_NEAR(line.y, 0.0, kPrintedEpsilon);
  }
  EXPECT_NEAR(output->last().vx, 0.0, kPrintedEpsilon);
}

class StraightKick : public ::testing::TestWithParam<double> {};

TEST_P(StraightKick, StopDistanceAndTimeMatchClosedForm) {
  const double speed = GetParam();
  const auto output = run_ball({"--speed", std::to_string(speed)});
  ASSERT_TRUE(output);
  expect_stop_matches_model(*output, speed, ball_presets::erforce_field());
}

// The five speeds of issue 3; each run takes milliseconds.
INSTANTIATE_TEST_SUITE_P(BallCommand, StraightKick, ::testing::Values(0.5, 1.0, 1.5, 2.0, 2.5),
                         [](const auto& info) {
                           return "Speed" + std::to_string(std::lround(info.param * 10)) + "dm_s";
                         });

TEST(BallCommand, Direction90MovesAlongPlusY) {
  const auto output = run_ball({"--speed", "2", "--direction", "90"});
  ASSERT_TRUE(output);
  for (std::size_t i = 1; i < output->lines.size(); ++i) {
    const BallLine& line = output->lines[i];
    EXPECT_NEAR(line.x, 0.0, kPrintedEpsilon) << "t " << line.t;
    EXPECT_NEAR(line.vx, 0.0, kPrintedEpsilon) << "t " << line.t;
    EXPECT_GE(line.y, output->lines[i - 1].y) << "t " << line.t;
  }
  EXPECT_GT(output->last().y, 0.0);
  expect_stop_matches_model(*output, 2.0, ball_presets::erforce_field());
}

TEST(BallCommand, TheMaximumSpeedIsAcceptedInEveryDirection) {
  // 20 m/s is the largest speed --speed takes; split into components the simulator must not find
  // it a rounding error above its limit of 20 (it once refused --speed 20 --direction 20).
  for (const char* direction : {"20", "45", "-135"}) {
    for (const char* angle : {"0", "30"}) {
      const auto output = run_ball(
          {"--speed", "20", "--direction", direction, "--angle", angle, "--duration", "0.02"});
      ASSERT_TRUE(output) << "--direction " << direction << " --angle " << angle;
      EXPECT_GE(output->lines.size(), 2u);
    }
  }
}

TEST(BallCommand, FromAndDiagonalDirection) {
  const double direction = deg_to_rad(-135.0);
  const auto output = run_ball({"--speed", "1.5", "--direction", "-135", "--from", "-1.5,0.25"});
  ASSERT_TRUE(output);
  EXPECT_NEAR(output->lines.front().x, -1.5, kPrintedEpsilon);
  EXPECT_NEAR(output->lines.front().y, 0.25, kPrintedEpsilon);
  const BallLine& end = output->last();
  const double d = output->distance(output->lines.size() - 1);
  // The ball ends on the kick's line, on the side it was kicked to.
  EXPECT_NEAR(end.x, -1.5 + d * std::cos(direction), kStopDistanceTolerance);
  EXPECT_NEAR(end.y, 0.25 + d * std::sin(direction), kStopDistanceTolerance);
  expect_stop_matches_model(*output, 1.5, ball_presets::erforce_field());
}

TEST(BallCommand, ChipFliesAndTouchesDownWhereTheModelSays) {
  const double speed = 2.0;
  const double angle = deg_to_rad(45.0);
  const BallModel model;
  const auto output = run_ball({"--speed", "2", "--angle", "45"});
  ASSERT_TRUE(output);
  const std::vector<BallLine>& lines = output->lines;
  EXPECT_NEAR(lines.front().vz, speed * std::sin(angle), kPrintedEpsilon);
  EXPECT_NEAR(lines.front().vx, speed * std::cos(angle), kPrintedEpsilon);

  const auto flying = std::count_if(lines.begin(), lines.end(), [](const BallLine& l) {
    return l.phase == "flying" && l.z > 0.0;
  });
  EXPECT_GT(flying, 0) << "no flying line with z > 0";
  for (const BallLine& line : lines) EXPECT_GE(line.z, 0.0) << "below the ground at t " << line.t;
  const std::vector<std::string> phases = phase_sequence(*output);
  ASSERT_GE(phases.size(), 2u);
  EXPECT_EQ(phases.front(), "flying");  // from the kick on
  EXPECT_EQ(phases.back(), "stopped");

  // The first touchdown lies between the last descending line of the first flight and the next
  // line; extrapolate the ballistic arc from the former, so 10 ms lines still give centimetres.
  std::size_t descending = 0;
  for (std::size_t i = 1; i + 1 < lines.size(); ++i) {
    if (lines[i].phase == "flying" && lines[i].vz < 0.0 &&
        (lines[i + 1].vz >= 0.0 || lines[i + 1].phase != "flying")) {
      descending = i;
      break;
    }
  }
  ASSERT_GT(descending, 0u) << "the chip never came down";
  const BallLine& before = lines[descending];
  const double g = model.params().gravity;
  const double fall = (before.vz + std::sqrt(before.vz * before.vz + 2.0 * g * before.z)) / g;
  const double touchdown = output->distance(descending) + std::hypot(before.vx, before.vy) * fall;
  const double expected = model.chip_first_touchdown(speed, angle);
  EXPECT_NEAR(touchdown, expected, kTouchdownRelTolerance * expected);
  EXPECT_NEAR(before.t + fall, model.chip_hops(speed, angle).front().t_touchdown, kOutputInterval);
}

TEST(BallCommand, TigersModelIsPrintedAndUsed) {
  const auto output = run_ball({"--speed", "2", "--model", "tigers"});
  ASSERT_TRUE(output);
  expect_model_line(output->model, ball_presets::tigers());
  expect_stop_matches_model(*output, 2.0, ball_presets::tigers());
}

TEST(BallCommand, ErforceSimModelIsPrinted) {
  const auto output = run_ball({"--speed", "1", "--model", "erforce_sim"});
  ASSERT_TRUE(output);
  expect_model_line(output->model, ball_presets::erforce_sim());
}

TEST(BallCommand, DurationEndsTheOutput) {
  constexpr double kDuration = 0.5;  // [s] well before a 2 m/s kick stops (4.4 s)
  const auto output = run_ball({"--speed", "2", "--duration", "0.5"});
  ASSERT_TRUE(output);
  EXPECT_NEAR(output->last().t, kDuration, kTimeEpsilon);
  EXPECT_EQ(output->last().phase, "rolling");
  // t = 0, 0.01, ..., 0.5
  EXPECT_EQ(output->lines.size(),
            static_cast<std::size_t>(std::lround(kDuration / kOutputInterval)) + 1);
  // Cut short or not, the ball is where the closed form puts it.
  const BallModel model;
  EXPECT_NEAR(output->last().x, model.state_at(2.0, kDuration).distance, kStopDistanceTolerance);
}

TEST(BallCommand, ZeroSpeedIsAStoppedBall) {
  const auto output = run_ball({"--speed", "0"});
  ASSERT_TRUE(output);
  EXPECT_EQ(output->last().phase, "stopped");
  EXPECT_LE(output->last().t, kOutputInterval + kTimeEpsilon);
  EXPECT_NEAR(output->distance(output->lines.size() - 1), 0.0, kPrintedEpsilon);
}

TEST(BallCommand, HardKickStaysInsideTheWallsAndSlidesAgainAfterTheImpact) {
  // 6.5 m/s (the kicker's maximum) slides 3.9 m and rolls about 13 m; kicked across Division B
  // from one touch line (away from the goals) it rolls into the far wall and comes back.
  const FieldGeometry b = FieldGeometry::division_b();
  const std::string from = "0," + std::to_string(-b.half_width());
  const auto output =
      run_ball({"--speed", "6.5", "--division", "B", "--direction", "90", "--from", from});
  ASSERT_TRUE(output);
  for (const BallLine& line : output->lines) {
    ASSERT_LE(std::abs(line.y), b.carpet_half_width()) << "through the wall at t " << line.t;
  }
  const auto bounce = std::find_if(output->lines.begin(), output->lines.end(),
                                   [](const BallLine& l) { return l.vy < 0.0; });
  ASSERT_NE(bounce, output->lines.end()) << "the ball never came back from the wall";
  // Every impact starts a new sliding phase (issue 3).
  const auto rolling = std::find_if(output->lines.begin(), output->lines.end(),
                                    [](const BallLine& l) { return l.phase == "rolling"; });
  EXPECT_LT(rolling, bounce);
  EXPECT_EQ(bounce->phase, "sliding") << "t " << bounce->t;
  EXPECT_EQ(output->last().phase, "stopped");
}

}  // namespace
}  // namespace susano::cli_test
