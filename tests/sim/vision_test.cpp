// Simulated vision: which cameras report what, units, ids and colours, realism statistics,
// delay in a lock-step loop, airborne ball projection, geometry packets, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "sim/realism.h"
#include "sim/simulator.h"
#include "sim/vision.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

constexpr double kTick = 0.015;  // [s] vision tick: 3 physics steps of 5 ms
constexpr double kBallRadius = 0.0215;

RobotState robot(TeamColor team, std::uint32_t id, double x, double y, double orientation = 0.0) {
  RobotState r;
  r.id = {team, id};
  r.position = {x, y};
  r.orientation = orientation;
  return r;
}

BallState ball_at(double x, double y, double z = 0.0) {
  BallState b;
  b.position = {x, y};
  b.z = z;
  return b;
}

// ER-Force's Realistic vision without its systematic errors (object offset, hidden ball), for
// the statistics of noise and misses.
VisionRealism realistic_noise() {
  VisionRealism realism = realism_presets::realistic().vision;
  realism.object_position_offset = 0.0;
  realism.invisible_ball = false;
  return realism;
}

Vision make_vision(Division division, VisionRealism realism, std::uint64_t seed = 1,
                   VisionOptions options = {}) {
  const FieldGeometry field = FieldGeometry::for_division(division);
  return Vision(default_cameras(field, division), realism, field, ball_presets::erforce_field(),
                seed, options);
}

/// Captures once at `t` and returns the detection frames delivered by `t + 1 s` (in order).
std::vector<SSL_DetectionFrame> frames_of(Vision& vision, double t, const BallState& ball,
                                          std::span<const RobotState> robots) {
  vision.capture(t, ball, robots);
  std::vector<SSL_WrapperPacket> packets;
  vision.deliver(t + 1.0, packets);
  std::vector<SSL_DetectionFrame> frames;
  for (const auto& p : packets) {
    if (p.has_detection()) frames.push_back(p.detection());
  }
  return frames;
}

const SSL_DetectionFrame& frame_of_camera(const std::vector<SSL_DetectionFrame>& frames,
                                          std::uint32_t camera_id) {
  for (const auto& f : frames) {
    if (f.camera_id() == camera_id) return f;
  }
  ADD_FAILURE() << "no frame of camera " << camera_id;
  return frames.front();
}

bool has_robot(const SSL_DetectionFrame& frame, TeamColor team, std::uint32_t id) {
  const auto& list = team == TeamColor::kBlue ? frame.robots_blue() : frame.robots_yellow();
  for (const auto& r : list) {
    if (r.robot_id() == id) return true;
  }
  return false;
}

TEST(Vision, EveryCameraSendsAFramePerCaptureWithItsOwnFrameNumbers) {
  Vision vision = make_vision(Division::kA, realism_presets::none().vision);
  for (int tick = 0; tick < 3; ++tick) {
    const auto frames = frames_of(vision, tick * kTick, ball_at(0.0, 0.0), {});
    ASSERT_EQ(frames.size(), 4u);
    for (std::uint32_t i = 0; i < 4; ++i) {
      EXPECT_EQ(frames[i].camera_id(), i);  // camera order
      EXPECT_EQ(frames[i].frame_number(), static_cast<std::uint32_t>(tick));
    }
  }
}

TEST(Vision, ObjectsInAnOverlapAppearInEveryCameraThatCoversThem) {
  Vision vision = make_vision(Division::kA, realism_presets::none().vision);
  const std::vector<RobotState> robots = {
      robot(TeamColor::kBlue, 1, 0.05, 1.0),     // x overlap, +y: cameras 2 and 3
      robot(TeamColor::kBlue, 2, 3.0, 2.0),      // only camera 3
      robot(TeamColor::kYellow, 3, -0.1, 0.1),   // centre: all four
      robot(TeamColor::kYellow, 4, -3.0, -0.14)  // y overlap, -x: cameras 0 and 2
  };
  const auto frames = frames_of(vision, 0.0, ball_at(4.0, 0.12), robots);  // ball: cameras 1, 3
  ASSERT_EQ(frames.size(), 4u);
  const bool expect_blue1[] = {false, false, true, true};
  const bool expect_blue2[] = {false, false, false, true};
  const bool expect_yellow4[] = {true, false, true, false};
  const bool expect_ball[] = {false, true, false, true};
  for (std::uint32_t c = 0; c < 4; ++c) {
    const auto& f = frame_of_camera(frames, c);
    EXPECT_EQ(has_robot(f, TeamColor::kBlue, 1), expect_blue1[c]) << "camera " << c;
    EXPECT_EQ(has_robot(f, TeamColor::kBlue, 2), expect_blue2[c]) << "camera " << c;
    EXPECT_TRUE(has_robot(f, TeamColor::kYellow, 3)) << "camera " << c;
    EXPECT_EQ(has_robot(f, TeamColor::kYellow, 4), expect_yellow4[c]) << "camera " << c;
    EXPECT_EQ(f.balls_size() == 1, expect_ball[c]) << "camera " << c;
  }
}

