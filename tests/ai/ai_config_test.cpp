// The AI's parameter files: the shipped example is the defaults, values land in AiParams, and
// every error names the file, line, column and field.
#include <gtest/gtest.h>

#include <string>

#include "ai/ai_config.h"

namespace susano::ai {
namespace {

TEST(AiConfig, TheShippedExampleIsTheDefaults) {
  const AiParams p = load_ai_config(std::string(SUSANO_SOURCE_DIR) + "/configs/ai_default.txt");
  const AiParams d;
  EXPECT_EQ(p.possession.alpha, d.possession.alpha);
  EXPECT_EQ(p.possession.time_constant, d.possession.time_constant);
  EXPECT_DOUBLE_EQ(p.possession.angle_limit, d.possession.angle_limit);
  EXPECT_EQ(p.robot.limits.vel_absolute_max, d.robot.limits.vel_absolute_max);
  EXPECT_EQ(p.kick.shot_speed, d.kick.shot_speed);
  EXPECT_EQ(p.strategies.defenders_defending, d.strategies.defenders_defending);
  EXPECT_EQ(p.strategies.formation.wall_distance, d.strategies.formation.wall_distance);
  EXPECT_EQ(p.goalie.max_depth, d.goalie.max_depth);
}

TEST(AiConfig, ValuesReachTheParameters) {
  const AiParams p = parse_ai_config(
      "possession { time_constant: 0 alpha: 0.01 angle_limit_deg: 45 }\n"
      "strategies { defenders_defending: 3 }\n",
      "x.txt");
  EXPECT_EQ(p.possession.time_constant, 0.0);
  EXPECT_EQ(p.possession.alpha, 0.01);
  EXPECT_NEAR(p.possession.angle_limit, 0.7853981633974483, 1e-15);
  EXPECT_EQ(p.strategies.defenders_defending, 3);
  EXPECT_EQ(p.kick.shot_speed, KickPlayParams{}.shot_speed);  // untouched
}

TEST(AiConfig, AnOutOfRangeValueNamesFileLineAndField) {
  try {
    parse_ai_config("roles { switch_margin: 0.1 }\nplays {\n  shot_speed: 9\n}\n", "my.txt");
    FAIL() << "accepted";
  } catch (const AiConfigError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 3);
    EXPECT_NE(std::string(e.what()).find("my.txt:3:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("plays.shot_speed must be in [0.5, 6.5], got 9"),
              std::string::npos)
        << e.what();
  }
}

TEST(AiConfig, AnUnknownFieldIsAnError) {
  try {
    parse_ai_config("goalie {\n  depth: 1\n}\n", "g.txt");
    FAIL() << "accepted";
  } catch (const AiConfigError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("g.txt:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("depth"), std::string::npos) << e.what();
  }
}

TEST(AiConfig, NotANumberAndMissingFilesAreErrors) {
  EXPECT_THROW(parse_ai_config("robot { max_speed: nan }", "n.txt"), AiConfigError);
  EXPECT_THROW(parse_ai_config("robot { max_speed: fast }", "n.txt"), AiConfigError);
  EXPECT_THROW(load_ai_config("/nonexistent/ai.txt"), AiConfigError);
}

}  // namespace
}  // namespace susano::ai
