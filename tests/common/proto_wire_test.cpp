// Wire-format tests of the SSL protocols: exact bytes of serialized messages, and parsing of
// hand-written bytes. Every expected byte string is derived by hand from the protobuf encoding.
//
// Encoding rules used in the derivations (https://protobuf.dev/programming-guides/encoding/):
// - tag = (field_number << 3) | wire_type, itself a varint; wire types: 0 varint, 1 fixed64
//   (double), 2 length-delimited (string, bytes, sub-message, packed repeated), 5 fixed32 (float).
// - varint: 7 bits per byte, least significant group first, high bit set on all but the last byte.
//   Negative int32/int64 are sign-extended to 64 bits (10 bytes); sint64 uses zigzag (2n or -2n-1).
// - float/double: IEEE 754, little-endian. proto2 serializes every field that is set, even to 0 or
//   false, and the C++ serializer writes fields in field-number order.
#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <string>

#include "grSim_Packet.pb.h"
#include "grSim_Robotstatus.pb.h"
#include "messages_robocup_ssl_wrapper.pb.h"
#include "messages_robocup_ssl_wrapper_tracked.pb.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"

namespace {

// Bytes from a list of octets, so that expected encodings read like a hex dump.
std::string bytes(std::initializer_list<std::uint8_t> octets) {
  return std::string(octets.begin(), octets.end());
}

// "0a 5c 08 ..." for readable failure messages.
std::string hex(const std::string& data) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (const char c : data) {
    const auto byte = static_cast<std::uint8_t>(c);
    if (!out.empty()) out += ' ';
    out += kDigits[byte >> 4];
    out += kDigits[byte & 0xF];
  }
  return out;
}

std::string serialize(const google::protobuf::MessageLite& message) {
  EXPECT_TRUE(message.IsInitialized()) << message.InitializationErrorString();
  std::string out;
  EXPECT_TRUE(message.SerializeToString(&out));
  return out;
}

// Float values used below and their little-endian IEEE 754 bytes (sign | exponent+127 | mantissa):
//   1.0f    = 1.0 * 2^0       -> 0x3F800000 -> 00 00 80 3F
//   0.5f    = 1.0 * 2^-1      -> 0x3F000000 -> 00 00 00 3F
//   1500.0f = 1.46484375*2^10 -> exp 137 = 0x89, mantissa .01110111b -> 0x44BB8000 -> 00 80 BB 44
//   -250.0f = -1.953125*2^7   -> exp 134, mantissa .111101b, sign  -> 0xC37A0000 -> 00 00 7A C3
//   320.0f  = 1.25 * 2^8      -> exp 135, mantissa .01b            -> 0x43A00000 -> 00 00 A0 43
//   240.0f  = 1.875 * 2^7     -> exp 134, mantissa .111b           -> 0x43700000 -> 00 00 70 43
//   -1000.0f= -1.953125*2^9   -> exp 136, mantissa .111101b, sign  -> 0xC47A0000 -> 00 00 7A C4
//   500.0f  = 1.953125 * 2^8  -> exp 135, mantissa .111101b        -> 0x43FA0000 -> 00 00 FA 43
const std::string kFloat1 = bytes({0x00, 0x00, 0x80, 0x3F});
const std::string kFloatHalf = bytes({0x00, 0x00, 0x00, 0x3F});
const std::string kFloat1500 = bytes({0x00, 0x80, 0xBB, 0x44});
const std::string kFloatMinus250 = bytes({0x00, 0x00, 0x7A, 0xC3});
const std::string kFloat320 = bytes({0x00, 0x00, 0xA0, 0x43});
const std::string kFloat240 = bytes({0x00, 0x00, 0x70, 0x43});
const std::string kFloatMinus1000 = bytes({0x00, 0x00, 0x7A, 0xC4});
const std::string kFloat500 = bytes({0x00, 0x00, 0xFA, 0x43});

// The detection frame of the wrapper tests, 92 bytes.
std::string expected_detection_frame() {
  // SSL_DetectionBall, 5 fixed32 fields of 5 bytes = 25 bytes.
  const std::string ball = bytes({0x0D}) + kFloat1 +         // confidence (1, fixed32) = 1.0
                           bytes({0x1D}) + kFloat1500 +      // x (3) = 1500 mm
                           bytes({0x25}) + kFloatMinus250 +  // y (4) = -250 mm
                           bytes({0x35}) + kFloat320 +       // pixel_x (6)
                           bytes({0x3D}) + kFloat240;        // pixel_y (7)
  // SSL_DetectionRobot: 5 + 2 + 5 * 5 = 32 bytes.
  const std::string robot = bytes({0x0D}) + kFloat1 +          // confidence (1) = 1.0
                            bytes({0x10, 0x05}) +              // robot_id (2, varint) = 5
                            bytes({0x1D}) + kFloatMinus1000 +  // x (3) = -1000 mm
                            bytes({0x25}) + kFloat500 +        // y (4) = 500 mm
                            bytes({0x2D}) + kFloatHalf +       // orientation (5) = 0.5 rad
                            bytes({0x35}) + kFloat320 +        // pixel_x (6)
                            bytes({0x3D}) + kFloat240;         // pixel_y (7)
  // frame_number (1, varint) = 42; t_capture (2, fixed64 -> tag 0x11) = 1.5 = 1.5 * 2^0
  // -> 0x3FF8000000000000.
  return bytes({0x08, 0x2A}) + bytes({0x11, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF8, 0x3F}) +
         // t_sent (3, tag 0x19) = 2.0 = 1.0 * 2^1 -> 0x4000000000000000
         bytes({0x19, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40}) +
         bytes({0x20, 0x03}) +          // camera_id (4, varint) = 3
         bytes({0x2A, 0x19}) + ball +   // balls (5, length-delimited), 25 bytes
         bytes({0x3A, 0x20}) + robot +  // robots_blue (7), 32 bytes
         // t_capture_camera (8, tag 8 << 3 | 1 = 0x41) = 1.25 -> 0x3FF4000000000000
         bytes({0x41, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF4, 0x3F});
}