TEST(Vision, DivisionBCamerasSplitTheFieldInHalves) {
  Vision vision = make_vision(Division::kB, realism_presets::none().vision);
  const std::vector<RobotState> robots = {robot(TeamColor::kBlue, 0, -0.1, 0.0),
                                          robot(TeamColor::kBlue, 1, -2.0, 2.0),
                                          robot(TeamColor::kBlue, 2, 0.2, -2.0)};
  const auto frames = frames_of(vision, 0.0, ball_at(0.0, 0.0), robots);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(has_robot(frames[0], TeamColor::kBlue, 0));
  EXPECT_TRUE(has_robot(frames[1], TeamColor::kBlue, 0));
  EXPECT_TRUE(has_robot(frames[0], TeamColor::kBlue, 1));
  EXPECT_FALSE(has_robot(frames[1], TeamColor::kBlue, 1));
  EXPECT_FALSE(has_robot(frames[0], TeamColor::kBlue, 2));
  EXPECT_TRUE(has_robot(frames[1], TeamColor::kBlue, 2));
  EXPECT_EQ(frames[0].balls_size(), 1);
  EXPECT_EQ(frames[1].balls_size(), 1);
}

TEST(Vision, ReportsMillimetresIdsColoursTimesAndHeights) {
  VisionOptions options;
  options.robot_specs[static_cast<int>(TeamColor::kYellow)].height = 0.14;
  options.time_epoch = 1000.0;
  Vision vision = make_vision(Division::kB, realism_presets::none().vision, 1, options);
  const std::vector<RobotState> robots = {robot(TeamColor::kBlue, 3, 1.234, -0.5, 0.7),
                                          robot(TeamColor::kYellow, 7, 2.0, 1.5, -2.5)};
  const double t = 0.6;
  vision.capture(t, ball_at(3.21, -1.0), robots);
  std::vector<SSL_WrapperPacket> packets;
  vision.deliver(t + 1.0, packets);
  ASSERT_EQ(packets.size(), 3u);  // geometry, camera 0, camera 1
  for (const auto& p : packets) EXPECT_EQ(p.source(), SSL_SOURCE_OTHER);
  ASSERT_TRUE(packets[0].has_geometry());
  const SSL_DetectionFrame& f = packets[2].detection();
  EXPECT_EQ(f.camera_id(), 1u);
  EXPECT_DOUBLE_EQ(f.t_capture(), 1000.6);
  EXPECT_DOUBLE_EQ(f.t_capture_camera(), 1000.6);
  EXPECT_DOUBLE_EQ(f.t_sent(), 1000.6 + 0.005);

  ASSERT_EQ(f.robots_blue_size(), 1);
  const SSL_DetectionRobot& blue = f.robots_blue(0);
  EXPECT_EQ(blue.robot_id(), 3u);
  EXPECT_FLOAT_EQ(blue.x(), 1234.0f);
  EXPECT_FLOAT_EQ(blue.y(), -500.0f);
  EXPECT_FLOAT_EQ(blue.orientation(), 0.7f);
  EXPECT_FLOAT_EQ(blue.height(), 150.0f);
  EXPECT_FLOAT_EQ(blue.confidence(), 1.0f);
  ASSERT_EQ(f.robots_yellow_size(), 1);
  const SSL_DetectionRobot& yellow = f.robots_yellow(0);
  EXPECT_EQ(yellow.robot_id(), 7u);
  EXPECT_FLOAT_EQ(yellow.x(), 2000.0f);
  EXPECT_FLOAT_EQ(yellow.y(), 1500.0f);
  EXPECT_FLOAT_EQ(yellow.orientation(), -2.5f);
  EXPECT_FLOAT_EQ(yellow.height(), 140.0f);

  ASSERT_EQ(f.balls_size(), 1);
  const SSL_DetectionBall& b = f.balls(0);
  EXPECT_FLOAT_EQ(b.x(), 3210.0f);
  EXPECT_FLOAT_EQ(b.y(), -1000.0f);
  EXPECT_FLOAT_EQ(b.z(), 0.0f);
  EXPECT_FLOAT_EQ(b.confidence(), 1.0f);
  EXPECT_GT(b.area(), 0u);

  // Pixel coordinates follow the camera model (robots at their height, the ball at its centre).
  const Camera& camera = vision.cameras()[1];
  const Vec2 robot_pixel = camera.pixel({1.234, -0.5, 0.15});
  EXPECT_NEAR(blue.pixel_x(), robot_pixel.x(), 1e-3);
  EXPECT_NEAR(blue.pixel_y(), robot_pixel.y(), 1e-3);
  const Vec2 ball_pixel = camera.pixel({3.21, -1.0, kBallRadius});
  EXPECT_NEAR(b.pixel_x(), ball_pixel.x(), 1e-3);
  EXPECT_NEAR(b.pixel_y(), ball_pixel.y(), 1e-3);
}

