// A made-up Division A match for the AI's benchmarks: 11 v 11 robots seen by four cameras with
// overlaps, under the noise, misses, false balls and 45 ms delay of the `realistic` preset, a
// ball rolling, bouncing and chipped; deterministic from a seed (no simulator involved).
#include "ai/bench/made_up_match.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <random>

#include "common/field_geometry_proto.h"
#include "common/geometry.h"

namespace susano::ai::bench {

namespace {

constexpr double kTick = 0.015;                      // [s] 66.7 Hz
constexpr int kDelayTicks = 3;                       // 45 ms from capture to observation
constexpr double kRobotNoise = 0.0013;               // [m] `realistic`
constexpr double kBallNoise = 0.0014;                // [m]
constexpr double kMissingBall = 0.05;                // per frame
constexpr double kMissingRobot = 0.02;               // per frame
constexpr double kFalseBallPerFrame = 0.05 * kTick;  // 0.05 per s per robot and camera
constexpr double kOverlap = 0.3;                     // [m] strip seen by two cameras
constexpr double kCameraHeight = 4.0;                // [m]
constexpr int kRobotsPerTeam = 11;
constexpr int kTicks = 4000;  // 60 s of frames, then the tracker starts again
constexpr double kMillimetres = 1000.0;
constexpr double kBallRadius = 0.0215;  // [m]
constexpr double kGravity = 9.81;       // [m/s^2]
constexpr double kChipPeriod = 3.0;     // [s] a chip every so often
constexpr double kChipSpeed = 2.8;      // [m/s] horizontal and upward (4 m/s, 45 degrees)

struct Camera {
  std::uint32_t id;
  Eigen::Vector3d position;
  double x_min, x_max, y_min, y_max;  // [m] what it reports
};

std::array<Camera, 4> cameras(const FieldGeometry& field) {
  const double hx = field.carpet_half_length(), hy = field.carpet_half_width(), o = kOverlap / 2;
  return {{{0, {-hx / 2, -hy / 2, kCameraHeight}, -hx, o, -hy, o},
           {1, {hx / 2, -hy / 2, kCameraHeight}, -o, hx, -hy, o},
           {2, {-hx / 2, hy / 2, kCameraHeight}, -hx, o, -o, hy},
           {3, {hx / 2, hy / 2, kCameraHeight}, -o, hx, -o, hy}}};
}

/// Every tick's observation of a made-up match.
}  // namespace

std::vector<Observation> made_up_match(std::uint64_t seed) {
  const FieldGeometry field = FieldGeometry::division_a();
  const auto cams = cameras(field);
  SSL_GeometryData geometry = to_geometry_data(field, ball_presets::erforce_field());
  for (const Camera& c : cams) {
    SSL_GeometryCameraCalibration& calib = *geometry.add_calib();
    calib.set_camera_id(c.id);
    calib.set_focal_length(1000.0f);
    calib.set_principal_point_x(0.0f);
    calib.set_principal_point_y(0.0f);
    calib.set_distortion(0.0f);
    calib.set_q0(1.0f);
    calib.set_q1(0.0f);
    calib.set_q2(0.0f);
    calib.set_q3(0.0f);
    calib.set_tx(static_cast<float>(-c.position.x() * kMillimetres));
    calib.set_ty(static_cast<float>(c.position.y() * kMillimetres));
    calib.set_tz(static_cast<float>(c.position.z() * kMillimetres));
  }
  std::mt19937_64 random(seed);
  std::normal_distribution<double> robot_noise(0.0, kRobotNoise), ball_noise(0.0, kBallNoise);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  std::vector<std::vector<SSL_DetectionFrame>> captured(kTicks);
  Vec2 ball(0.0, 0.0), ball_velocity(2.0, 1.3);
  double z = 0.0, vz = 0.0;
  for (int k = 0; k < kTicks; ++k) {
    const double t = k * kTick;
    // The ball rolls, bounces off the field's edges, and is chipped now and then.
    ball += ball_velocity * kTick;
    if (std::abs(ball.x()) > field.half_length()) ball_velocity.x() *= -1.0;
    if (std::abs(ball.y()) > field.half_width()) ball_velocity.y() *= -1.0;
    if (z > 0.0 || vz > 0.0) {
      z += vz * kTick - 0.5 * kGravity * kTick * kTick;
      vz -= kGravity * kTick;
      if (z <= 0.0) z = vz = 0.0;
    }
    if (std::fmod(t, kChipPeriod) < kTick) {
      ball_velocity = ball_velocity.normalized() * kChipSpeed;
      vz = kChipSpeed;
    }
    for (const Camera& c : cams) {
      SSL_DetectionFrame frame;
      frame.set_frame_number(static_cast<std::uint32_t>(k));
      frame.set_t_capture(t);
      frame.set_t_sent(t);
      frame.set_camera_id(c.id);
      auto sees = [&](const Vec2& p) {
        return p.x() >= c.x_min && p.x() <= c.x_max && p.y() >= c.y_min && p.y() <= c.y_max;
      };
      if (sees(ball) && uniform(random) >= kMissingBall) {
        const double h = c.position.z() - kBallRadius;
        const Vec2 seen = c.position.head<2>() + (ball - c.position.head<2>()) * (h / (h - z));
        SSL_DetectionBall& b = *frame.add_balls();
        b.set_confidence(1.0f);
        b.set_x(static_cast<float>((seen.x() + ball_noise(random)) * kMillimetres));
        b.set_y(static_cast<float>((seen.y() + ball_noise(random)) * kMillimetres));
        b.set_pixel_x(0.0f);
        b.set_pixel_y(0.0f);
      }
      for (int team = 0; team < 2; ++team) {
        for (int id = 0; id < kRobotsPerTeam; ++id) {
          // Each robot drives on its own circle.
          const double phase = 0.8 * t + id + 3.0 * team;
          const Vec2 centre((team == 0 ? -1.0 : 1.0) * (1.0 + 0.4 * id), -4.0 + 0.8 * id);
          const Vec2 p = centre + 0.5 * Vec2(std::cos(phase), std::sin(phase));
          if (!sees(p)) continue;
          if (uniform(random) < kFalseBallPerFrame) {
            SSL_DetectionBall& b = *frame.add_balls();
            b.set_confidence(1.0f);
            b.set_x(static_cast<float>((p.x() + 0.075) * kMillimetres));
            b.set_y(static_cast<float>((p.y() - 0.05) * kMillimetres));
            b.set_pixel_x(0.0f);
            b.set_pixel_y(0.0f);
          }
          if (uniform(random) < kMissingRobot) continue;
          SSL_DetectionRobot& r = team == 0 ? *frame.add_robots_blue() : *frame.add_robots_yellow();
          r.set_confidence(1.0f);
          r.set_robot_id(static_cast<std::uint32_t>(id));
          r.set_x(static_cast<float>((p.x() + robot_noise(random)) * kMillimetres));
          r.set_y(static_cast<float>((p.y() + robot_noise(random)) * kMillimetres));
          r.set_orientation(static_cast<float>(normalize_angle(phase + kPi / 2.0)));
          r.set_pixel_x(0.0f);
          r.set_pixel_y(0.0f);
        }
      }
      captured[k].push_back(std::move(frame));
    }
  }
  std::vector<Observation> observations(kTicks);
  for (int k = 0; k < kTicks; ++k) {
    Observation& o = observations[k];
    o.time = k * kTick;
    o.own_color = TeamColor::kBlue;
    o.geometry = geometry;
    o.geometry_is_new = k % static_cast<int>(1.0 / kTick) == 0;  // once a second
    if (k >= kDelayTicks) o.detections = captured[k - kDelayTicks];
  }
  return observations;
}

/// [s] CPU time of the calling thread.
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace susano::ai::bench