TEST(ProtoWire, DetectionFrameExactBytes) {
  SSL_DetectionFrame frame;
  frame.set_frame_number(42);
  frame.set_t_capture(1.5);
  frame.set_t_sent(2.0);
  frame.set_t_capture_camera(1.25);
  frame.set_camera_id(3);
  SSL_DetectionBall* ball = frame.add_balls();
  ball->set_confidence(1.0F);
  ball->set_x(1500.0F);
  ball->set_y(-250.0F);
  ball->set_pixel_x(320.0F);
  ball->set_pixel_y(240.0F);
  SSL_DetectionRobot* robot = frame.add_robots_blue();
  robot->set_confidence(1.0F);
  robot->set_robot_id(5);
  robot->set_x(-1000.0F);
  robot->set_y(500.0F);
  robot->set_orientation(0.5F);
  robot->set_pixel_x(320.0F);
  robot->set_pixel_y(240.0F);

  const std::string expected = expected_detection_frame();
  // 2 + 9 + 9 + 2 + (2 + 25) + (2 + 32) + 9 bytes.
  ASSERT_EQ(expected.size(), 92U);
  EXPECT_EQ(hex(serialize(frame)), hex(expected));
}

TEST(ProtoWire, WrapperPacketWithDetectionAndSource) {
  SSL_WrapperPacket packet;
  SSL_DetectionFrame* frame = packet.mutable_detection();
  frame->set_frame_number(42);
  frame->set_t_capture(1.5);
  frame->set_t_sent(2.0);
  frame->set_t_capture_camera(1.25);
  frame->set_camera_id(3);
  SSL_DetectionBall* ball = frame->add_balls();
  ball->set_confidence(1.0F);
  ball->set_x(1500.0F);
  ball->set_y(-250.0F);
  ball->set_pixel_x(320.0F);
  ball->set_pixel_y(240.0F);
  SSL_DetectionRobot* robot = frame->add_robots_blue();
  robot->set_confidence(1.0F);
  robot->set_robot_id(5);
  robot->set_x(-1000.0F);
  robot->set_y(500.0F);
  robot->set_orientation(0.5F);
  robot->set_pixel_x(320.0F);
  robot->set_pixel_y(240.0F);
  packet.set_source(SSL_SOURCE_OTHER);

  // detection (1, length-delimited): 0A, length 92 = 0x5C; source (3, varint): 18, OTHER = 1.
  const std::string expected =
      bytes({0x0A, 0x5C}) + expected_detection_frame() + bytes({0x18, 0x01});
  EXPECT_EQ(hex(serialize(packet)), hex(expected));
}

