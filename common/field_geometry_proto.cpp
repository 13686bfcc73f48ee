// FieldGeometry <-> SSL_GeometryData. The field lines follow SSL-Vision's defaults in
// RoboCup-SSL/ssl-vision src/shared/util/field.cpp, RoboCupField::updateFieldLinesAndArcs():
//   TopTouchLine    (-L/2,  W/2) -> ( L/2,  W/2)   BottomTouchLine (-L/2, -W/2) -> ( L/2, -W/2)
//   LeftGoalLine    (-L/2, -W/2) -> (-L/2,  W/2)   RightGoalLine   ( L/2, -W/2) -> ( L/2,  W/2)
//   HalfwayLine     (0, -W/2) -> (0, W/2)          CenterLine      (-L/2, 0) -> (L/2, 0)
//   LeftPenaltyStretch  (-px, -py) -> (-px, py)    RightPenaltyStretch (px, -py) -> (px, py)
//   LeftFieldLeftPenaltyStretch   (-L/2, -py) -> (-px, -py)
//   LeftFieldRightPenaltyStretch  (-L/2,  py) -> (-px,  py)
//   RightFieldRightPenaltyStretch ( L/2, -py) -> ( px, -py)
//   RightFieldLeftPenaltyStretch  ( L/2,  py) -> ( px,  py)
// with px = L/2 - penalty_area_depth, py = penalty_area_width / 2, every line line_thickness
// thick, in that order; and one arc, CenterCircle, at (0, 0) from a1 = 0 to a2 = 2 pi [rad].
// Coordinates are line centres in millimetres.
#include "common/field_geometry_proto.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

#include "common/number_checks.h"

