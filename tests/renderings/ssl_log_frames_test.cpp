// SSL log files as trace frames: cameras merged per cycle, the referee and the geometry applied.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/field_geometry_proto.h"
#include "common/ssl_log.h"
#include "common/trace.h"
#include "messages_robocup_ssl_wrapper.pb.h"
#include "renderings/frame_sequence.h"
#include "renderings/png_io.h"
#include "renderings/ssl_log_frames.h"
#include "ssl_gc_referee_message.pb.h"
#include "test_support.h"

namespace susano::render {
namespace {

using testing::TempDir;

constexpr double kCapture0 = 1700000000.0;  // [s] UNIX time of the first capture
constexpr double kPeriod = 0.016;           // [s]

void add_robot(google::protobuf::RepeatedPtrField<SSL_DetectionRobot>* robots, unsigned id,
               float x_mm, float y_mm, float orientation, float confidence) {
  SSL_DetectionRobot* r = robots->Add();
  r->set_confidence(confidence);
  r->set_robot_id(id);
  r->set_x(x_mm);
  r->set_y(y_mm);
  r->set_orientation(orientation);
  r->set_pixel_x(0);
  r->set_pixel_y(0);
}

SSL_WrapperPacket detection(unsigned camera, unsigned frame_number, double t_capture) {
  SSL_WrapperPacket packet;
  SSL_DetectionFrame* d = packet.mutable_detection();
  d->set_frame_number(frame_number);
  d->set_t_capture(t_capture);
  d->set_t_sent(t_capture + 0.005);
  d->set_camera_id(camera);
  return packet;
}

void add_ball(SSL_WrapperPacket& packet, float x_mm, float y_mm, float confidence) {
  SSL_DetectionBall* b = packet.mutable_detection()->add_balls();
  b->set_confidence(confidence);
  b->set_x(x_mm);
  b->set_y(y_mm);
  b->set_pixel_x(0);
  b->set_pixel_y(0);
}

Referee referee_message(Referee::Command command, unsigned blue_score) {
  Referee r;
  r.set_packet_timestamp(0);
  r.set_stage(Referee::NORMAL_SECOND_HALF);
  r.set_stage_time_left(123500000);  // [us]
  r.set_command(command);
  r.set_command_counter(1);
  r.set_command_timestamp(0);
  for (Referee::TeamInfo* team : {r.mutable_yellow(), r.mutable_blue()}) {
    team->set_name("team");
    team->set_score(0);
    team->set_red_cards(0);
    team->set_yellow_cards(0);
    team->set_timeouts(4);
    team->set_timeout_time(300000000);
    team->set_goalkeeper(0);
  }
  r.mutable_blue()->set_score(blue_score);
  r.mutable_designated_position()->set_x(1500.0f);
  r.mutable_designated_position()->set_y(-500.0f);
  return r;
}

// Three cycles of two cameras. Robot blue 2 is in both cameras' overlap; the ball is seen by
// camera 1 only in cycle 0. A geometry packet (Division A) arrives after the first cycle and a
// referee message before the second.
void write_log(const std::string& path) {
  SslLogWriter log(path);
  std::int64_t ns = 1;
  for (int cycle = 0; cycle < 3; ++cycle) {
    const double t = kCapture0 + cycle * kPeriod;
    SSL_WrapperPacket c0 = detection(0, cycle, t);
    add_robot(c0.mutable_detection()->mutable_robots_blue(), 2, -100.0f, 200.0f, 0.5f, 0.6f);
    add_robot(c0.mutable_detection()->mutable_robots_yellow(), 7, -3000.0f, 0.0f, 3.0f, 0.9f);
    add_ball(c0, 500.0f, 500.0f, 0.4f);
    SSL_WrapperPacket c1 = detection(1, cycle, t + 0.002);  // cameras are not synchronised
    add_robot(c1.mutable_detection()->mutable_robots_blue(), 2, -110.0f, 210.0f, 0.4f, 0.9f);
    add_robot(c1.mutable_detection()->mutable_robots_blue(), 99, 0.0f, 0.0f, 0.0f, 1.0f);  // bad id
    if (cycle == 0) add_ball(c1, 1000.0f, -250.0f, 0.95f);
    log.write(ns++, SslLogMessageType::kVision2014, c0);
    log.write(ns++, SslLogMessageType::kVision2014, c1);
    if (cycle == 0) {
      SSL_WrapperPacket geometry;
      *geometry.mutable_geometry() =
          to_geometry_data(FieldGeometry::division_a(), BallModelParams{});
      log.write(ns++, SslLogMessageType::kVision2014, geometry);
      log.write(ns++, SslLogMessageType::kReferee2013,
                referee_message(Referee::DIRECT_FREE_YELLOW, 3));
      log.write(ns++, SslLogMessageType::kVision2014, std::string_view("\xff\xff garbage"));
    }
  }
  log.close();
}

TEST(SslLogFrames, DetectsTheInputKind) {
  TempDir dir("kind");
  write_log(dir.file("game.log"));
  EXPECT_EQ(detect_input_kind(dir.file("game.log")), InputKind::kSslLog);
  std::ofstream(dir.file("trace.jsonl")) << "{\"t\": 0}\n";
  EXPECT_EQ(detect_input_kind(dir.file("trace.jsonl")), InputKind::kTrace);
  std::ofstream(dir.file("game.log.gz"), std::ios::binary) << "\x1f\x8b\x08 compressed";
  EXPECT_EQ(detect_input_kind(dir.file("game.log.gz")), InputKind::kGzip);
  EXPECT_EQ(detect_input_kind(dir.file("absent")), InputKind::kTrace);
  {
    TraceWriter trace(dir.file("trace.jsonl.gz"), std::nullopt);
    trace.write(TraceFrame{});
  }
  EXPECT_EQ(detect_input_kind(dir.file("trace.jsonl.gz")), InputKind::kTrace);
}

TEST(SslLogFrames, MergesCamerasPerCycle) {
  TempDir dir("merge");
  write_log(dir.file("game.log"));
  SslLogFrames frames(dir.file("game.log"));
  std::vector<TraceFrame> out;
  TraceFrame f;
  while (frames.next(f)) out.push_back(f);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out[0].t, 0.0, 1e-9);
  EXPECT_NEAR(out[2].t, 2 * kPeriod, 1e-6);
  // One detection per robot (the more confident camera's), the bad id left out, in metres.
  ASSERT_EQ(out[0].robots.size(), 2u);
  const TraceRobot& blue = out[0].robots[0];
  EXPECT_EQ(blue.team, TeamColor::kBlue);
  EXPECT_EQ(blue.id, 2u);
  EXPECT_NEAR(blue.x, -0.110, 1e-6);
  EXPECT_NEAR(blue.y, 0.210, 1e-6);
  EXPECT_NEAR(blue.theta, 0.4, 1e-6);
  EXPECT_EQ(out[0].robots[1].team, TeamColor::kYellow);
  // The most confident ball of the cycle.
  ASSERT_TRUE(out[0].ball);
  EXPECT_NEAR(out[0].ball->x, 1.0, 1e-6);
  EXPECT_NEAR(out[1].ball->x, 0.5, 1e-6);
  // The referee message holds from the next cycle on.
  EXPECT_TRUE(out[0].referee.command.empty());
  EXPECT_EQ(out[1].referee.stage, "NORMAL_SECOND_HALF");
  EXPECT_EQ(out[1].referee.command, "DIRECT_FREE_YELLOW");
  EXPECT_EQ(out[2].referee.blue_score, 3u);
  ASSERT_TRUE(out[1].referee.designated_position);
  EXPECT_NEAR(out[1].referee.designated_position->x(), 1.5, 1e-6);
  EXPECT_NEAR(*out[1].referee.stage_time_left, 123.5, 1e-9);
  // The geometry packet and the message that did not parse.
  ASSERT_TRUE(frames.field());
  EXPECT_EQ(frames.field()->division, Division::kA);
  EXPECT_EQ(frames.skipped_messages(), 1u);
}

TEST(SslLogFrames, RendersALog) {
  TempDir dir("render_log");
  write_log(dir.file("game.log"));
  SslLogFrames frames(dir.file("game.log"));
  FrameSequenceRenderer sequence(dir.file("frames"), ImageSize{640, 480},
                                 FieldGeometry::division_b());
  TraceFrame f;
  while (frames.next(f)) {
    if (frames.field()) sequence.set_field(*frames.field());
    sequence.add(f);
  }
  ASSERT_EQ(sequence.frames_written(), 3u);
  const Image last = read_png(sequence.paths().back());
  const FrameLayout layout = make_layout(last.size(), FieldGeometry::division_a());
  EXPECT_TRUE(testing::is_yellow(testing::pixel(last, layout, -3.0, 0.0)));
}

TEST(SslLogFrames, BrokenFileIsAnErrorNamingIt) {
  TempDir dir("broken");
  write_log(dir.file("game.log"));
  std::filesystem::resize_file(dir.file("game.log"),
                               std::filesystem::file_size(dir.file("game.log")) - 3);
  SslLogFrames frames(dir.file("game.log"));
  TraceFrame f;
  try {
    while (frames.next(f)) {
    }
    FAIL();
  } catch (const SslLogError& e) {
    EXPECT_NE(std::string(e.what()).find("game.log"), std::string::npos) << e.what();
  }
  std::ofstream(dir.file("empty.log")) << "";
  EXPECT_THROW(SslLogFrames(dir.file("empty.log")), SslLogError);
}

}  // namespace
}  // namespace susano::render