TEST(ProtoWire, GeometryDataWithNewFieldsAndBallModels) {
  SSL_GeometryData geometry;
  SSL_GeometryFieldSize* field = geometry.mutable_field();
  field->set_field_length(12000);
  field->set_field_width(9000);
  field->set_goal_width(1800);
  field->set_goal_depth(180);
  field->set_boundary_width(300);
  field->set_center_circle_radius(500);
  field->set_goal_height(155);
  field->set_ball_radius(21.5F);
  field->set_max_robot_radius(90.0F);
  field->set_boundary_width_goal_line(400);
  field->set_goal_substitution_area_width(1000);
  SSL_BallModelStraightTwoPhase* straight = geometry.mutable_models()->mutable_straight_two_phase();
  straight->set_acc_slide(-3.0);
  straight->set_acc_roll(-0.25);
  straight->set_k_switch(0.625);
  SSL_BallModelChipFixedLoss* chip = geometry.mutable_models()->mutable_chip_fixed_loss();
  chip->set_damping_xy_first_hop(0.75);
  chip->set_damping_xy_other_hops(0.875);
  chip->set_damping_z(0.5);

  const std::string field_bytes =
      bytes({0x08, 0xE0, 0x5D}) +  // field_length (1) = 12000 = 93 * 128 + 96 -> E0 5D
      bytes({0x10, 0xA8, 0x46}) +  // field_width (2) = 9000 = 70 * 128 + 40 -> A8 46
      bytes({0x18, 0x88, 0x0E}) +  // goal_width (3) = 1800 = 14 * 128 + 8 -> 88 0E
      bytes({0x20, 0xB4, 0x01}) +  // goal_depth (4) = 180 = 1 * 128 + 52 -> B4 01
      bytes({0x28, 0xAC, 0x02}) +  // boundary_width (5) = 300 = 2 * 128 + 44 -> AC 02
      bytes({0x50, 0xF4, 0x03}) +  // center_circle_radius (10, tag 80) = 500 = 3 * 128 + 116
      bytes({0x68, 0x9B, 0x01}) +  // goal_height (13, tag 104) = 155 = 1 * 128 + 27
      // ball_radius (14, fixed32: tag 14 << 3 | 5 = 117 = 0x75) = 21.5f = 1.34375 * 2^4
      //   -> exp 131, mantissa .01011b -> 0x41AC0000
      bytes({0x75, 0x00, 0x00, 0xAC, 0x41}) +
      // max_robot_radius (15, tag 125 = 0x7D) = 90.0f = 1.40625 * 2^6 -> 0x42B40000
      bytes({0x7D, 0x00, 0x00, 0xB4, 0x42}) +
      // boundary_width_goal_line (16): tag 128 needs two bytes 80 01; 400 = 3 * 128 + 16 -> 90 03
      bytes({0x80, 0x01, 0x90, 0x03}) +
      // goal_substitution_area_width (17): tag 136 -> 88 01; 1000 = 7 * 128 + 104 -> E8 07
      bytes({0x88, 0x01, 0xE8, 0x07});
  ASSERT_EQ(field_bytes.size(), 0x27U);  // 7 * 3 + 2 * 5 + 2 * 4 = 39

  // Doubles (exp + 1023): -3.0 = -1.5 * 2^1 -> 0xC008000000000000; -0.25 = -2^-2 -> 0xBFD0...;
  // 0.625 = 1.25 * 2^-1 -> 0x3FE4...; 0.75 -> 0x3FE8...; 0.875 -> 0x3FEC...; 0.5 -> 0x3FE0....
  const std::string straight_bytes =
      bytes({0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x08, 0xC0}) +  // acc_slide (1)
      bytes({0x11, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xD0, 0xBF}) +  // acc_roll (2)
      bytes({0x19, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE4, 0x3F});   // k_switch (3)
  const std::string chip_bytes =
      bytes({0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE8, 0x3F}) +  // damping_xy_first_hop
      bytes({0x11, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xEC, 0x3F}) +  // damping_xy_other_hops
      bytes({0x19, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F});   // damping_z
  // SSL_GeometryModels: straight_two_phase (1) and chip_fixed_loss (2), 27 bytes each -> 58.
  const std::string models_bytes =
      bytes({0x0A, 0x1B}) + straight_bytes + bytes({0x12, 0x1B}) + chip_bytes;
  // SSL_GeometryData: field (1) 39 bytes, models (3, tag 0x1A) 58 = 0x3A bytes.
  const std::string expected =
      bytes({0x0A, 0x27}) + field_bytes + bytes({0x1A, 0x3A}) + models_bytes;
  EXPECT_EQ(hex(serialize(geometry)), hex(expected));
}