TEST(Vision, NonePresetIsExact) {
  Vision vision = make_vision(Division::kA, realism_presets::none().vision);
  Random positions(99);
  for (int tick = 0; tick < 200; ++tick) {
    const double x = -5.5 + 11.0 * positions.uniform();
    const double y = -4.0 + 8.0 * positions.uniform();
    const double phi = -3.0 + 6.0 * positions.uniform();
    const std::vector<RobotState> robots = {robot(TeamColor::kYellow, 5, x, y, phi)};
    const auto frames = frames_of(vision, tick * kTick, ball_at(y, x / 2.0), robots);
    int robots_seen = 0, balls_seen = 0;
    for (const auto& f : frames) {
      for (const auto& r : f.robots_yellow()) {
        ++robots_seen;
        EXPECT_EQ(r.x(), static_cast<float>(x * 1000.0));
        EXPECT_EQ(r.y(), static_cast<float>(y * 1000.0));
        EXPECT_EQ(r.orientation(), static_cast<float>(phi));
      }
      for (const auto& b : f.balls()) {
        ++balls_seen;
        EXPECT_EQ(b.x(), static_cast<float>(y * 1000.0));
        EXPECT_EQ(b.y(), static_cast<float>(x / 2.0 * 1000.0));
      }
    }
    EXPECT_GE(robots_seen, 1);
    EXPECT_GE(balls_seen, 1);
  }
}

// Statistics over many frames of one camera: a stationary ball and six robots in camera 1 only.
struct Samples {
  std::vector<double> ball_dx, ball_dy;          // [m] detection minus truth
  std::vector<double> robot_dx, robot_dy, dphi;  // [m], [rad]
  int frames = 0;
  int frames_without_ball = 0;
  int robot_slots = 0;  // frames x robots
  int robots_missing = 0;
  int extra_balls = 0;
};

