// Realism presets (docs/physics.md section 7) and setting single fields by name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/vision_realism.h"

namespace susano::sim {
namespace {

TEST(RealismPresets, NoneIsExactWithTheNoneDelays) {
  const VisionRealism r = realism_presets::none();
  EXPECT_EQ(r.ball_noise, 0.0);
  EXPECT_EQ(r.robot_noise, 0.0);
  EXPECT_EQ(r.robot_angle_noise, 0.0);
  EXPECT_EQ(r.missing_ball, 0.0);
  EXPECT_EQ(r.missing_robot, 0.0);
  EXPECT_EQ(r.dribbler_ball_detections, 0.0);
  EXPECT_DOUBLE_EQ(r.vision_delay, 0.035);
  EXPECT_DOUBLE_EQ(r.processing_time, 0.005);
  // The default-constructed realism is the none preset.
  const VisionRealism d;
  EXPECT_EQ(d.vision_delay, r.vision_delay);
  EXPECT_EQ(d.processing_time, r.processing_time);
  EXPECT_EQ(d.ball_noise, r.ball_noise);
}

TEST(RealismPresets, RealisticIsErForcesRealistic) {
  const VisionRealism r = realism_presets::realistic();
  EXPECT_DOUBLE_EQ(r.ball_noise, 0.0014);
  EXPECT_DOUBLE_EQ(r.robot_noise, 0.0013);
  EXPECT_DOUBLE_EQ(r.robot_angle_noise, 0.01);
  EXPECT_DOUBLE_EQ(r.missing_ball, 0.05);
  EXPECT_DOUBLE_EQ(r.missing_robot, 0.02);
  EXPECT_DOUBLE_EQ(r.dribbler_ball_detections, 0.05);
  EXPECT_DOUBLE_EQ(r.vision_delay, 0.035);
  EXPECT_DOUBLE_EQ(r.processing_time, 0.010);
}

TEST(RealismPresets, ByName) {
  for (std::string_view name : realism_preset_names()) {
    const auto preset = realism_preset(name);
    ASSERT_TRUE(preset.has_value()) << name;
    EXPECT_FALSE(realism_problem(*preset).has_value()) << name;
  }
  EXPECT_DOUBLE_EQ(realism_preset("rc2021")->ball_noise, 0.0010);
  EXPECT_FALSE(realism_preset("Realistic").has_value());
}

TEST(RealismFields, EveryFieldCanBeSetByName) {
  for (const RealismField& field : realism_fields()) {
    VisionRealism r;
    const double value = std::min(field.max, 0.001);
    EXPECT_FALSE(set_realism_field(r, field.name, value).has_value()) << field.name;
    EXPECT_EQ(r.*(field.member), value) << field.name;
  }
  VisionRealism r;
  EXPECT_FALSE(set_realism_field(r, "ball_noise", 0.002).has_value());
  EXPECT_DOUBLE_EQ(r.ball_noise, 0.002);
}

TEST(RealismFields, UnknownNamesAndBadValuesAreRefusedClearly) {
  VisionRealism r = realism_presets::realistic();
  const auto unknown = set_realism_field(r, "ball_nosie", 0.002);
  ASSERT_TRUE(unknown.has_value());
  EXPECT_NE(unknown->find("ball_nosie"), std::string::npos) << *unknown;
  EXPECT_NE(unknown->find("ball_noise"), std::string::npos) << *unknown;  // lists the known ones

  for (double bad :
       {-0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const auto problem = set_realism_field(r, "ball_noise", bad);
    ASSERT_TRUE(problem.has_value());
    EXPECT_NE(problem->find("ball_noise"), std::string::npos) << *problem;
  }
  EXPECT_TRUE(set_realism_field(r, "missing_ball", 1.5).has_value());
  EXPECT_DOUBLE_EQ(r.ball_noise, 0.0014);  // unchanged
  EXPECT_DOUBLE_EQ(r.missing_ball, 0.05);
}

TEST(RealismFields, OverridesFromText) {
  VisionRealism r;
  EXPECT_FALSE(apply_realism_override(r, "missing_robot=0.1").has_value());
  EXPECT_DOUBLE_EQ(r.missing_robot, 0.1);
  EXPECT_FALSE(apply_realism_override(r, "vision_delay=5e-2").has_value());
  EXPECT_DOUBLE_EQ(r.vision_delay, 0.05);
  EXPECT_TRUE(apply_realism_override(r, "missing_robot").has_value());
  EXPECT_TRUE(apply_realism_override(r, "missing_robot=").has_value());
  EXPECT_TRUE(apply_realism_override(r, "missing_robot=0.1x").has_value());
  EXPECT_TRUE(apply_realism_override(r, "nothing=0.1").has_value());
  EXPECT_DOUBLE_EQ(r.missing_robot, 0.1);
}

TEST(RealismFields, ProcessingMustNotExceedTheDelay) {
  VisionRealism r;
  ASSERT_FALSE(set_realism_field(r, "processing_time", 0.05).has_value());
  const auto problem = realism_problem(r);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("processing_time"), std::string::npos);
}

}  // namespace
}  // namespace susano::sim