TEST(ProtoWire, RefereeExactBytes) {
  Referee referee;
  referee.set_source_identifier("susano");
  referee.set_match_type(FRIENDLY);
  referee.set_packet_timestamp(1767225600000000U);  // 2026-01-01T00:00:00Z in UNIX microseconds
  referee.set_stage(Referee::NORMAL_FIRST_HALF);
  referee.set_stage_time_left(-2000000);
  referee.set_command(Referee::BALL_PLACEMENT_BLUE);
  referee.set_command_counter(7);
  referee.set_command_timestamp(1767225600000000U);
  Referee::TeamInfo* yellow = referee.mutable_yellow();
  yellow->set_name("Susano");
  yellow->set_score(1);
  yellow->set_red_cards(0);
  yellow->add_yellow_card_times(1000000);
  yellow->add_yellow_card_times(5000);
  yellow->set_yellow_cards(2);
  yellow->set_timeouts(4);
  yellow->set_timeout_time(300000000);
  yellow->set_goalkeeper(0);
  yellow->set_can_place_ball(true);
  yellow->set_max_allowed_bots(11);
  yellow->set_hull_color(HULL_COLOR_DARK);
  Referee::TeamInfo* blue = referee.mutable_blue();
  blue->set_name("ER-Force");
  blue->set_score(0);
  blue->set_red_cards(0);
  blue->set_yellow_cards(0);
  blue->set_timeouts(4);
  blue->set_timeout_time(300000000);
  blue->set_goalkeeper(1);
  referee.mutable_designated_position()->set_x(1500.0F);
  referee.mutable_designated_position()->set_y(-250.0F);
  referee.set_blue_team_on_positive_half(true);
  referee.set_next_command(Referee::DIRECT_FREE_BLUE);
  referee.set_current_action_time_remaining(-1);
  GameEvent* event = referee.add_game_events();
  event->set_type(GameEvent::GOAL);
  event->add_origin("Susano");
  GameEvent::Goal* goal = event->mutable_goal();
  goal->set_by_team(BLUE);
  goal->set_kicking_team(BLUE);
  goal->set_kicking_bot(3);
  goal->mutable_location()->set_x(4.5F);
  goal->mutable_location()->set_y(0.25F);

  // 1767225600000000 = 0x0006474846204000; 7-bit groups from the low end:
  // 0x00 0x00 0x01 0x31 0x04 0x69 0x11 0x03 -> 80 80 81 B1 84 E9 91 03.
  const std::string timestamp = bytes({0x80, 0x80, 0x81, 0xB1, 0x84, 0xE9, 0x91, 0x03});
  // 300000000 = 1 * 2^28 + 15 * 2^21 + 6 * 2^14 + 70 * 2^7 + 0 -> 80 C6 86 8F 01.
  const std::string timeout_time = bytes({0x38, 0x80, 0xC6, 0x86, 0x8F, 0x01});  // field 7
  const std::string yellow_bytes =
      bytes({0x0A, 0x06, 'S', 'u', 's', 'a', 'n', 'o'}) +  // name (1)
      bytes({0x10, 0x01}) +                                // score (2) = 1
      bytes({0x18, 0x00}) +                                // red_cards (3) = 0, set so written
      // yellow_card_times (4, packed -> one length-delimited field, tag 0x22): 5 bytes of varints
      // 1000000 = 61 * 2^14 + 4 * 2^7 + 64 -> C0 84 3D; 5000 = 39 * 128 + 8 -> 88 27.
      bytes({0x22, 0x05, 0xC0, 0x84, 0x3D, 0x88, 0x27}) +
      bytes({0x28, 0x02}) +               // yellow_cards (5) = 2
      bytes({0x30, 0x04}) +               // timeouts (6) = 4
      timeout_time +                      // timeout_time (7) = 300 s in us
      bytes({0x40, 0x00}) +               // goalkeeper (8) = 0
      bytes({0x60, 0x01}) +               // can_place_ball (12, tag 96) = true
      bytes({0x68, 0x0B}) +               // max_allowed_bots (13, tag 104) = 11
      bytes({0x98, 0x01, 0x01});          // hull_color (19, tag 152 -> 98 01) = DARK (1)
  ASSERT_EQ(yellow_bytes.size(), 0x26U);  // 38
  const std::string blue_bytes =
      bytes({0x0A, 0x08, 'E', 'R', '-', 'F', 'o', 'r', 'c', 'e'}) +  // name (1)
      bytes({0x10, 0x00, 0x18, 0x00, 0x28, 0x00, 0x30, 0x04}) +      // score, red, yellow, timeouts
      timeout_time + bytes({0x40, 0x01});                            // goalkeeper (8) = 1
  ASSERT_EQ(blue_bytes.size(), 0x1AU);                               // 26

  // GameEvent: fields in number order goal (8), type (40), origin (41).
  const std::string goal_bytes =
      bytes({0x08, 0x02}) +  // by_team (1) = BLUE (2)
      bytes({0x10, 0x03}) +  // kicking_bot (2) = 3
      // location (3): Vector2 {x = 4.5f = 1.125 * 2^2 -> 0x40900000, y = 0.25f -> 0x3E800000}
      bytes({0x1A, 0x0A, 0x0D, 0x00, 0x00, 0x90, 0x40, 0x15, 0x00, 0x00, 0x80, 0x3E}) +
      bytes({0x30, 0x02});  // kicking_team (6) = BLUE
  const std::string event_bytes =
      bytes({0x42, 0x12}) + goal_bytes +  // goal: oneof member 8, tag 8 << 3 | 2 = 0x42, 18 bytes
      bytes({0xC0, 0x02, 0x08}) +         // type (40): tag 320 = 2 * 128 + 64 -> C0 02; GOAL = 8
      // origin (41): tag 41 << 3 | 2 = 330 = 2 * 128 + 74 -> CA 02
      bytes({0xCA, 0x02, 0x06, 'S', 'u', 's', 'a', 'n', 'o'});
  ASSERT_EQ(event_bytes.size(), 0x20U);  // 20 + 3 + 9 = 32

  const std::string expected =
      bytes({0x08}) + timestamp +  // packet_timestamp (1)
      bytes({0x10, 0x01}) +        // stage (2) = NORMAL_FIRST_HALF
      // stage_time_left (3, sint64) = -2000000 -> zigzag 3999999
      //   = 1 * 2^21 + 116 * 2^14 + 17 * 2^7 + 127 -> FF 91 F4 01
      bytes({0x18, 0xFF, 0x91, 0xF4, 0x01}) +
      bytes({0x20, 0x11}) +                 // command (4) = BALL_PLACEMENT_BLUE (17)
      bytes({0x28, 0x07}) +                 // command_counter (5) = 7
      bytes({0x30}) + timestamp +           // command_timestamp (6)
      bytes({0x3A, 0x26}) + yellow_bytes +  // yellow (7), 38 bytes
      bytes({0x42, 0x1A}) + blue_bytes +    // blue (8), 26 bytes
      // designated_position (9): Point {x = 1500 mm, y = -250 mm}, 10 bytes
      bytes({0x4A, 0x0A, 0x0D}) + kFloat1500 + bytes({0x15}) + kFloatMinus250 +
      bytes({0x50, 0x01}) +  // blue_team_on_positive_half (10) = true
      bytes({0x60, 0x09}) +  // next_command (12) = DIRECT_FREE_BLUE (9)
      // current_action_time_remaining (15, int64, tag 120) = -1: sign-extended, 10 bytes
      bytes({0x78, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01}) +
      bytes({0x82, 0x01, 0x20}) + event_bytes +  // game_events (16, tag 130 -> 82 01), 32 bytes
      // source_identifier (18, tag 146 -> 92 01)
      bytes({0x92, 0x01, 0x06, 's', 'u', 's', 'a', 'n', 'o'}) +
      bytes({0x98, 0x01, 0x03});  // match_type (19, tag 152) = FRIENDLY (3)
  EXPECT_EQ(hex(serialize(referee)), hex(expected));
}