Samples sample(const VisionRealism& realism, int frames, std::uint64_t seed) {
  Vision vision = make_vision(Division::kB, realism, seed);
  const BallState ball = ball_at(2.5, 1.0);
  std::vector<RobotState> robots;
  for (std::uint32_t i = 0; i < 6; ++i) {
    robots.push_back(
        robot(i % 2 ? TeamColor::kYellow : TeamColor::kBlue, i, 1.0 + 0.5 * i, -1.5, 0.3 * i));
  }
  Samples s;
  std::vector<SSL_WrapperPacket> packets;
  for (int tick = 0; tick < frames; ++tick) {
    const double t = tick * kTick;
    vision.capture(t, ball, robots);
    packets.clear();
    vision.deliver(t + 1.0, packets);
    for (const auto& p : packets) {
      if (!p.has_detection() || p.detection().camera_id() != 1) continue;
      const auto& f = p.detection();
      ++s.frames;
      int true_balls = 0;
      for (const auto& b : f.balls()) {
        const double dx = b.x() / 1000.0 - 2.5, dy = b.y() / 1000.0 - 1.0;
        if (std::hypot(dx, dy) < 0.05) {
          ++true_balls;
          s.ball_dx.push_back(dx);
          s.ball_dy.push_back(dy);
        } else {
          ++s.extra_balls;
        }
      }
      if (true_balls == 0) ++s.frames_without_ball;
      s.robot_slots += 6;
      for (TeamColor team : kTeamColors) {
        const auto& list = team == TeamColor::kBlue ? f.robots_blue() : f.robots_yellow();
        for (const auto& r : list) {
          const RobotState& truth = robots[r.robot_id()];
          s.robot_dx.push_back(r.x() / 1000.0 - truth.position.x());
          s.robot_dy.push_back(r.y() / 1000.0 - truth.position.y());
          s.dphi.push_back(angle_difference(r.orientation(), truth.orientation));
        }
      }
    }
  }
  s.robots_missing = s.robot_slots - static_cast<int>(s.robot_dx.size());
  return s;
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double sum = 0.0;
  for (double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

void expect_noise(const std::vector<double>& v, double sigma, const char* what) {
  ASSERT_GT(v.size(), 1000u) << what;
  EXPECT_LT(std::abs(mean(v)), 0.1 * sigma) << what << ": mean " << mean(v);
  EXPECT_NEAR(stddev(v), sigma, 0.1 * sigma) << what;
}

constexpr int kStatisticFrames = 20000;

TEST(Vision, NoiseMatchesTheRealisticPreset) {
  VisionRealism realism = realistic_noise();
  realism.dribbler_ball_detections = 0.0;
  const Samples s = sample(realism, kStatisticFrames, 3);
  ASSERT_EQ(s.frames, kStatisticFrames);
  expect_noise(s.ball_dx, 0.0014, "ball x");
  expect_noise(s.ball_dy, 0.0014, "ball y");
  expect_noise(s.robot_dx, 0.0013, "robot x");
  expect_noise(s.robot_dy, 0.0013, "robot y");
  expect_noise(s.dphi, 0.01, "robot orientation");
  EXPECT_EQ(s.extra_balls, 0);
}

TEST(Vision, MissedDetectionsMatchTheRealisticPreset) {
  VisionRealism realism = realistic_noise();
  realism.dribbler_ball_detections = 0.0;
  const Samples s = sample(realism, kStatisticFrames, 4);
  const double ball_rate = static_cast<double>(s.frames_without_ball) / s.frames;
  const double robot_rate = static_cast<double>(s.robots_missing) / s.robot_slots;
  EXPECT_NEAR(ball_rate, 0.05, 0.1 * 0.05);
  EXPECT_NEAR(robot_rate, 0.02, 0.1 * 0.02);
}

TEST(Vision, FalseBallsAppearAtDribblersAtTheirRate) {
  VisionRealism realism = realism_presets::none().vision;
  constexpr double kRate = 5.0;  // [1/s] per robot, high so that the count is large
  realism.dribbler_ball_detections = kRate;
  Vision vision = make_vision(Division::kB, realism, 5);
  const RobotState r = robot(TeamColor::kBlue, 0, 2.0, 1.0, std::numbers::pi / 2.0);
  const RobotSpecs specs;
  // Facing +y: the right corner of the front is at +x.
  const Vec2 corner(2.0 + specs.dribbler_width() / 2.0, 1.0 + specs.center_to_dribbler);
  int false_balls = 0;
  std::vector<SSL_WrapperPacket> packets;
  for (int tick = 0; tick < kStatisticFrames; ++tick) {
    vision.capture(tick * kTick, ball_at(-3.0, 0.0), std::span(&r, 1));
    packets.clear();
    vision.deliver(tick * kTick + 1.0, packets);
    for (const auto& p : packets) {
      if (!p.has_detection() || p.detection().camera_id() != 1) continue;
      for (const auto& b : p.detection().balls()) {
        ++false_balls;
        EXPECT_NEAR(b.x() / 1000.0, corner.x(), 1e-6);
        EXPECT_NEAR(b.y() / 1000.0, corner.y(), 1e-6);
      }
    }
  }
  // The first capture has no elapsed time, so no false detection.
  const double expected = kRate * (kStatisticFrames - 1) * kTick;
  EXPECT_NEAR(false_balls, expected, 0.1 * expected);
}

// A lock-step loop: 5 ms physics steps, a vision tick every 3 steps (15 ms) that captures and
// then delivers what has arrived. A frame captured at t must arrive at the first tick at or
// after t + 35 ms, never earlier.
TEST(Vision, DelayShiftsFramesByTheVisionDelayInLockStep) {
  Simulator sim(testing::division_b_config());
  testing::place_ball(sim, 1.0, 0.5, 1.0, 0.0);
  testing::place_robot(sim, {TeamColor::kBlue, 0}, -1.0, 0.0, 0.0);
  const VisionRealism realism = realism_presets::realistic().vision;
  Vision vision(default_cameras(sim.config().geometry, Division::kB), realism,
                sim.config().geometry, sim.config().ball_model, 8);
  std::vector<SSL_WrapperPacket> packets;
  int delivered = 0;
  const std::size_t capacity = vision.queue_capacity();
  for (int step = 0; step < 300; ++step) {
    if (step % 3 == 0) {
      const double now = sim.time();
      vision.capture(now, sim.ball(), sim.robots());
      packets.clear();
      vision.deliver(now, packets);
      for (const auto& p : packets) {
        if (!p.has_detection()) continue;
        ++delivered;
        const double t_capture = p.detection().t_capture();
        EXPECT_GE(now, t_capture + 0.035 - 1e-9) << "arrived early";
        EXPECT_LT(now, t_capture + 0.035 + kTick - 1e-9) << "arrived late";
        EXPECT_NEAR(p.detection().t_sent(), t_capture + 0.010, 1e-12);
      }
    }
    sim.step();
  }
  // 100 captures of 2 cameras; those of the last 35 ms are still in flight.
  EXPECT_EQ(delivered, 2 * (100 - 3));
  EXPECT_EQ(vision.pending(), 2u * 3u);
  // The queue was sized for this from the start: no growth, its slots are reused.
  EXPECT_EQ(vision.queue_capacity(), capacity);
}

TEST(Vision, DeliveredEveryStepAFrameArrivesExactlyAfterTheDelay) {
  Simulator sim(testing::division_b_config());
  Vision vision(default_cameras(sim.config().geometry, Division::kB),
                realism_presets::none().vision, sim.config().geometry, sim.config().ball_model, 8);
  std::vector<SSL_WrapperPacket> packets;
  for (int step = 0; step < 100; ++step) {
    const double now = sim.time();
    if (step % 3 == 0) vision.capture(now, sim.ball(), sim.robots());
    packets.clear();
    vision.deliver(now, packets);
    for (const auto& p : packets) {
      if (p.has_detection()) {
        EXPECT_NEAR(now, p.detection().t_capture() + 0.035, 1e-9);
      }
    }
    sim.step();
  }
}

TEST(Vision, PacketsComeInCaptureOrderThenCameraOrder) {
  Vision vision = make_vision(Division::kA, realism_presets::none().vision);
  for (int tick = 0; tick < 5; ++tick) vision.capture(tick * kTick, ball_at(0, 0), {});
  std::vector<SSL_WrapperPacket> packets;
  vision.deliver(10.0, packets);
  ASSERT_EQ(packets.size(), 1u + 5u * 4u);
  EXPECT_TRUE(packets[0].has_geometry());
  for (std::size_t i = 1; i < packets.size(); ++i) {
    ASSERT_TRUE(packets[i].has_detection());
    EXPECT_EQ(packets[i].detection().frame_number(), (i - 1) / 4);
    EXPECT_EQ(packets[i].detection().camera_id(), (i - 1) % 4);
  }
  EXPECT_EQ(vision.pending(), 0u);
}

TEST(Vision, AnAirborneBallIsReportedWhereEachCameraSeesIt) {
  Vision vision = make_vision(Division::kB, realism_presets::none().vision);
  const double x = 0.1, y = 1.5, z = 1.0;  // in the overlap: both cameras see it
  const auto frames = frames_of(vision, 0.0, ball_at(x, y, z), {});
  ASSERT_EQ(frames.size(), 2u);
  for (const auto& f : frames) {
    ASSERT_EQ(f.balls_size(), 1);
    const Camera& camera = vision.cameras()[f.camera_id()];
    // Heights from the plane of a ground ball's centre: camera h, ball lift z.
    const double h = camera.position.z() - kBallRadius;
    const double scale = h / (h - z);
    const double expected_x = camera.position.x() + (x - camera.position.x()) * scale;
    const double expected_y = camera.position.y() + (y - camera.position.y()) * scale;
    EXPECT_NEAR(f.balls(0).x(), expected_x * 1000.0, 0.01);
    EXPECT_NEAR(f.balls(0).y(), expected_y * 1000.0, 0.01);
    EXPECT_NEAR(f.balls(0).z(), 1000.0, 1e-3);
    // The pixel is where the true ball centre appears in the image.
    const Vec2 pixel = camera.pixel({x, y, z + kBallRadius});
    EXPECT_NEAR(f.balls(0).pixel_x(), pixel.x(), 1e-2);
    EXPECT_NEAR(f.balls(0).pixel_y(), pixel.y(), 1e-2);
  }
  // Seen from the two sides, the shadows fall apart: camera 0 (x < 0) pushes it to +x.
  EXPECT_GT(frames[0].balls(0).x(), x * 1000.0);
  EXPECT_LT(frames[1].balls(0).x(), x * 1000.0);
}

TEST(Vision, GeometryIsSentEverySecondWithFieldCalibrationAndModels) {
  Vision vision = make_vision(Division::kB, realism_presets::none().vision);
  std::vector<double> sent_at;
  std::vector<SSL_WrapperPacket> packets;
  for (int tick = 0; tick * kTick < 3.5; ++tick) {
    vision.capture(tick * kTick, ball_at(0, 0), {});
    packets.clear();
    vision.deliver(tick * kTick, packets);
    for (const auto& p : packets) {
      if (!p.has_geometry()) continue;
      EXPECT_FALSE(p.has_detection());
      sent_at.push_back(tick * kTick);
      const SSL_GeometryData& g = p.geometry();
      EXPECT_EQ(g.field().field_length(), 9000);
      EXPECT_EQ(g.field().field_width(), 6000);
      EXPECT_EQ(g.field().goal_width(), 1000);
      EXPECT_EQ(g.field().boundary_width(), 300);
      EXPECT_GT(g.field().field_lines_size(), 0);
      EXPECT_GT(g.field().field_arcs_size(), 0);
      ASSERT_EQ(g.calib_size(), 2);
      for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(g.calib(i).camera_id(), static_cast<std::uint32_t>(i));
        EXPECT_FLOAT_EQ(g.calib(i).derived_camera_world_tz(), 4000.0f);
      }
      ASSERT_TRUE(g.models().has_straight_two_phase());
      EXPECT_DOUBLE_EQ(g.models().straight_two_phase().acc_roll(), -0.33);
      EXPECT_DOUBLE_EQ(g.models().straight_two_phase().k_switch(), 0.70);
      ASSERT_TRUE(g.models().has_chip_fixed_loss());
      EXPECT_EQ(g.SerializeAsString(), vision.geometry().SerializeAsString());
    }
  }
  // Due at 0, 1, 2 and 3 s; sent with the first capture at or after (plus the delay).
  ASSERT_EQ(sent_at.size(), 4u);
  for (std::size_t i = 0; i < sent_at.size(); ++i) {
    EXPECT_GE(sent_at[i], i + 0.035 - 1e-9);
    EXPECT_LT(sent_at[i], i + 0.035 + 2 * kTick);
  }
}

std::string run_scene(const VisionRealism& realism, std::uint64_t seed) {
  Vision vision = make_vision(Division::kA, realism, seed);
  std::string bytes;
  std::vector<SSL_WrapperPacket> packets;
  for (int tick = 0; tick < 400; ++tick) {
    const double t = tick * kTick;
    std::vector<RobotState> robots;
    for (std::uint32_t i = 0; i < 11; ++i) {
      robots.push_back(
          robot(TeamColor::kBlue, i, -5.0 + i + std::sin(t), 3.0 * std::cos(t + i), t));
      robots.push_back(robot(TeamColor::kYellow, i, 5.0 - i, -3.0 * std::sin(t + i), -t));
    }
    vision.capture(
        t,
        ball_at(4.0 * std::sin(0.3 * t), 2.0 * std::cos(0.5 * t), std::max(0.0, std::sin(2.0 * t))),
        robots);
    packets.clear();
    vision.deliver(t, packets);
    for (const auto& p : packets) bytes += p.SerializeAsString();
  }
  return bytes;
}

TEST(Vision, SameSeedSameBytesDifferentSeedDifferentNoise) {
  const VisionRealism realism = realism_presets::realistic().vision;
  const std::string first = run_scene(realism, 17);
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, run_scene(realism, 17));
  EXPECT_NE(first, run_scene(realism, 18));
  // Without noise the seed does not matter.
  EXPECT_EQ(run_scene(realism_presets::none().vision, 1),
            run_scene(realism_presets::none().vision, 2));
}

