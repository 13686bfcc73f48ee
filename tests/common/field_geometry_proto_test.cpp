// Tests of common/field_geometry_proto: SSL_GeometryData in millimetres with SSL-Vision's line
// names, round trips for both divisions, and errors that name the bad field.
#include "common/field_geometry_proto.h"

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace susano {
namespace {

/// Serializes and parses again, as a packet on the network would be.
SSL_GeometryData over_the_wire(const SSL_GeometryData& data) {
  SSL_GeometryData parsed;
  EXPECT_TRUE(parsed.ParseFromString(data.SerializeAsString()));
  return parsed;
}

/// from_geometry_data must throw a GeometryDataError naming `path`.
void expect_error(const SSL_GeometryData& data, const std::string& path,
                  const std::string& message_part = "") {
  try {
    from_geometry_data(data);
    ADD_FAILURE() << "expected a GeometryDataError for " << path;
  } catch (const GeometryDataError& e) {
    EXPECT_EQ(e.field(), path) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
  }
}

/// A valid Division A packet changed by `change`.
SSL_GeometryData division_a_with(const std::function<void(SSL_GeometryData&)>& change) {
  SSL_GeometryData data =
      to_geometry_data(FieldGeometry::division_a(), ball_presets::erforce_field());
  change(data);
  return data;
}

const SSL_FieldLineSegment* find_line(const SSL_GeometryFieldSize& field, const std::string& name) {
  for (const SSL_FieldLineSegment& line : field.field_lines()) {
    if (line.name() == name) return &line;
  }
  return nullptr;
}

void expect_line(const SSL_GeometryFieldSize& field, const std::string& name,
                 SSL_FieldShapeType type, float x1, float y1, float x2, float y2) {
  const SSL_FieldLineSegment* line = find_line(field, name);
  ASSERT_NE(line, nullptr) << name;
  EXPECT_EQ(line->type(), type) << name;
  EXPECT_FLOAT_EQ(line->p1().x(), x1) << name;
  EXPECT_FLOAT_EQ(line->p1().y(), y1) << name;
  EXPECT_FLOAT_EQ(line->p2().x(), x2) << name;
  EXPECT_FLOAT_EQ(line->p2().y(), y2) << name;
  EXPECT_FLOAT_EQ(line->thickness(), 10.0f) << name;
}

TEST(GeometryDataOut, MillimetresAsSslVisionSendsThem) {
  const SSL_GeometryData data =
      to_geometry_data(FieldGeometry::division_a(), ball_presets::erforce_field());
  EXPECT_TRUE(data.IsInitialized());
  const SSL_GeometryFieldSize& f = data.field();
  EXPECT_EQ(f.field_length(), 12000);
  EXPECT_EQ(f.field_width(), 9000);
  EXPECT_EQ(f.goal_width(), 1800);
  EXPECT_EQ(f.goal_depth(), 180);
  EXPECT_EQ(f.boundary_width(), 300);
  EXPECT_EQ(f.boundary_width_goal_line(), 600);
  EXPECT_EQ(f.penalty_area_depth(), 1800);
  EXPECT_EQ(f.penalty_area_width(), 3600);
  EXPECT_EQ(f.center_circle_radius(), 500);
  EXPECT_EQ(f.line_thickness(), 10);
  EXPECT_EQ(f.goal_center_to_penalty_mark(), 8000);
  EXPECT_EQ(f.goal_height(), 160);
  EXPECT_FLOAT_EQ(f.ball_radius(), 21.5f);
  EXPECT_FLOAT_EQ(f.max_robot_radius(), 90.0f);
  EXPECT_EQ(data.calib_size(), 0);
}

TEST(GeometryDataOut, BallModelsWithNegativeDecelerations) {
  const SSL_GeometryData data =
      to_geometry_data(FieldGeometry::division_b(), ball_presets::tigers());
  ASSERT_TRUE(data.has_models());
  ASSERT_TRUE(data.models().has_straight_two_phase());
  EXPECT_DOUBLE_EQ(data.models().straight_two_phase().acc_slide(), -3.0);
  EXPECT_DOUBLE_EQ(data.models().straight_two_phase().acc_roll(), -0.26);
  EXPECT_DOUBLE_EQ(data.models().straight_two_phase().k_switch(), 0.64);
  ASSERT_TRUE(data.models().has_chip_fixed_loss());
  EXPECT_DOUBLE_EQ(data.models().chip_fixed_loss().damping_xy_first_hop(), 0.75);
  EXPECT_DOUBLE_EQ(data.models().chip_fixed_loss().damping_xy_other_hops(), 0.95);
  EXPECT_DOUBLE_EQ(data.models().chip_fixed_loss().damping_z(), 0.50);
}

TEST(GeometryDataOut, FieldLinesWithSslVisionNamesAndPlaces) {
  const SSL_GeometryFieldSize f =
      to_geometry_data(FieldGeometry::division_a(), ball_presets::erforce_field()).field();
  const char* const names[] = {"TopTouchLine",
                               "BottomTouchLine",
                               "LeftGoalLine",
                               "RightGoalLine",
                               "HalfwayLine",
                               "CenterLine",
                               "LeftPenaltyStretch",
                               "RightPenaltyStretch",
                               "LeftFieldLeftPenaltyStretch",
                               "LeftFieldRightPenaltyStretch",
                               "RightFieldRightPenaltyStretch",
                               "RightFieldLeftPenaltyStretch"};
  ASSERT_EQ(f.field_lines_size(), 12);
  for (int i = 0; i < f.field_lines_size(); ++i) EXPECT_EQ(f.field_lines(i).name(), names[i]);
  // Division A: L/2 = 6000, W/2 = 4500, px = 6000 - 1800 = 4200, py = 3600 / 2 = 1800.
  expect_line(f, "TopTouchLine", TopTouchLine, -6000, 4500, 6000, 4500);
  expect_line(f, "BottomTouchLine", BottomTouchLine, -6000, -4500, 6000, -4500);
  expect_line(f, "LeftGoalLine", LeftGoalLine, -6000, -4500, -6000, 4500);
  expect_line(f, "RightGoalLine", RightGoalLine, 6000, -4500, 6000, 4500);
  expect_line(f, "HalfwayLine", HalfwayLine, 0, -4500, 0, 4500);
  expect_line(f, "CenterLine", CenterLine, -6000, 0, 6000, 0);
  expect_line(f, "LeftPenaltyStretch", LeftPenaltyStretch, -4200, -1800, -4200, 1800);
  expect_line(f, "RightPenaltyStretch", RightPenaltyStretch, 4200, -1800, 4200, 1800);
  expect_line(f, "LeftFieldLeftPenaltyStretch", LeftFieldLeftPenaltyStretch, -6000, -1800, -4200,
              -1800);
  expect_line(f, "LeftFieldRightPenaltyStretch", LeftFieldRightPenaltyStretch, -6000, 1800, -4200,
              1800);
  expect_line(f, "RightFieldRightPenaltyStretch", RightFieldRightPenaltyStretch, 6000, -1800, 4200,
              -1800);
  expect_line(f, "RightFieldLeftPenaltyStretch", RightFieldLeftPenaltyStretch, 6000, 1800, 4200,
              1800);

  ASSERT_EQ(f.field_arcs_size(), 1);
  const SSL_FieldCircularArc& arc = f.field_arcs(0);
  EXPECT_EQ(arc.name(), "CenterCircle");
  EXPECT_EQ(arc.type(), CenterCircle);
  EXPECT_FLOAT_EQ(arc.center().x(), 0.0f);
  EXPECT_FLOAT_EQ(arc.center().y(), 0.0f);
  EXPECT_FLOAT_EQ(arc.radius(), 500.0f);
  EXPECT_FLOAT_EQ(arc.a1(), 0.0f);
  EXPECT_FLOAT_EQ(arc.a2(), static_cast<float>(2.0 * std::numbers::pi));
  EXPECT_FLOAT_EQ(arc.thickness(), 10.0f);
}

TEST(GeometryDataOut, DivisionBLines) {
  const SSL_GeometryFieldSize f =
      to_geometry_data(FieldGeometry::division_b(), ball_presets::erforce_field()).field();
  // L/2 = 4500, W/2 = 3000, px = 4500 - 1000 = 3500, py = 1000.
  expect_line(f, "TopTouchLine", TopTouchLine, -4500, 3000, 4500, 3000);
  expect_line(f, "RightPenaltyStretch", RightPenaltyStretch, 3500, -1000, 3500, 1000);
  expect_line(f, "LeftFieldRightPenaltyStretch", LeftFieldRightPenaltyStretch, -4500, 1000, -3500,
              1000);
}

TEST(GeometryDataOut, RejectsInvalidInput) {
  FieldGeometry g = FieldGeometry::division_a();
  g.goal_width = -1.0;
  EXPECT_THROW(to_geometry_data(g, ball_presets::erforce_field()), std::invalid_argument);
  BallModelParams ball = ball_presets::erforce_field();
  ball.straight.k_switch = 2.0;
  EXPECT_THROW(to_geometry_data(FieldGeometry::division_a(), ball), std::invalid_argument);
}

TEST(GeometryDataRoundTrip, BothDivisionsAndEveryPreset) {
  for (const Division division : {Division::kA, Division::kB}) {
    for (const std::string_view name : ball_model_preset_names()) {
      const FieldGeometry field = FieldGeometry::for_division(division);
      const BallModelParams ball = *ball_model_preset(name);
      const ReceivedGeometry back =
          from_geometry_data(over_the_wire(to_geometry_data(field, ball)));
      EXPECT_EQ(back.field, field) << to_string(division) << " " << name;
      ASSERT_TRUE(back.ball_model);
      EXPECT_EQ(back.ball_model->name, "geometry_packet");
      EXPECT_EQ(back.ball_model->straight, ball.straight) << name;
      EXPECT_EQ(back.ball_model->chip, ball.chip) << name;
      EXPECT_DOUBLE_EQ(back.ball_model->stop_speed, ball.stop_speed);
    }
  }
}

TEST(GeometryDataRoundTrip, VenueThatDiffersFromThePreset) {
  FieldGeometry field = FieldGeometry::division_a();
  field.field_length = 11.2;  // a venue 7% shorter
  field.field_width = 8.5;
  field.goal_center_to_penalty_mark = 7.5;
  field.ball_radius = 0.0213;
  const ReceivedGeometry back =
      from_geometry_data(over_the_wire(to_geometry_data(field, ball_presets::erforce_field())));
  EXPECT_EQ(back.field.division, Division::kA);
  EXPECT_DOUBLE_EQ(back.field.field_length, 11.2);
  EXPECT_DOUBLE_EQ(back.field.field_width, 8.5);
  EXPECT_DOUBLE_EQ(back.field.goal_center_to_penalty_mark, 7.5);
  EXPECT_NEAR(back.field.ball_radius, 0.0213, 1e-9);  // sent as a float [mm]
}

TEST(GeometryDataIn, OptionalValuesFromTheDivisionPreset) {
  // An old-style packet: only the required sizes, Division B.
  SSL_GeometryData data;
  SSL_GeometryFieldSize& f = *data.mutable_field();
  f.set_field_length(9000);
  f.set_field_width(6000);
  f.set_goal_width(1000);
  f.set_goal_depth(180);
  f.set_boundary_width(250);
  const ReceivedGeometry g = from_geometry_data(over_the_wire(data));
  EXPECT_EQ(g.field.division, Division::kB);
  EXPECT_DOUBLE_EQ(g.field.boundary_width, 0.25);
  EXPECT_DOUBLE_EQ(g.field.boundary_width_goal_line, 0.25);  // one boundary all round
  EXPECT_DOUBLE_EQ(g.field.defense_area_depth, 1.0);
  EXPECT_DOUBLE_EQ(g.field.goal_center_to_penalty_mark, 6.0);
  EXPECT_EQ(g.field.max_robots_per_team, 6);
  EXPECT_FALSE(g.ball_model);

  f.set_field_length(12000);
  f.set_field_width(9000);
  const ReceivedGeometry a = from_geometry_data(data);
  EXPECT_EQ(a.field.division, Division::kA);
  EXPECT_DOUBLE_EQ(a.field.defense_area_depth, 1.8);
  EXPECT_EQ(a.field.max_robots_per_team, 11);
}

TEST(GeometryDataIn, OneModelOnlyTakesTheOtherFromDefaults) {
  SSL_GeometryData data = division_a_with([](SSL_GeometryData& d) {
    d.mutable_models()->clear_chip_fixed_loss();
    d.mutable_models()->mutable_straight_two_phase()->set_acc_slide(3.5);  // positive: accepted
  });
  const ReceivedGeometry g = from_geometry_data(data, ball_presets::tigers());
  ASSERT_TRUE(g.ball_model);
  EXPECT_DOUBLE_EQ(g.ball_model->straight.acc_slide, 3.5);
  EXPECT_DOUBLE_EQ(g.ball_model->straight.acc_roll, 0.33);
  EXPECT_EQ(g.ball_model->chip, ball_presets::tigers().chip);

  data.clear_models();
  EXPECT_FALSE(from_geometry_data(data).ball_model);
}

TEST(GeometryDataIn, MissingRequiredValues) {
  expect_error(SSL_GeometryData{}, "SSL_GeometryData.field", "missing");
  expect_error(
      division_a_with([](SSL_GeometryData& d) { d.mutable_field()->clear_field_length(); }),
      "SSL_GeometryData.field.field_length", "missing");
  expect_error(division_a_with([](SSL_GeometryData& d) { d.mutable_field()->clear_goal_depth(); }),
               "SSL_GeometryData.field.goal_depth", "missing");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_models()->mutable_straight_two_phase()->clear_acc_roll();
               }),
               "SSL_GeometryData.models.straight_two_phase.acc_roll", "missing");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_models()->mutable_chip_fixed_loss()->clear_damping_z();
               }),
               "SSL_GeometryData.models.chip_fixed_loss.damping_z", "missing");
}