TEST(ProtoWire, RobotControlWithLocalVelocityExactBytes) {
  sslsim::RobotControl control;
  sslsim::RobotCommand* command = control.add_robot_commands();
  command->set_id(1);
  sslsim::MoveLocalVelocity* local = command->mutable_move_command()->mutable_local_velocity();
  local->set_forward(1.5F);
  local->set_left(-0.5F);
  local->set_angular(2.0F);
  command->set_kick_speed(6.5F);
  command->set_kick_angle(45.0F);
  command->set_dribbler_speed(1000.0F);

  const std::string local_bytes =
      bytes({0x0D, 0x00, 0x00, 0xC0, 0x3F}) +  // forward (1) = 1.5f = 1.5 * 2^0 -> 0x3FC00000
      bytes({0x15, 0x00, 0x00, 0x00, 0xBF}) +  // left (2) = -0.5f -> 0xBF000000
      bytes({0x1D, 0x00, 0x00, 0x00, 0x40});   // angular (3) = 2.0f -> 0x40000000
  const std::string command_bytes =
      bytes({0x08, 0x01}) +  // id (1) = 1
      // move_command (2, 17 bytes) -> local_velocity (2 of the oneof, 15 bytes)
      bytes({0x12, 0x11, 0x12, 0x0F}) + local_bytes +
      bytes({0x1D, 0x00, 0x00, 0xD0, 0x40}) +  // kick_speed (3) = 6.5f = 1.625 * 2^2 [m/s]
      bytes({0x25, 0x00, 0x00, 0x34, 0x42}) +  // kick_angle (4) = 45.0f = 1.40625 * 2^5 [deg]
      bytes({0x2D, 0x00, 0x00, 0x7A, 0x44});   // dribbler_speed (5) = 1000.0f [rpm]
  ASSERT_EQ(command_bytes.size(), 0x24U);      // 2 + 2 + 17 + 3 * 5 = 36
  const std::string expected = bytes({0x0A, 0x24}) + command_bytes;  // robot_commands (1)
  EXPECT_EQ(hex(serialize(control)), hex(expected));
}

TEST(ProtoWire, SimulatorCommandWithTeleportBallAndRobot) {
  sslsim::SimulatorCommand command;
  sslsim::TeleportBall* ball = command.mutable_control()->mutable_teleport_ball();
  ball->set_x(1.0F);
  ball->set_y(-2.0F);
  ball->set_z(0.0F);
  ball->set_vx(0.5F);
  ball->set_vy(-0.25F);
  ball->set_teleport_safely(true);
  ball->set_roll(false);
  ball->set_by_force(true);
  sslsim::TeleportRobot* robot = command.mutable_control()->add_teleport_robot();
  robot->mutable_id()->set_id(3);
  robot->mutable_id()->set_team(YELLOW);
  robot->set_x(-1.0F);
  robot->set_present(true);

  const std::string ball_bytes =
      bytes({0x0D}) + kFloat1 +                // x (1) = 1.0 m
      bytes({0x15, 0x00, 0x00, 0x00, 0xC0}) +  // y (2) = -2.0f -> 0xC0000000
      bytes({0x1D, 0x00, 0x00, 0x00, 0x00}) +  // z (3) = 0, written because it is set
      bytes({0x25}) + kFloatHalf +             // vx (4) = 0.5 m/s
      bytes({0x2D, 0x00, 0x00, 0x80, 0xBE}) +  // vy (5) = -0.25f -> 0xBE800000
      bytes({0x38, 0x01}) +                    // teleport_safely (7) = true
      bytes({0x40, 0x00}) +                    // roll (8) = false, written because it is set
      bytes({0x48, 0x01});                     // by_force (9) = true
  ASSERT_EQ(ball_bytes.size(), 0x1FU);         // 5 * 5 + 3 * 2 = 31
  const std::string robot_bytes =
      bytes({0x0A, 0x04, 0x08, 0x03, 0x10, 0x01}) +  // id (1): RobotId {id 3, team YELLOW (1)}
      bytes({0x15, 0x00, 0x00, 0x80, 0xBF}) +        // x (2) = -1.0f -> 0xBF800000
      bytes({0x40, 0x01});                           // present (8) = true
  // SimulatorControl: teleport_ball (1) 31 bytes, teleport_robot (2) 13 bytes -> 48 = 0x30.
  const std::string control_bytes =
      bytes({0x0A, 0x1F}) + ball_bytes + bytes({0x12, 0x0D}) + robot_bytes;
  const std::string expected = bytes({0x0A, 0x30}) + control_bytes;  // control (1)
  EXPECT_EQ(hex(serialize(command)), hex(expected));
}