TEST(Vision, RejectsBadConfigurationAndTimeGoingBack) {
  const FieldGeometry field = FieldGeometry::division_b();
  const auto cameras = default_cameras(field, Division::kB);
  const BallModelParams ball = ball_presets::erforce_field();
  EXPECT_THROW(Vision({}, {}, field, ball, 1), std::invalid_argument);
  auto twins = cameras;
  twins[1].id = 0;
  EXPECT_THROW(Vision(twins, {}, field, ball, 1), std::invalid_argument);
  VisionRealism bad;
  bad.processing_time = 0.1;
  EXPECT_THROW(Vision(cameras, bad, field, ball, 1), std::invalid_argument);
  VisionOptions options;
  options.geometry_interval = 0.0;
  EXPECT_THROW(Vision(cameras, {}, field, ball, 1, options), std::invalid_argument);

  Vision vision(cameras, {}, field, ball, 1);
  vision.capture(1.0, ball_at(0, 0), {});
  EXPECT_THROW(vision.capture(0.5, ball_at(0, 0), {}), std::invalid_argument);
  EXPECT_THROW(vision.capture(std::nan(""), ball_at(0, 0), {}), std::invalid_argument);
}

TEST(Vision, ObjectsWithNonFinitePositionsAreNotReported) {
  Vision vision = make_vision(Division::kB, realism_presets::none().vision);
  const std::vector<RobotState> robots = {robot(TeamColor::kBlue, 0, std::nan(""), 0.0)};
  const auto frames = frames_of(vision, 0.0, ball_at(std::nan(""), 0.0), robots);
  for (const auto& f : frames) {
    EXPECT_EQ(f.balls_size(), 0);
    EXPECT_EQ(f.robots_blue_size(), 0);
  }
}