TEST(GeometryDataIn, NonPositiveNonFiniteAndAbsurdSizes) {
  const std::string field = "SSL_GeometryData.field.";
  expect_error(division_a_with([](SSL_GeometryData& d) { d.mutable_field()->set_goal_width(0); }),
               field + "goal_width", "got 0 mm");
  expect_error(
      division_a_with([](SSL_GeometryData& d) { d.mutable_field()->set_field_width(-9000); }),
      field + "field_width", "got -9000 mm");
  // Metres where millimetres belong.
  expect_error(
      division_a_with([](SSL_GeometryData& d) { d.mutable_field()->set_field_length(12); }),
      field + "field_length", "[1, 50] m");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_field()->set_ball_radius(std::numeric_limits<float>::quiet_NaN());
               }),
               field + "ball_radius");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_field()->set_max_robot_radius(std::numeric_limits<float>::infinity());
               }),
               field + "max_robot_radius");
  // The defense area is called the penalty area on the wire.
  expect_error(
      division_a_with([](SSL_GeometryData& d) { d.mutable_field()->set_penalty_area_depth(7000); }),
      field + "penalty_area_depth", "field_length / 2");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_field()->set_goal_center_to_penalty_mark(0);
               }),
               field + "goal_center_to_penalty_mark");
  expect_error(
      division_a_with([](SSL_GeometryData& d) { d.mutable_field()->set_line_thickness(-10); }),
      field + "line_thickness");
}