TEST(ProtoWire, GrSimPacketExactBytes) {
  grSim_Packet packet;
  grSim_Commands* commands = packet.mutable_commands();
  commands->set_timestamp(12.5);
  commands->set_isteamyellow(true);
  grSim_Robot_Command* robot = commands->add_robot_commands();
  robot->set_id(0);
  robot->set_kickspeedx(4.0F);
  robot->set_kickspeedz(0.0F);
  robot->set_veltangent(1.0F);
  robot->set_velnormal(0.0F);
  robot->set_velangular(-1.0F);
  robot->set_spinner(true);
  robot->set_wheelsspeed(false);
  grSim_RobotReplacement* replacement = packet.mutable_replacement()->add_robots();
  replacement->set_x(-1.0);
  replacement->set_y(0.5);
  replacement->set_dir(90.0);
  replacement->set_id(3);
  replacement->set_yellowteam(false);
  replacement->set_turnon(true);

  const std::string zero_float = bytes({0x00, 0x00, 0x00, 0x00});
  const std::string robot_bytes =
      bytes({0x08, 0x00}) +                    // id (1) = 0
      bytes({0x15, 0x00, 0x00, 0x80, 0x40}) +  // kickspeedx (2) = 4.0f = 2^2 -> 0x40800000
      bytes({0x1D}) + zero_float +             // kickspeedz (3) = 0
      bytes({0x25}) + kFloat1 +                // veltangent (4) = 1.0
      bytes({0x2D}) + zero_float +             // velnormal (5) = 0
      bytes({0x35, 0x00, 0x00, 0x80, 0xBF}) +  // velangular (6) = -1.0f
      bytes({0x38, 0x01, 0x40, 0x00});         // spinner (7) = true, wheelsspeed (8) = false
  ASSERT_EQ(robot_bytes.size(), 0x1FU);        // 2 + 5 * 5 + 2 + 2 = 31
  const std::string commands_bytes =
      // timestamp (1, double) = 12.5 = 1.5625 * 2^3 -> exp 1026 = 0x402, mantissa .1001b
      //   -> 0x4029000000000000
      bytes({0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x29, 0x40}) +
      bytes({0x10, 0x01}) +               // isteamyellow (2) = true
      bytes({0x1A, 0x1F}) + robot_bytes;  // robot_commands (3), 31 bytes
  const std::string replacement_bytes =
      bytes({0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0xBF}) +  // x (1) = -1.0
      bytes({0x11, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F}) +  // y (2) = 0.5
      // dir (3) = 90.0 = 1.40625 * 2^6 -> exp 1029 = 0x405, mantissa .01101b -> 0x4056800000000000
      bytes({0x19, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x56, 0x40}) +
      bytes({0x20, 0x03, 0x28, 0x00, 0x30, 0x01});  // id (4) = 3, yellowteam (5), turnon (6)
  ASSERT_EQ(replacement_bytes.size(), 0x21U);       // 3 * 9 + 3 * 2 = 33
  const std::string expected =
      bytes({0x0A, 0x2C}) + commands_bytes +  // commands (1), 44 bytes
                                              // replacement (2), 35 bytes -> robots (2), 33 bytes
      bytes({0x12, 0x23, 0x12, 0x21}) + replacement_bytes;
  EXPECT_EQ(hex(serialize(packet)), hex(expected));
}

// ---- Parsing hand-written bytes ----

TEST(ProtoWire, ParsesWrapperInAnyFieldOrderAndKeepsUnknownFields) {
  const std::string robot =                    // SSL_DetectionRobot, 25 bytes
      bytes({0x0D}) + kFloatHalf +             // confidence = 0.5
      bytes({0x1D, 0x00, 0x00, 0x7A, 0x44}) +  // x = 1000 mm
      bytes({0x25}) + kFloatMinus1000 +        // y = -1000 mm
      bytes({0x35, 0x00, 0x00, 0x00, 0x00, 0x3D, 0x00, 0x00, 0x00, 0x00});  // pixel_x, pixel_y
  const std::string frame =  // fields deliberately not in number order
      bytes({0x20, 0x01}) +  // camera_id = 1
      bytes({0x08, 0x07}) +  // frame_number = 7
      bytes({0x11, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F}) +  // t_capture = 1.0
      bytes({0x19, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40}) +  // t_sent = 2.0
      bytes({0x32, 0x19}) + robot;                        // robots_yellow (6), 25 bytes
  ASSERT_EQ(frame.size(), 0x31U);                         // 2 + 2 + 9 + 9 + 27 = 49
  const std::string wire = bytes({0x18, 0x04}) +          // source = SSL_SOURCE_GRSIM
                           bytes({0x0A, 0x31}) + frame +  // detection
                           bytes({0x78, 0x01});           // unknown field 15 = 1

  SSL_WrapperPacket packet;
  ASSERT_TRUE(packet.ParseFromString(wire));
  EXPECT_EQ(packet.source(), SSL_SOURCE_GRSIM);
  ASSERT_TRUE(packet.has_detection());
  EXPECT_FALSE(packet.has_geometry());
  const SSL_DetectionFrame& parsed = packet.detection();
  EXPECT_EQ(parsed.frame_number(), 7U);
  EXPECT_EQ(parsed.camera_id(), 1U);
  EXPECT_EQ(parsed.t_capture(), 1.0);
  EXPECT_EQ(parsed.t_sent(), 2.0);
  EXPECT_FALSE(parsed.has_t_capture_camera());  // an older sender without field 8
  EXPECT_EQ(parsed.balls_size(), 0);
  EXPECT_EQ(parsed.robots_blue_size(), 0);
  ASSERT_EQ(parsed.robots_yellow_size(), 1);
  EXPECT_EQ(parsed.robots_yellow(0).confidence(), 0.5F);
  EXPECT_EQ(parsed.robots_yellow(0).x(), 1000.0F);
  EXPECT_EQ(parsed.robots_yellow(0).y(), -1000.0F);
  EXPECT_FALSE(parsed.robots_yellow(0).has_robot_id());
  // A newer sender's unknown field survives parsing (and re-serialization).
  EXPECT_EQ(packet.GetReflection()->GetUnknownFields(packet).field_count(), 1);
}