// ---- ER-Force's vision fields beyond noise and misses ---------------------------------------

// One camera 4 m above the field's centre that reports the whole carpet.
Camera overhead_camera(const FieldGeometry& field) {
  Camera camera = default_cameras(field, Division::kB)[0];
  camera.position = {0.0, 0.0, 4.0};
  camera.region = field.playing_area();
  camera.principal_point = {camera.image_width / 2.0, camera.image_height / 2.0};
  return camera;
}

// The balls one overhead camera reports of a ball at (x, y) with one robot at (3, 0), its back
// towards +x.
std::vector<SSL_DetectionBall> balls_seen(const VisionRealism& realism, double x, double y) {
  const FieldGeometry field = FieldGeometry::division_b();
  Vision vision({overhead_camera(field)}, realism, field, ball_presets::erforce_field(), 1);
  const std::vector<RobotState> robots = {robot(TeamColor::kBlue, 0, 3.0, 0.0, std::numbers::pi)};
  const auto frames = frames_of(vision, 0.0, ball_at(x, y), robots);
  EXPECT_EQ(frames.size(), 1u);
  return {frames[0].balls().begin(), frames[0].balls().end()};
}

TEST(VisionRealism, ABallHiddenBehindARobotIsNotReportedOneBesideItIs) {
  VisionRealism realism = realism_presets::none().vision;
  realism.invisible_ball = true;
  const double behind = 3.0 + RobotSpecs{}.radius + kBallRadius + 0.002;
  // On the line from the camera through the robot: hidden.
  EXPECT_TRUE(balls_seen(realism, behind, 0.0).empty());
  // Beside the robot: reported where it is.
  const auto beside = balls_seen(realism, behind, 0.25);
  ASSERT_EQ(beside.size(), 1u);
  EXPECT_NEAR(beside[0].x() / 1000.0, behind, 1e-6);
  EXPECT_NEAR(beside[0].y() / 1000.0, 0.25, 1e-6);
  // Without the invisible ball every ball is reported.
  EXPECT_EQ(balls_seen(realism_presets::none().vision, behind, 0.0).size(), 1u);
  // With a threshold of 0 even a hidden ball is.
  realism.ball_visibility_threshold = 0.0;
  EXPECT_EQ(balls_seen(realism, behind, 0.0).size(), 1u);
}

