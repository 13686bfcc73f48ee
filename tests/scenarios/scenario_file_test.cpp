// Reading scenario files: good files resolve into what the runner needs; every kind of bad file
// gets one message with the file, line and column and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenarios/controller_registry.h"
#include "scenarios/file/scenario_file.h"

namespace susano::scenarios {
namespace {

const char* kGood = R"(name: "good"
time_limit: 5
division: B
seed: 7
realism { preset: "realistic" set { name: "ball_noise" value: 0.002 } }
ball { position { x: 1 y: 0.5 } velocity { x: -1 y: 0 } }
blue {
  goalkeeper: 1
  controller { name: "wall" param { name: "distance" number: 2.0 } }
  robot { id: 1 position { x: -4.3 y: 0 } }
  robot { id: 2 position { x: -2 y: 1 } orientation_deg: 90 }
}
yellow {
  robot {
    id: 3
    position { x: 2 y: 0 }
    action { hold {} }
    action { at: 1.0 kick { target { x: -4.5 y: 0 } speed: 4 } }
  }
}
expect { name: "no goal" never { goal { team: YELLOW } } }
expect { eventually { touch { by { team: BLUE id: 1 } } } }
)";

Scenario parse(const std::string& text) {
  return parse_scenario(text, "test.scenario", default_controllers());
}

/// The message a bad file gets; fails the test if it parses.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ScenarioFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << text;
  return {};
}

TEST(ScenarioFile, AGoodFileResolvesFieldRealismControllersAndScripts) {
  const Scenario s = parse(kGood);
  EXPECT_EQ(s.file.name(), "good");
  EXPECT_EQ(s.field.division, Division::kB);
  EXPECT_DOUBLE_EQ(s.realism.vision.ball_noise, 0.002);
  EXPECT_GT(s.realism.vision.missing_ball, 0.0) << "the realistic preset under the setting";
  ASSERT_NE(s.blue.controller, nullptr);
  EXPECT_EQ(s.blue.controller->name, "wall");
  ASSERT_EQ(s.blue.settings.size(), 1u);
  EXPECT_EQ(s.yellow.controller, nullptr);
  ASSERT_EQ(s.yellow.scripts.size(), 1u);
  ASSERT_EQ(s.yellow.scripts[0].actions.size(), 2u);
  EXPECT_FALSE(s.yellow.scripts[0].actions[0].at);
  EXPECT_DOUBLE_EQ(*s.yellow.scripts[0].actions[1].at, 1.0);
  EXPECT_TRUE(std::holds_alternative<KickAction>(s.yellow.scripts[0].actions[1].kind));
  ASSERT_EQ(s.expectation_lines.size(), 2u);
  EXPECT_EQ(s.expectation_lines[0], 21);
  EXPECT_FALSE(s.expected_to_fail());
}