TEST(ProtoWire, ParsesRefereeWithUnpackedCardTimesAndGameEvent) {
  // TeamInfo "Y": yellow_card_times written unpacked (one varint field per element, tag 0x20);
  // a proto2 parser must accept both encodings of a packed field.
  const std::string yellow = bytes({0x0A, 0x01, 'Y', 0x10, 0x00, 0x18, 0x00}) +
                             bytes({0x20, 0x64}) +        // yellow_card_times += 100
                             bytes({0x20, 0xC8, 0x01}) +  // yellow_card_times += 200
                             bytes({0x28, 0x02, 0x30, 0x00, 0x38, 0x00, 0x40, 0x05});
  ASSERT_EQ(yellow.size(), 0x14U);  // 20
  const std::string blue = bytes(
      {0x0A, 0x01, 'B', 0x10, 0x00, 0x18, 0x00, 0x28, 0x00, 0x30, 0x00, 0x38, 0x00, 0x40, 0x00});
  ASSERT_EQ(blue.size(), 0x0FU);  // 15
  // GameEvent: type (40) = BALL_LEFT_FIELD_TOUCH_LINE (6), oneof ball_left_field_touch_line (6,
  // tag 0x32) = {by_team (1) = YELLOW, by_bot (2) = 4}.
  const std::string event = bytes({0xC0, 0x02, 0x06, 0x32, 0x04, 0x08, 0x01, 0x10, 0x04});
  const std::string wire = bytes({0x08, 0x01,     // packet_timestamp = 1
                                  0x10, 0x00,     // stage = NORMAL_FIRST_HALF_PRE
                                  0x20, 0x01,     // command = STOP
                                  0x28, 0x00,     // command_counter = 0
                                  0x30, 0x00}) +  // command_timestamp = 0
                           bytes({0x3A, 0x14}) +
                           yellow + bytes({0x42, 0x0F}) + blue + bytes({0x82, 0x01, 0x09}) + event;

  Referee referee;
  ASSERT_TRUE(referee.ParseFromString(wire));
  EXPECT_EQ(referee.packet_timestamp(), 1U);
  EXPECT_EQ(referee.stage(), Referee::NORMAL_FIRST_HALF_PRE);
  EXPECT_EQ(referee.command(), Referee::STOP);
  EXPECT_EQ(referee.yellow().name(), "Y");
  ASSERT_EQ(referee.yellow().yellow_card_times_size(), 2);
  EXPECT_EQ(referee.yellow().yellow_card_times(0), 100U);
  EXPECT_EQ(referee.yellow().yellow_card_times(1), 200U);
  EXPECT_EQ(referee.yellow().goalkeeper(), 5U);
  EXPECT_EQ(referee.blue().name(), "B");
  EXPECT_FALSE(referee.has_match_type());
  EXPECT_EQ(referee.match_type(), UNKNOWN_MATCH);  // the declared default
  EXPECT_FALSE(referee.has_designated_position());
  ASSERT_EQ(referee.game_events_size(), 1);
  const GameEvent& parsed = referee.game_events(0);
  EXPECT_EQ(parsed.type(), GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  ASSERT_EQ(parsed.event_case(), GameEvent::kBallLeftFieldTouchLine);
  EXPECT_EQ(parsed.ball_left_field_touch_line().by_team(), YELLOW);
  EXPECT_EQ(parsed.ball_left_field_touch_line().by_bot(), 4U);
}

TEST(ProtoWire, ParsesRobotControlWithGlobalAndWheelVelocities) {
  const std::string global =  // MoveGlobalVelocity {x 1.0, y 0, angular 0.5}, 15 bytes
      bytes({0x0D}) + kFloat1 + bytes({0x15, 0x00, 0x00, 0x00, 0x00, 0x1D}) + kFloatHalf;
  const std::string minus_one = bytes({0x00, 0x00, 0x80, 0xBF});
  const std::string wheels =  // MoveWheelVelocity {1, 1, -1, -1}, 20 bytes
      bytes({0x0D}) + kFloat1 + bytes({0x15}) + kFloat1 + bytes({0x1D}) + minus_one +
      bytes({0x25}) + minus_one;
  const std::string wire =
      // robot 2: move_command (17 bytes) -> global_velocity (oneof 3, tag 0x1A)
      bytes({0x0A, 0x15, 0x08, 0x02, 0x12, 0x11, 0x1A, 0x0F}) + global +
      // robot 3: move_command (22 bytes) -> wheel_velocity (oneof 1, tag 0x0A)
      bytes({0x0A, 0x1A, 0x08, 0x03, 0x12, 0x16, 0x0A, 0x14}) + wheels;

  sslsim::RobotControl control;
  ASSERT_TRUE(control.ParseFromString(wire));
  ASSERT_EQ(control.robot_commands_size(), 2);
  const sslsim::RobotCommand& first = control.robot_commands(0);
  EXPECT_EQ(first.id(), 2U);
  ASSERT_EQ(first.move_command().command_case(), sslsim::RobotMoveCommand::kGlobalVelocity);
  EXPECT_EQ(first.move_command().global_velocity().x(), 1.0F);
  EXPECT_EQ(first.move_command().global_velocity().y(), 0.0F);
  EXPECT_EQ(first.move_command().global_velocity().angular(), 0.5F);
  EXPECT_FALSE(first.has_kick_speed());
  EXPECT_FALSE(first.has_kick_angle());
  EXPECT_EQ(first.kick_angle(), 0.0F);  // declared default
  const sslsim::RobotCommand& second = control.robot_commands(1);
  EXPECT_EQ(second.id(), 3U);
  ASSERT_EQ(second.move_command().command_case(), sslsim::RobotMoveCommand::kWheelVelocity);
  EXPECT_EQ(second.move_command().wheel_velocity().front_right(), 1.0F);
  EXPECT_EQ(second.move_command().wheel_velocity().back_right(), 1.0F);
  EXPECT_EQ(second.move_command().wheel_velocity().back_left(), -1.0F);
  EXPECT_EQ(second.move_command().wheel_velocity().front_left(), -1.0F);
}

TEST(ProtoWire, ParsesTrackedRobotIdAsEitherVariant) {
  // RobotId {id (1) = 3, team (2) = 2}: the ssl-vision variant writes team_color = TEAM_COLOR_BLUE
  // (2) with exactly these bytes, so the game-controller variant reads it as BLUE.
  const std::string robot = bytes({0x0A, 0x04, 0x08, 0x03, 0x10, 0x02}) +  // robot_id (1)
                            bytes({0x12, 0x0A, 0x0D}) + kFloat1 +
                            bytes({0x15, 0x00, 0x00, 0x80, 0xBF}) +  // pos (2)
                            bytes({0x1D, 0x00, 0x00, 0x00, 0x00});   // orientation (3)
  ASSERT_EQ(robot.size(), 0x17U);                                    // 6 + 12 + 5 = 23
  const std::string frame =
      bytes({0x08, 0x01}) +                                            // frame_number = 1
      bytes({0x11, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F}) +  // timestamp = 0.5 s
      bytes({0x22, 0x17}) + robot;                                     // robots (4)
  const std::string wire = bytes({0x0A, 0x01, 'u'}) +                  // uuid (1) = "u"
                           bytes({0x1A, 0x24}) + frame;  // tracked_frame (3), 36 bytes

  TrackerWrapperPacket packet;
  ASSERT_TRUE(packet.ParseFromString(wire));
  EXPECT_EQ(packet.uuid(), "u");
  ASSERT_EQ(packet.tracked_frame().robots_size(), 1);
  const TrackedRobot& parsed = packet.tracked_frame().robots(0);
  EXPECT_EQ(parsed.robot_id().id(), 3U);
  EXPECT_EQ(parsed.robot_id().team(), BLUE);
  EXPECT_EQ(parsed.pos().x(), 1.0F);
  EXPECT_EQ(parsed.pos().y(), -1.0F);
  EXPECT_EQ(packet.tracked_frame().timestamp(), 0.5);
}

TEST(ProtoWire, ParsesGrSimRobotStatusWithNegativeInt32) {
  // robot_id (1, int32) = -1: sign-extended to 64 bits, 10 bytes FF x 9 then 01.
  const std::string status = bytes({0x08, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
                                    0x01, 0x10, 0x01, 0x18, 0x00, 0x20, 0x01});
  const std::string wire = bytes({0x0A, 0x11}) + status;  // robots_status (1), 17 bytes
  Robots_Status parsed;
  ASSERT_TRUE(parsed.ParseFromString(wire));
  ASSERT_EQ(parsed.robots_status_size(), 1);
  EXPECT_EQ(parsed.robots_status(0).robot_id(), -1);
  EXPECT_TRUE(parsed.robots_status(0).infrared());
  EXPECT_FALSE(parsed.robots_status(0).flat_kick());
  EXPECT_TRUE(parsed.robots_status(0).chip_kick());
}

TEST(ProtoWire, RejectsMissingRequiredFieldsAndTruncatedInput) {
  // SSL_DetectionFrame with frame_number, t_capture and camera_id but no t_sent (required).
  const std::string without_t_sent =
      bytes({0x08, 0x01, 0x11, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F, 0x20, 0x00});
  SSL_DetectionFrame frame;
  EXPECT_FALSE(frame.ParseFromString(without_t_sent));
  EXPECT_TRUE(frame.ParsePartialFromString(without_t_sent));
  EXPECT_FALSE(frame.IsInitialized());
  // A length that runs past the end of the buffer: detection claims 0x5C bytes, 2 follow.
  SSL_WrapperPacket packet;
  EXPECT_FALSE(packet.ParseFromString(bytes({0x0A, 0x5C, 0x08, 0x01})));
  // A varint that never ends.
  EXPECT_FALSE(packet.ParseFromString(bytes({0x18, 0xFF, 0xFF})));
}

}  // namespace