TEST(VisionRealism, APartlyHiddenBallIsReportedSmallerAtItsVisiblePart) {
  VisionRealism realism = realism_presets::none().vision;
  realism.invisible_ball = true;
  realism.ball_visibility_threshold = 0.1;
  const double side = RobotSpecs{}.radius;
  const auto partly = balls_seen(realism, 3.04, side);
  const auto whole = balls_seen(realism_presets::none().vision, 3.04, side);
  ASSERT_EQ(partly.size(), 1u);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_LT(partly[0].area(), 0.8 * whole[0].area());
  EXPECT_GT(partly[0].y(), whole[0].y());  // towards the visible side
}

TEST(VisionRealism, BallAreaNoiseHasItsStandardDeviation) {
  VisionRealism realism = realism_presets::none().vision;
  realism.ball_area_noise = 6.5;
  const FieldGeometry field = FieldGeometry::division_b();
  Vision vision({overhead_camera(field)}, realism, field, ball_presets::erforce_field(), 3);
  std::vector<double> areas;
  std::vector<SSL_WrapperPacket> packets;
  for (int tick = 0; tick < kStatisticFrames; ++tick) {
    vision.capture(tick * kTick, ball_at(1.0, 0.5), {});
    packets.clear();
    vision.deliver(tick * kTick + 1.0, packets);
    for (const auto& p : packets) {
      if (p.has_detection()) areas.push_back(p.detection().balls(0).area());
    }
  }
  const double exact = balls_seen(realism_presets::none().vision, 1.0, 0.5)[0].area();
  // Areas are whole pixels: rounding adds 1/12 pixel^2 of variance.
  expect_noise(
      [&] {
        std::vector<double> d;
        for (double a : areas) d.push_back(a - exact);
        return d;
      }(),
      std::sqrt(6.5 * 6.5 + 1.0 / 12.0), "ball area");
}