TEST(GeometryDataIn, BadBallModelValues) {
  const std::string straight = "SSL_GeometryData.models.straight_two_phase.";
  const std::string chip = "SSL_GeometryData.models.chip_fixed_loss.";
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_models()->mutable_straight_two_phase()->set_acc_slide(0.0);
               }),
               straight + "acc_slide");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_models()->mutable_straight_two_phase()->set_acc_roll(std::nan(""));
               }),
               straight + "acc_roll");
  expect_error(
      division_a_with([](SSL_GeometryData& d) {
        d.mutable_models()->mutable_straight_two_phase()->set_acc_slide(-2790.0);  // mm/s^2
      }),
      straight + "acc_slide");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_models()->mutable_straight_two_phase()->set_k_switch(1.5);
               }),
               straight + "k_switch", "(0, 1]");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_models()->mutable_straight_two_phase()->set_k_switch(0.0);
               }),
               straight + "k_switch", "(0, 1]");
  expect_error(division_a_with([](SSL_GeometryData& d) {
                 d.mutable_models()->mutable_chip_fixed_loss()->set_damping_xy_first_hop(-0.1);
               }),
               chip + "damping_xy_first_hop", "[0, 1]");
}

TEST(GeometryDataIn, BadDefaultsAreTheCallersError) {
  BallModelParams defaults;
  defaults.gravity = -9.81;
  const SSL_GeometryData data =
      to_geometry_data(FieldGeometry::division_b(), ball_presets::erforce_field());
  EXPECT_THROW(from_geometry_data(data, defaults), std::invalid_argument);
}

}  // namespace
}  // namespace susano