namespace susano {

namespace {

constexpr double kMillimetresPerMetre = 1000.0;
/// [rad] end angle of the full centre circle (SSL-Vision: a1 = 0, a2 = 2 pi).
constexpr double kFullCircle = 2.0 * std::numbers::pi;
/// [m] a packet's field length from here on is Division A: halfway between B's 9 and A's 12.
constexpr double kDivisionALengthFrom = 10.5;
/// [m/s^2] a ball deceleration above this is implausible (5 g; measured values are 0.2 to 4).
constexpr double kPlausibleMaxBallDeceleration = 50.0;
/// The name given to ball model parameters read from a packet.
constexpr const char* kReceivedBallModelName = "geometry_packet";

constexpr const char* kFieldPath = "SSL_GeometryData.field.";
constexpr const char* kStraightPath = "SSL_GeometryData.models.straight_two_phase.";
constexpr const char* kChipPath = "SSL_GeometryData.models.chip_fixed_loss.";

/// Metres to whole millimetres; the value must be validated (finite, well inside int32).
std::int32_t to_mm(double metres) {
  return static_cast<std::int32_t>(std::lround(metres * kMillimetresPerMetre));
}

double from_mm(double millimetres) {
  return millimetres / kMillimetresPerMetre;
}

void add_line(SSL_GeometryFieldSize& field, const char* name, SSL_FieldShapeType type, double x1,
              double y1, double x2, double y2, double thickness) {
  SSL_FieldLineSegment* line = field.add_field_lines();
  line->set_name(name);
  line->set_type(type);
  line->mutable_p1()->set_x(static_cast<float>(x1));
  line->mutable_p1()->set_y(static_cast<float>(y1));
  line->mutable_p2()->set_x(static_cast<float>(x2));
  line->mutable_p2()->set_y(static_cast<float>(y2));
  line->set_thickness(static_cast<float>(thickness));
}

/// The wire name of a FieldGeometry member.
std::string wire_name(const std::string& member) {
  if (member == "defense_area_depth") return "penalty_area_depth";
  if (member == "defense_area_width") return "penalty_area_width";
  return member;
}

/// A required value of SSL_GeometryFieldSize [mm] in metres, or an error naming it.
double required_mm(bool present, std::int32_t value, const char* name) {
  if (!present) throw GeometryDataError(std::string(kFieldPath) + name, "missing (required)");
  return from_mm(value);
}

/// A deceleration as a positive magnitude [m/s^2], or an error naming the field.
double deceleration_from(bool present, double value, const std::string& path) {
  if (!present) throw GeometryDataError(path, "missing (required)");
  const double magnitude = std::abs(value);
  if (!(magnitude > 0.0 && magnitude <= kPlausibleMaxBallDeceleration)) {
    throw GeometryDataError(path, "expected a deceleration of magnitude (0, " +
                                      number_text(kPlausibleMaxBallDeceleration) +
                                      "] m/s^2 (negative as SSL-Vision sends it), got " +
                                      number_text(value));
  }
  return magnitude;
}

/// A factor in [0, 1] (or (0, 1]), or an error naming the field.
double factor_from(bool present, double value, const std::string& path, bool zero_allowed = true) {
  if (!present) throw GeometryDataError(path, "missing (required)");
  const bool above = zero_allowed ? value >= 0.0 : value > 0.0;  // NaN fails
  if (!(above && value <= 1.0)) {
    throw GeometryDataError(path, std::string("expected a factor in ") +
                                      (zero_allowed ? "[" : "(") + "0, 1], got " +
                                      number_text(value));
  }
  return value;
}

}  // namespace

GeometryDataError::GeometryDataError(std::string field, const std::string& message)
    : std::runtime_error(field + ": " + message), field_(std::move(field)) {}

SSL_GeometryData to_geometry_data(const FieldGeometry& geometry, const BallModelParams& ball) {
  if (const auto problem = field_geometry_problem(geometry)) {
    throw std::invalid_argument("to_geometry_data: FieldGeometry." + to_string(*problem));
  }
  if (const auto problem = ball_model_params_problem(ball)) {
    throw std::invalid_argument("to_geometry_data: ball model '" + ball.name + "': " + *problem);
  }

  SSL_GeometryData data;
  SSL_GeometryFieldSize& f = *data.mutable_field();
  f.set_field_length(to_mm(geometry.field_length));
  f.set_field_width(to_mm(geometry.field_width));
  f.set_goal_width(to_mm(geometry.goal_width));
  f.set_goal_depth(to_mm(geometry.goal_depth));
  f.set_boundary_width(to_mm(geometry.boundary_width));
  f.set_boundary_width_goal_line(to_mm(geometry.boundary_width_goal_line));
  f.set_penalty_area_depth(to_mm(geometry.defense_area_depth));
  f.set_penalty_area_width(to_mm(geometry.defense_area_width));
  f.set_center_circle_radius(to_mm(geometry.center_circle_radius));
  f.set_line_thickness(to_mm(geometry.line_thickness));
  f.set_goal_center_to_penalty_mark(to_mm(geometry.goal_center_to_penalty_mark));
  f.set_goal_height(to_mm(geometry.goal_height));
  f.set_ball_radius(static_cast<float>(geometry.ball_radius * kMillimetresPerMetre));
  f.set_max_robot_radius(static_cast<float>(geometry.max_robot_radius * kMillimetresPerMetre));

  // Lines from the millimetre sizes just written, as SSL-Vision computes them (see the top).
  const double hl = f.field_length() / 2.0;
  const double hw = f.field_width() / 2.0;
  const double px = hl - f.penalty_area_depth();
  const double py = f.penalty_area_width() / 2.0;
  const double t = f.line_thickness();
  add_line(f, "TopTouchLine", TopTouchLine, -hl, hw, hl, hw, t);
  add_line(f, "BottomTouchLine", BottomTouchLine, -hl, -hw, hl, -hw, t);
  add_line(f, "LeftGoalLine", LeftGoalLine, -hl, -hw, -hl, hw, t);
  add_line(f, "RightGoalLine", RightGoalLine, hl, -hw, hl, hw, t);
  add_line(f, "HalfwayLine", HalfwayLine, 0.0, -hw, 0.0, hw, t);
  add_line(f, "CenterLine", CenterLine, -hl, 0.0, hl, 0.0, t);
  add_line(f, "LeftPenaltyStretch", LeftPenaltyStretch, -px, -py, -px, py, t);
  add_line(f, "RightPenaltyStretch", RightPenaltyStretch, px, -py, px, py, t);
  add_line(f, "LeftFieldLeftPenaltyStretch", LeftFieldLeftPenaltyStretch, -hl, -py, -px, -py, t);
  add_line(f, "LeftFieldRightPenaltyStretch", LeftFieldRightPenaltyStretch, -hl, py, -px, py, t);
  add_line(f, "RightFieldRightPenaltyStretch", RightFieldRightPenaltyStretch, hl, -py, px, -py, t);
  add_line(f, "RightFieldLeftPenaltyStretch", RightFieldLeftPenaltyStretch, hl, py, px, py, t);

  SSL_FieldCircularArc* circle = f.add_field_arcs();
  circle->set_name("CenterCircle");
  circle->set_type(CenterCircle);
  circle->mutable_center()->set_x(0.0f);
  circle->mutable_center()->set_y(0.0f);
  circle->set_radius(static_cast<float>(f.center_circle_radius()));
  circle->set_a1(0.0f);
  circle->set_a2(static_cast<float>(kFullCircle));
  circle->set_thickness(static_cast<float>(t));

  SSL_GeometryModels& models = *data.mutable_models();
  SSL_BallModelStraightTwoPhase& straight = *models.mutable_straight_two_phase();
  straight.set_acc_slide(-ball.straight.acc_slide);
  straight.set_acc_roll(-ball.straight.acc_roll);
  straight.set_k_switch(ball.straight.k_switch);
  SSL_BallModelChipFixedLoss& chip = *models.mutable_chip_fixed_loss();
  chip.set_damping_xy_first_hop(ball.chip.damping_xy_first_hop);
  chip.set_damping_xy_other_hops(ball.chip.damping_xy_other_hops);
  chip.set_damping_z(ball.chip.damping_z);
  return data;
}

ReceivedGeometry from_geometry_data(const SSL_GeometryData& data, const BallModelParams& defaults) {
  if (!data.has_field()) throw GeometryDataError("SSL_GeometryData.field", "missing (required)");
  const SSL_GeometryFieldSize& f = data.field();

  const double length = required_mm(f.has_field_length(), f.field_length(), "field_length");
  ReceivedGeometry result;
  FieldGeometry& g = result.field;
  g = FieldGeometry::for_division(length >= kDivisionALengthFrom ? Division::kA : Division::kB);
  g.field_length = length;
  g.field_width = required_mm(f.has_field_width(), f.field_width(), "field_width");
  g.goal_width = required_mm(f.has_goal_width(), f.goal_width(), "goal_width");
  g.goal_depth = required_mm(f.has_goal_depth(), f.goal_depth(), "goal_depth");
  g.boundary_width = required_mm(f.has_boundary_width(), f.boundary_width(), "boundary_width");
  g.boundary_width_goal_line =
      f.has_boundary_width_goal_line() ? from_mm(f.boundary_width_goal_line()) : g.boundary_width;
  if (f.has_penalty_area_depth()) g.defense_area_depth = from_mm(f.penalty_area_depth());
  if (f.has_penalty_area_width()) g.defense_area_width = from_mm(f.penalty_area_width());
  if (f.has_center_circle_radius()) g.center_circle_radius = from_mm(f.center_circle_radius());
  if (f.has_line_thickness()) g.line_thickness = from_mm(f.line_thickness());
  if (f.has_goal_center_to_penalty_mark()) {
    g.goal_center_to_penalty_mark = from_mm(f.goal_center_to_penalty_mark());
  }
  if (f.has_goal_height()) g.goal_height = from_mm(f.goal_height());
  if (f.has_ball_radius()) g.ball_radius = from_mm(f.ball_radius());
  if (f.has_max_robot_radius()) g.max_robot_radius = from_mm(f.max_robot_radius());

  if (const auto problem = field_geometry_problem(g)) {
    throw GeometryDataError(kFieldPath + wire_name(problem->field),
                            "expected " + problem->expected + ", got " +
                                number_text(problem->value * kMillimetresPerMetre) + " mm");
  }

  if (!data.has_models()) return result;
  const SSL_GeometryModels& models = data.models();
  if (!models.has_straight_two_phase() && !models.has_chip_fixed_loss()) return result;
  BallModelParams ball = defaults;
  ball.name = kReceivedBallModelName;
  if (models.has_straight_two_phase()) {
    const SSL_BallModelStraightTwoPhase& s = models.straight_two_phase();
    const std::string path = kStraightPath;
    ball.straight.acc_slide =
        deceleration_from(s.has_acc_slide(), s.acc_slide(), path + "acc_slide");
    ball.straight.acc_roll = deceleration_from(s.has_acc_roll(), s.acc_roll(), path + "acc_roll");
    ball.straight.k_switch =
        factor_from(s.has_k_switch(), s.k_switch(), path + "k_switch", /*zero_allowed=*/false);
  }
  if (models.has_chip_fixed_loss()) {
    const SSL_BallModelChipFixedLoss& c = models.chip_fixed_loss();
    const std::string path = kChipPath;
    ball.chip.damping_xy_first_hop = factor_from(
        c.has_damping_xy_first_hop(), c.damping_xy_first_hop(), path + "damping_xy_first_hop");
    ball.chip.damping_xy_other_hops = factor_from(
        c.has_damping_xy_other_hops(), c.damping_xy_other_hops(), path + "damping_xy_other_hops");
    ball.chip.damping_z = factor_from(c.has_damping_z(), c.damping_z(), path + "damping_z");
  }
  if (const auto problem = ball_model_params_problem(ball)) {
    // Only the caller's defaults can be wrong here: every wire value was checked above.
    throw std::invalid_argument("from_geometry_data: defaults: " + *problem);
  }
  result.ball_model = std::move(ball);
  return result;
}

}  // namespace susano
