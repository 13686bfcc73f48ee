// Realism presets (ER-Force's, plus realistic robots) and setting every field by its protocol name
// or its older short name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "sim/realism.h"

namespace susano::sim {
namespace {

TEST(RealismPresets, NoneIsIdealWithTheNoneDelays) {
  const Realism r = realism_presets::none();
  EXPECT_EQ(r.vision.ball_noise, 0.0);
  EXPECT_EQ(r.vision.robot_noise, 0.0);
  EXPECT_EQ(r.vision.robot_angle_noise, 0.0);
  EXPECT_EQ(r.vision.ball_area_noise, 0.0);
  EXPECT_FALSE(r.vision.invisible_ball);
  EXPECT_EQ(r.vision.missing_ball, 0.0);
  EXPECT_EQ(r.vision.missing_robot, 0.0);
  EXPECT_EQ(r.vision.dribbler_ball_detections, 0.0);
  EXPECT_EQ(r.vision.camera_position_error, 0.0);
  EXPECT_EQ(r.vision.object_position_offset, 0.0);
  EXPECT_DOUBLE_EQ(r.vision.camera_overlap, 0.15);  // Susano's 0.3 m strips
  EXPECT_DOUBLE_EQ(r.vision.vision_delay, 0.035);
  EXPECT_DOUBLE_EQ(r.vision.processing_time, 0.005);
  EXPECT_EQ(r.radio.command_delay, 0.0);
  EXPECT_EQ(r.radio.command_loss, 0.0);
  EXPECT_EQ(r.radio.response_loss, 0.0);
  EXPECT_EQ(r.robot.kick_speed_noise, 0.0);
  EXPECT_EQ(r.robot.kick_speed_noise_relative, 0.0);
  EXPECT_EQ(r.robot.kick_direction_noise, 0.0);
  EXPECT_EQ(r.robot.chip_angle_noise, 0.0);
  EXPECT_TRUE(r.robot.simulate_dribbling);
  EXPECT_FALSE(r.robot.dribbler_envelope);
  EXPECT_FALSE(r.robot.drive_response);
  EXPECT_FALSE(r.robot.jerk_limit);
  // The default-constructed realism is the none preset, field by field.
  const Realism d;
  for (const RealismField& field : realism_fields()) {
    EXPECT_EQ(field.get(d), field.get(r)) << field.name;
  }
}

TEST(RealismPresets, RealisticIsErForcesRealisticWithRealisticRobots) {
  const Realism r = realism_presets::realistic();
  EXPECT_DOUBLE_EQ(r.vision.ball_noise, 0.0014);
  EXPECT_DOUBLE_EQ(r.vision.robot_noise, 0.0013);
  EXPECT_DOUBLE_EQ(r.vision.robot_angle_noise, 0.01);
  EXPECT_DOUBLE_EQ(r.vision.ball_area_noise, 6.5);
  EXPECT_TRUE(r.vision.invisible_ball);
  EXPECT_DOUBLE_EQ(r.vision.ball_visibility_threshold, 0.4);
  EXPECT_DOUBLE_EQ(r.vision.camera_overlap, 1.0);
  EXPECT_DOUBLE_EQ(r.vision.dribbler_ball_detections, 0.05);
  EXPECT_DOUBLE_EQ(r.vision.camera_position_error, 0.25);
  EXPECT_DOUBLE_EQ(r.vision.missing_ball, 0.05);
  EXPECT_DOUBLE_EQ(r.vision.vision_delay, 0.035);
  EXPECT_DOUBLE_EQ(r.vision.processing_time, 0.010);
  EXPECT_DOUBLE_EQ(r.vision.object_position_offset, 0.02);
  EXPECT_DOUBLE_EQ(r.vision.missing_robot, 0.02);
  EXPECT_DOUBLE_EQ(r.radio.command_delay, 0.003);
  EXPECT_DOUBLE_EQ(r.radio.command_loss, 0.03);
  EXPECT_DOUBLE_EQ(r.radio.response_loss, 0.1);
  EXPECT_TRUE(r.robot.simulate_dribbling);
  EXPECT_TRUE(r.robot.dribbler_envelope);
  EXPECT_GT(r.robot.kick_speed_noise, 0.0);
  EXPECT_GT(r.robot.kick_speed_noise_relative, 0.0);
  EXPECT_GT(r.robot.kick_direction_noise, 0.0);
  EXPECT_GT(r.robot.chip_angle_noise, 0.0);
  EXPECT_GT(r.robot.dribbler_pull_noise, 0.0);
  EXPECT_TRUE(r.robot.drive_response);
  EXPECT_FALSE(r.robot.jerk_limit);  // an option: no team has measured a robot's jerk
}

TEST(RealismPresets, Rc2021IsErForcesRc2021WithTheSameRobots) {
  const Realism r = realism_presets::rc2021();
  const Realism realistic = realism_presets::realistic();
  EXPECT_DOUBLE_EQ(r.vision.ball_noise, 0.0010);
  EXPECT_DOUBLE_EQ(r.vision.dribbler_ball_detections, 0.02);
  EXPECT_EQ(r.vision.camera_position_error, 0.0);
  EXPECT_EQ(r.vision.object_position_offset, 0.0);
  EXPECT_EQ(r.vision.missing_robot, 0.0);
  EXPECT_EQ(r.radio.command_delay, 0.0);
  EXPECT_FALSE(r.robot.simulate_dribbling);  // perfect dribbling, as at RoboCup 2021
  EXPECT_EQ(r.robot.kick_speed_noise, realistic.robot.kick_speed_noise);
  EXPECT_EQ(r.robot.kick_direction_noise, realistic.robot.kick_direction_noise);
  EXPECT_EQ(r.robot.drive_response, realistic.robot.drive_response);
}

TEST(RealismPresets, ByName) {
  for (std::string_view name : realism_preset_names()) {
    const auto preset = realism_preset(name);
    ASSERT_TRUE(preset.has_value()) << name;
    EXPECT_FALSE(realism_problem(*preset).has_value()) << name;
  }
  EXPECT_DOUBLE_EQ(realism_preset("rc2021")->vision.ball_noise, 0.0010);
  EXPECT_FALSE(realism_preset("Realistic").has_value());
}

TEST(RealismFields, EveryErForceFieldIsThereByItsProtocolName) {
  // RealismConfigErForce, fields 1-18 (ssl_simulation_custom_erforce_realism.proto).
  const std::vector<std::string> protocol = {
      "stddev_ball_p",          "stddev_robot_p",           "stddev_robot_phi",
      "stddev_ball_area",       "enable_invisible_ball",    "ball_visibility_threshold",
      "camera_overlap",         "dribbler_ball_detections", "camera_position_error",
      "robot_command_loss",     "robot_response_loss",      "missing_ball_detections",
      "vision_delay",           "vision_processing_time",   "simulate_dribbling",
      "object_position_offset", "missing_robot_detections", "command_delay"};
  std::vector<std::string> erforce;
  for (const RealismField& field : realism_fields()) {
    if (field.erforce) erforce.emplace_back(field.name);
  }
  EXPECT_EQ(erforce, protocol);  // all of them, in protocol order
  for (const std::string& name : protocol) EXPECT_NE(find_realism_field(name), nullptr) << name;
}

TEST(RealismFields, TodaysShortNamesStayAsAliases) {
  for (const auto& [alias, name] : {std::pair{"ball_noise", "stddev_ball_p"},
                                    {"robot_noise", "stddev_robot_p"},
                                    {"robot_angle_noise", "stddev_robot_phi"},
                                    {"missing_ball", "missing_ball_detections"},
                                    {"missing_robot", "missing_robot_detections"},
                                    {"processing_time", "vision_processing_time"}}) {
    EXPECT_EQ(find_realism_field(alias), find_realism_field(name)) << alias;
  }
  Realism r;
  EXPECT_FALSE(set_realism_field(r, "ball_noise", 0.002).has_value());
  EXPECT_DOUBLE_EQ(r.vision.ball_noise, 0.002);
  EXPECT_FALSE(set_realism_field(r, "stddev_ball_p", 0.003).has_value());
  EXPECT_DOUBLE_EQ(r.vision.ball_noise, 0.003);
}

TEST(RealismFields, EveryFieldCanBeSetByNameAndChangesOnlyItself) {
  std::set<std::string_view> names;
  for (const RealismField& field : realism_fields()) {
    EXPECT_TRUE(names.insert(field.name).second) << "twice: " << field.name;
    if (!field.alias.empty()) {
      EXPECT_TRUE(names.insert(field.alias).second) << field.alias;
    }
    Realism r;
    // A value different from the default and within range.
    const double value =
        field.flag ? 1.0 - field.get(r) : std::min(field.max, field.get(r) + 0.001);
    ASSERT_NE(value, field.get(r)) << field.name;
    EXPECT_FALSE(set_realism_field(r, field.name, value).has_value()) << field.name;
    EXPECT_EQ(field.get(r), value) << field.name;
    const Realism untouched;
    for (const RealismField& other : realism_fields()) {
      if (&other != &field) {
        EXPECT_EQ(other.get(r), other.get(untouched)) << field.name;
      }
    }
    // The value lives in the part the table names.
    Realism only_that_part;
    switch (field.part) {
      case RealismPart::kVision:
        only_that_part.vision = r.vision;
        break;
      case RealismPart::kRadio:
        only_that_part.radio = r.radio;
        break;
      case RealismPart::kRobot:
        only_that_part.robot = r.robot;
        break;
    }
    EXPECT_EQ(field.get(only_that_part), value) << field.name;
  }
}

TEST(RealismFields, FlagsTakeWordsAndBits) {
  Realism r;
  EXPECT_FALSE(apply_realism_override(r, "enable_invisible_ball=true").has_value());
  EXPECT_TRUE(r.vision.invisible_ball);
  EXPECT_FALSE(apply_realism_override(r, "enable_invisible_ball=0").has_value());
  EXPECT_FALSE(r.vision.invisible_ball);
  EXPECT_FALSE(apply_realism_override(r, "simulate_dribbling=false").has_value());
  EXPECT_FALSE(r.robot.simulate_dribbling);
  const auto two = apply_realism_override(r, "jerk_limit=2");
  ASSERT_TRUE(two.has_value());
  EXPECT_NE(two->find("jerk_limit"), std::string::npos) << *two;
  EXPECT_TRUE(apply_realism_override(r, "jerk_limit=yes").has_value());
  // Words are for flags only.
  EXPECT_TRUE(apply_realism_override(r, "command_delay=true").has_value());
}

TEST(RealismFields, UnknownNamesAndBadValuesAreRefusedClearly) {
  Realism r = realism_presets::realistic();
  const auto unknown = set_realism_field(r, "ball_nosie", 0.002);
  ASSERT_TRUE(unknown.has_value());
  EXPECT_NE(unknown->find("ball_nosie"), std::string::npos) << *unknown;
  EXPECT_NE(unknown->find("stddev_ball_p"), std::string::npos) << *unknown;  // lists the known

  for (double bad :
       {-0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const auto problem = set_realism_field(r, "ball_noise", bad);
    ASSERT_TRUE(problem.has_value());
    EXPECT_NE(problem->find("stddev_ball_p"), std::string::npos) << *problem;
    EXPECT_NE(problem->find("ball_noise"), std::string::npos) << *problem;  // as it was given
    EXPECT_NE(problem->find("] m,"), std::string::npos) << *problem;        // the unit
  }
  EXPECT_TRUE(set_realism_field(r, "missing_ball", 1.5).has_value());
  EXPECT_TRUE(set_realism_field(r, "robot_command_loss", -0.01).has_value());
  EXPECT_TRUE(set_realism_field(r, "command_delay", 11.0).has_value());
  EXPECT_DOUBLE_EQ(r.vision.ball_noise, 0.0014);  // unchanged
  EXPECT_DOUBLE_EQ(r.vision.missing_ball, 0.05);
  EXPECT_DOUBLE_EQ(r.radio.command_loss, 0.03);
  EXPECT_DOUBLE_EQ(r.radio.command_delay, 0.003);
}

TEST(RealismFields, OverridesFromText) {
  Realism r;
  EXPECT_FALSE(apply_realism_override(r, "missing_robot=0.1").has_value());
  EXPECT_DOUBLE_EQ(r.vision.missing_robot, 0.1);
  EXPECT_FALSE(apply_realism_override(r, "vision_delay=5e-2").has_value());
  EXPECT_DOUBLE_EQ(r.vision.vision_delay, 0.05);
  EXPECT_FALSE(apply_realism_override(r, "command_delay=0.02").has_value());
  EXPECT_DOUBLE_EQ(r.radio.command_delay, 0.02);
  EXPECT_FALSE(apply_realism_override(r, "kick_direction_noise=0.05").has_value());
  EXPECT_DOUBLE_EQ(r.robot.kick_direction_noise, 0.05);
  EXPECT_TRUE(apply_realism_override(r, "missing_robot").has_value());
  EXPECT_TRUE(apply_realism_override(r, "missing_robot=").has_value());
  EXPECT_TRUE(apply_realism_override(r, "missing_robot=0.1x").has_value());
  EXPECT_TRUE(apply_realism_override(r, "nothing=0.1").has_value());
  EXPECT_DOUBLE_EQ(r.vision.missing_robot, 0.1);
}

TEST(RealismFields, ProcessingMustNotExceedTheDelay) {
  Realism r;
  ASSERT_FALSE(set_realism_field(r, "processing_time", 0.05).has_value());
  const auto problem = realism_problem(r);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("vision_processing_time"), std::string::npos);
  EXPECT_TRUE(realism_problem(r.vision).has_value());
  EXPECT_FALSE(realism_problem(r.robot).has_value());
}

}  // namespace
}  // namespace susano::sim