TEST(VisionRealism, ObjectsAreShiftedFromTheCentreTowardsTheirCamera) {
  VisionRealism realism = realism_presets::none().vision;
  realism.object_position_offset = 0.02;
  Vision vision = make_vision(Division::kB, realism);
  const std::vector<RobotState> robots = {robot(TeamColor::kBlue, 0, 2.0, -1.0)};
  const auto frames = frames_of(vision, 0.0, ball_at(2.5, 1.0), robots);
  // Division B: camera 1 hangs above the +x half, on the x axis: its reports move by +0.02 in x.
  const SSL_DetectionFrame& f = frame_of_camera(frames, 1);
  ASSERT_EQ(f.balls_size(), 1);
  EXPECT_NEAR(f.balls(0).x() / 1000.0, 2.52, 1e-6);
  EXPECT_NEAR(f.balls(0).y() / 1000.0, 1.0, 1e-6);
  ASSERT_EQ(f.robots_blue_size(), 1);
  EXPECT_NEAR(f.robots_blue(0).x() / 1000.0, 2.02, 1e-6);
  EXPECT_NEAR(f.robots_blue(0).y() / 1000.0, -1.0, 1e-6);
}

TEST(VisionRealism, CameraPositionsAreReportedOffByTheError) {
  VisionRealism realism = realism_presets::none().vision;
  realism.camera_position_error = 0.25;
  Vision vision = make_vision(Division::kB, realism, 5);
  const Vision exact = make_vision(Division::kB, realism_presets::none().vision, 5);
  ASSERT_EQ(vision.geometry().calib_size(), 2);
  std::vector<Eigen::Vector3d> errors;
  for (int i = 0; i < 2; ++i) {
    const SSL_GeometryCameraCalibration& c = vision.geometry().calib(i);
    const SSL_GeometryCameraCalibration& e = exact.geometry().calib(i);
    errors.emplace_back(c.derived_camera_world_tx() - e.derived_camera_world_tx(),
                        c.derived_camera_world_ty() - e.derived_camera_world_ty(),
                        c.derived_camera_world_tz() - e.derived_camera_world_tz());
    EXPECT_NEAR(errors.back().norm(), 250.0, 0.01) << "camera " << i;  // [mm]
  }
  EXPECT_GT((errors[0] - errors[1]).norm(), 1.0);  // a direction of its own per camera
  // Detections are not affected.
  const auto noisy = frames_of(vision, 0.0, ball_at(2.5, 1.0), {});
  EXPECT_NEAR(frame_of_camera(noisy, 1).balls(0).x() / 1000.0, 2.5, 1e-6);
}

}  // namespace
}  // namespace susano::sim