TEST(ScenarioFile, SyntaxErrorsNameLineAndColumn) {
  const std::string e = error_of("name: \"x\"\ntime_limit: 5\nball { position { x: 1 y: 0 }\n");
  EXPECT_NE(e.find("test.scenario:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("end of the file"), std::string::npos) << e;
}

TEST(ScenarioFile, UnknownFieldsListTheKnownOnes) {
  const std::string e =
      error_of("name: \"x\"\ntime_limit: 5\nblue { robot { id: 1 positon { x: 1 y: 2 } } }\n");
  EXPECT_NE(e.find("test.scenario:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown field 'positon' in Robot"), std::string::npos) << e;
  EXPECT_NE(e.find("position"), std::string::npos) << e;
}

TEST(ScenarioFile, RobotIdOutOfRange) {
  const std::string e = error_of(
      "name: \"x\"\ntime_limit: 5\nblue {\n  robot { id: 17 position { x: 0 y: 0 } }\n}\n"
      "expect { always { ball_in { region { area: FIELD } } } }\n");
  EXPECT_NE(e.find("test.scenario:4:11: error: robot id 17 is out of range: expected 0 to 15"),
            std::string::npos)
      << e;
}

TEST(ScenarioFile, PointOutsideTheField) {
  const std::string e = error_of("name: \"x\"\ntime_limit: 5\nball { position { x: 7 y: 0 } }\n");
  EXPECT_NE(e.find("test.scenario:3:8: error: point (7, 0) is outside the field"),
            std::string::npos)
      << e;
}

TEST(ScenarioFile, NegativeTimes) {
  EXPECT_NE(error_of("name: \"x\"\ntime_limit: -3\n").find("test.scenario:2:1: error: time_limit"),
            std::string::npos);
  const std::string e = error_of(
      "name: \"x\"\ntime_limit: 5\nexpect { from: -1 always { ball_in { region { area: FIELD } } "
      "} }\n");
  EXPECT_NE(e.find(":3:10: error: from is a time and must be zero or positive"), std::string::npos)
      << e;
}

TEST(ScenarioFile, UnknownControllerAndParameters) {
  std::string e = error_of("name: \"x\"\ntime_limit: 5\nblue { controller { name: \"wal\" } }\n");
  EXPECT_NE(e.find(":3:21: error: unknown controller 'wal' (expected one of: ai, chaser, idle"),
            std::string::npos)
      << e;
  e = error_of(
      "name: \"x\"\ntime_limit: 5\nblue { controller { name: \"wall\" param { name: \"speed\" "
      "number: 1 } } }\n");
  EXPECT_NE(e.find("unknown parameter 'speed' of controller wall (parameters: max_speed"),
            std::string::npos)
      << e;
  e = error_of(
      "name: \"x\"\ntime_limit: 5\nblue { controller { name: \"wall\" param { name: "
      "\"distance\" number: 99 } } }\n");
  EXPECT_NE(e.find("wall.distance must be a number in [0.5, 20], got 99"), std::string::npos) << e;
  e = error_of(
      "name: \"x\"\ntime_limit: 5\nblue { controller { name: \"wall\" param { name: "
      "\"distance\" text: \"far\" } } }\n");
  EXPECT_NE(e.find("wall.distance must be a number, got \"far\""), std::string::npos) << e;
}

TEST(ScenarioFile, AnExpectedToFailScenarioMayNameAControllerThisBuildLacks) {
  const Scenario s = parse(
      "name: \"x\"\ntime_limit: 5\nexpected_to_fail: \"needs the AI\"\nblue { controller { "
      "name: \"ai2\" } }\nexpect { eventually { goal {} } }\n");
  EXPECT_TRUE(s.expected_to_fail());
  EXPECT_EQ(s.blue.missing_controller, "ai2");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("test.scenario:4:21: warning: unknown controller 'ai2'"),
            std::string::npos)
      << s.warnings[0];
}

TEST(ScenarioFile, RobotsReferredToMustExist) {
  const std::string e = error_of(
      "name: \"x\"\ntime_limit: 5\nblue { robot { id: 1 position { x: 0 y: 0 } } }\n"
      "expect { eventually { touch { by { team: BLUE id: 4 } } } }\n");
  EXPECT_NE(e.find("there is no robot blue 4 in this scenario (blue robots: 1)"), std::string::npos)
      << e;
}

TEST(ScenarioFile, OverlappingRobotsAndABallInsideARobot) {
  std::string e = error_of(
      "name: \"x\"\ntime_limit: 5\nblue { robot { id: 1 position { x: 0 y: 0 } } robot { id: 2 "
      "position { x: 0.1 y: 0 } } }\nexpect { eventually { goal {} } }\n");
  EXPECT_NE(e.find("robots blue 1 and blue 2 overlap"), std::string::npos) << e;
  e = error_of(
      "name: \"x\"\ntime_limit: 5\nball { position { x: 0.05 y: 0 } }\nblue { robot { id: 1 "
      "position { x: 0 y: 0 } } }\nexpect { eventually { goal {} } }\n");
  EXPECT_NE(e.find("lies inside robot blue 1"), std::string::npos) << e;
}

TEST(ScenarioFile, ScriptsBelongToTeamsWithoutAController) {
  const std::string e = error_of(
      "name: \"x\"\ntime_limit: 5\nblue { controller { name: \"chaser\" } robot { id: 1 "
      "position { x: 0 y: 0 } action { hold {} } } }\nexpect { eventually { goal {} } }\n");
  EXPECT_NE(e.find("robot actions are for a team without a controller"), std::string::npos) << e;
}

TEST(ScenarioFile, ActionTimesMustRunInOrder) {
  const std::string e = error_of(
      "name: \"x\"\ntime_limit: 5\nblue { robot { id: 1 position { x: 0 y: 0 } action { at: 2 "
      "hold {} } action { at: 1 hold {} } } }\nexpect { eventually { goal {} } }\n");
  EXPECT_NE(e.find("actions run in order"), std::string::npos) << e;
}

TEST(ScenarioFile, PlacementNeedsATargetAndGameExcludesACommand) {
  EXPECT_NE(error_of("name: \"x\"\ntime_limit: 5\nreferee { command: BALL_PLACEMENT_BLUE }\n"
                     "expect { eventually { goal {} } }\n")
                .find("a ball placement needs a `designated_position`"),
            std::string::npos);
  EXPECT_NE(error_of("name: \"x\"\ntime_limit: 5\nreferee { game: true command: STOP }\n"
                     "expect { eventually { goal {} } }\n")
                .find("a `game` starts as a match does"),
            std::string::npos);
}

TEST(ScenarioFile, ANameATimeLimitAndAnExpectationAreRequired) {
  EXPECT_NE(error_of("time_limit: 5\n").find("a scenario needs a `name`"), std::string::npos);
  EXPECT_NE(error_of("name: \"x\"\n").find("needs a `time_limit`"), std::string::npos);
  EXPECT_NE(error_of("name: \"x\"\ntime_limit: 5\n").find("at least one `expect`"),
            std::string::npos);
}

TEST(ScenarioFile, DescribeWritesAnExpectationOnOneLine) {
  const Scenario s = parse(kGood);
  EXPECT_EQ(describe(s.file.expect(1)), "eventually touch { by { team: BLUE id: 1 } }");
}

TEST(ScenarioFile, EveryShippedFileIsValid) {
  const auto files = find_scenario_files({std::string(SUSANO_SOURCE_DIR) + "/scenarios"});
  EXPECT_GE(files.size(), 20u) << "the issue asks for at least 20 scenarios";
  for (const std::string& f : files) {
    EXPECT_NO_THROW(load_scenario(f, default_controllers())) << f;
  }
}

TEST(ScenarioFile, MissingPathsAndEmptyDirectoriesAreErrors) {
  EXPECT_THROW(find_scenario_files({"/nonexistent/scenarios"}), ScenarioFileError);
  const auto dir = std::filesystem::temp_directory_path() / "susano_empty_scenario_dir";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(find_scenario_files({dir.string()}), ScenarioFileError);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(load_scenario("/nonexistent.scenario", default_controllers()), ScenarioFileError);
}

}  // namespace
}  // namespace susano::scenarios
