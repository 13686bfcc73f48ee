// The tracker on hand-made detection frames: noise, missed frames, misread patterns, false balls
// at a dribbler, a ball hidden by a robot, kicks, chips, camera overlaps, the vision delay, the
// team frame, the geometry and referee fields, clocks, bad input; then on a simulated match's
// frames: no allocation per tick and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "ai/linear_prediction.h"
#include "ai/possession.h"
#include "ai/tracking/onboard_model.h"
#include "ai/tracking/tracker.h"
#include "allocation_counter.h"
#include "common/field_geometry_proto.h"
#include "common/geometry.h"
#include "realistic_vision.h"
#include "synthetic_vision.h"
#include "tracker_harness.h"

namespace susano::ai {
namespace {

using test::FrameBuilder;
using test::observation;

constexpr double kFrame = 0.015;     // [s] 66.7 Hz
constexpr double kDelay = 0.045;     // [s] capture to observation (35 ms, on the tick grid)
constexpr double kNoise = 0.0013;    // [m] `realistic`
constexpr double kRadius = 0.0215;   // [m]
constexpr double kDribbler = 0.075;  // [m] centre to the flat front
const Eigen::Vector3d kCamera0(-2.25, 0.0, 4.0);
const Eigen::Vector3d kCamera1(2.25, 0.0, 4.0);

/// Division B with two cameras over the halves.
SSL_GeometryData geometry(const BallModelParams& model = BallModelParams{}) {
  const test::SyntheticCamera cameras[] = {{0, kCamera0}, {1, kCamera1}};
  return test::synthetic_geometry(FieldGeometry::division_b(), model, cameras);
}

/// Plays frames: `frame(t, builder)` fills one camera-0 frame captured at t; the tracker sees
/// it at t + delay. The first observation carries the geometry.
class Scene {
 public:
  explicit Scene(TrackerParams params = {}, double delay = kDelay)
      : tracker(params), delay_(delay), random_(1), noise_(0.0, kNoise) {}

  Vec2 noisy(const Vec2& p) { return p + Vec2(noise_(random_), noise_(random_)); }

  const WorldState& tick(double t, const std::function<void(FrameBuilder&)>& fill,
                         std::uint32_t camera = 0, bool flipped = false) {
    FrameBuilder frame(camera, t);
    fill(frame);
    std::optional<SSL_GeometryData> g;
    if (first_) g = geometry();
    first_ = false;
    last_ = observation(t + delay_, {frame.frame()}, g, flipped);
    last_.feedback = feedback;
    return tracker.update(last_);
  }
  const WorldState& tick_frames(double observed, std::vector<SSL_DetectionFrame> frames) {
    std::optional<SSL_GeometryData> g;
    if (first_) g = geometry();
    first_ = false;
    last_ = observation(observed, std::move(frames), g);
    return tracker.update(last_);
  }

  Tracker tracker;
  std::vector<RobotFeedback> feedback;  // our robots' reports, sent with every observation

 private:
  double delay_;
  std::mt19937_64 random_;
  std::normal_distribution<double> noise_;
  bool first_ = true;
  Observation last_;
};

const TrackedRobot* find(const std::vector<TrackedRobot>& robots, std::uint32_t id) {
  for (const TrackedRobot& r : robots) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

// ---- robots -----------------------------------------------------------------------------------

TEST(Tracker, SmoothsARobotsNoise) {
  Scene scene;
  const Vec2 p(1.0, 0.5);
  const WorldState* w = nullptr;
  for (int i = 0; i < 130; ++i) {
    w = &scene.tick(i * kFrame,
                    [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 3, scene.noisy(p), 0.3); });
  }
  const TrackedRobot* r = find(w->ours, 3);
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(r->ours);
  EXPECT_LT((r->position - p).norm(), 0.5 * kNoise) << "averaged over many frames";
  EXPECT_LT(r->velocity.norm(), 0.02);
  EXPECT_NEAR(r->orientation, 0.3, 1e-3);
  EXPECT_NEAR(r->last_seen, 129 * kFrame, 1e-9);
  EXPECT_TRUE(w->theirs.empty());
}

TEST(Tracker, RobotsByColourAndIdInTheTeamFrame) {
  Scene scene;
  const WorldState* w = nullptr;
  for (int i = 0; i < 10; ++i) {
    w = &scene.tick(
        i * kFrame,
        [&](FrameBuilder& f) {
          f.robot(TeamColor::kBlue, 2, Vec2(1.0, 1.0), 0.5);
          f.robot(TeamColor::kYellow, 5, Vec2(-1.0, -2.0), -1.0);
          f.robot(TeamColor::kYellow, 1, Vec2(-3.0, 0.0), 0.0);
        },
        0, true);
  }
  // Our goal at +x: the team frame is the field frame turned by half a turn.
  ASSERT_EQ(w->ours.size(), 1u);
  EXPECT_TRUE(w->ours[0].position.isApprox(Vec2(-1.0, -1.0), 1e-6));
  EXPECT_NEAR(w->ours[0].orientation, normalize_angle(0.5 + kPi), 1e-6);
  ASSERT_EQ(w->theirs.size(), 2u);
  EXPECT_EQ(w->theirs[0].id, 1u) << "ordered by id";
  EXPECT_EQ(w->theirs[1].id, 5u);
  EXPECT_TRUE(w->theirs[1].position.isApprox(Vec2(1.0, 2.0), 1e-6));
  EXPECT_FALSE(w->theirs[1].ours);
}

TEST(Tracker, RidesOutMissedFramesAndDropsARobotThatLeft) {
  Scene scene;
  const Vec2 v(1.0, 0.5);
  for (int i = 0; i < 100; ++i) {
    const double t = i * kFrame;
    // Every other frame and three in a row out of ten are missing.
    const bool missed = i % 2 == 1 || i % 10 >= 7;
    scene.tick(t, [&](FrameBuilder& f) {
      if (!missed) f.robot(TeamColor::kYellow, 0, scene.noisy(v * t), 0.0);
    });
  }
  const double now = 99 * kFrame + kDelay;
  const TrackedRobot* r = find(scene.tracker.world().theirs, 0);
  ASSERT_NE(r, nullptr);
  EXPECT_LT((r->position - v * now).norm(), 0.005);
  EXPECT_LT((r->velocity - v).norm(), 0.05);

  // Gone: extrapolated for at most 0.1 s, dropped after 0.5 s.
  const Vec2 last = r->position;
  double t = 100 * kFrame;
  for (; t < 100 * kFrame + 0.3; t += kFrame) scene.tick(t, [](FrameBuilder&) {});
  r = find(scene.tracker.world().theirs, 0);
  ASSERT_NE(r, nullptr);
  EXPECT_LT((r->position - last).norm(), 0.1 * v.norm() + 0.01) << "held, not run away";
  for (; t < 100 * kFrame + 0.6; t += kFrame) scene.tick(t, [](FrameBuilder&) {});
  EXPECT_EQ(find(scene.tracker.world().theirs, 0), nullptr);
}

TEST(Tracker, IgnoresAMisreadPatternButFollowsARobotThatWasMoved) {
  Scene scene;
  const Vec2 home(1.0, 1.0), elsewhere(-2.0, 1.5);
  int i = 0;
  for (; i < 30; ++i) {
    scene.tick(i * kFrame, [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 4, home, 0.0); });
  }
  // One frame with the pattern read somewhere else (a reflection): ignored.
  scene.tick(i++ * kFrame, [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 4, elsewhere, 0.0); });
  scene.tick(i++ * kFrame, [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 4, home, 0.0); });
  EXPECT_LT((find(scene.tracker.world().ours, 4)->position - home).norm(), 0.002);
  // Seen there three frames in a row: the robot was moved (by hand, a card): start again there.
  for (int k = 0; k < 3; ++k) {
    scene.tick(i++ * kFrame,
               [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 4, elsewhere, 0.0); });
  }
  EXPECT_LT((find(scene.tracker.world().ours, 4)->position - elsewhere).norm(), 0.002);
}

TEST(Tracker, CancelsTheVisionDelayForAMovingRobot) {
  // An opponent crossing at a constant 2 m/s: the newest frame is 45 ms old, 0.09 m behind.
  Scene scene;
  const Vec2 v(2.0, 0.0), start(-2.0, 0.0);
  for (int i = 0; i < 60; ++i) {
    const double t = i * kFrame;
    scene.tick(t, [&](FrameBuilder& f) {
      f.robot(TeamColor::kYellow, 1, scene.noisy(start + v * t), 0.0);
    });
  }
  const double now = 59 * kFrame + kDelay;
  const TrackedRobot* r = find(scene.tracker.world().theirs, 1);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(scene.tracker.world().time, now);
  EXPECT_LT((r->position - (start + v * now)).norm(), 0.005);
}

/// Our robot driven by velocity commands through the onboard controller model (5 ms steps),
/// seen 45 ms late; returns the RMS position error of the world at the observation times.
double commanded_robot_error(bool use_commands) {
  TrackerParams params;
  params.commands.enabled = use_commands;
  Tracker tracker(params);
  const RobotLimits limits;
  constexpr int kSteps = 3;  // 5 ms steps per frame
  constexpr int kLag = 3;    // frames between capture and observation (45 ms)
  std::mt19937_64 random(17);
  std::normal_distribution<double> noise(0.0, kNoise);
  Vec2 p(-2.0, 0.0), v = Vec2::Zero();
  Vec2 target = Vec2::Zero();
  std::vector<SSL_DetectionFrame> in_flight;
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < 200; ++k) {
    const double now = k * kFrame;
    FrameBuilder f(0, now);
    f.robot(TeamColor::kBlue, 0, p + Vec2(noise(random), noise(random)), 0.0);
    in_flight.push_back(f.frame());
    std::vector<SSL_DetectionFrame> arrived;
    if (static_cast<int>(in_flight.size()) > kLag) {
      arrived.push_back(in_flight.front());
      in_flight.erase(in_flight.begin());
    }
    const WorldState& w = tracker.update(
        observation(now, arrived, k == 0 ? std::optional(geometry()) : std::nullopt));
    if (const TrackedRobot* r = find(w.ours, 0); r != nullptr && k > 20) {
      sum += (r->position - p).squaredNorm();
      ++count;
    }
    // The decision of this tick: a new target velocity every 0.3 s.
    if (k % 20 == 0) target = Vec2(std::cos(0.9 * k), std::sin(1.3 * k)) * 2.0;
    TeamCommand command;
    RobotCommand move;
    move.id = 0;
    move.move = GlobalVelocity{target.x(), target.y(), 0.0};
    command.robots.push_back(move);
    tracker.set_commands(command, now);
    for (int s = 0; s < kSteps; ++s) {
      const double dt = kFrame / kSteps;
      v += onboard_acceleration(v, target, limits, dt) * dt;
      p += v * dt;
    }
  }
  return std::sqrt(sum / count);
}

TEST(Tracker, PredictsOurRobotsWithTheirCommands) {
  // A new target velocity every 0.3 s: the frames of the last 45 ms cannot show the change,
  // the commands do.
  const double with = commanded_robot_error(true);
  const double without = commanded_robot_error(false);
  EXPECT_LT(with, 0.002);
  EXPECT_GT(without, 2.0 * with);
}

// ---- ball -------------------------------------------------------------------------------------

TEST(Tracker, CancelsTheVisionDelayForARollingBall) {
  Scene scene;
  const BallModel model;
  const double a = model.params().straight.acc_roll;
  const Vec2 start(-3.0, 0.5);
  const double v0 = 2.0;
  auto x = [&](double t) -> Vec2 { return start + Vec2(v0 * t - 0.5 * a * t * t, 0.0); };
  for (int i = 0; i < 80; ++i) {
    const double t = i * kFrame;
    scene.tick(t, [&](FrameBuilder& f) { f.ball(scene.noisy(x(t))); });
  }
  const double now = 79 * kFrame + kDelay;
  const TrackedBall& ball = scene.tracker.world().ball;
  EXPECT_TRUE(ball.visible);
  EXPECT_FALSE(ball.flying);
  EXPECT_LT((ball.position - x(now)).norm(), 0.005) << "the newest frame is 0.09 m behind";
  EXPECT_NEAR(ball.velocity.x(), v0 - a * now, 0.05);
}

TEST(Tracker, OneBallAndOneRobotFromTwoCamerasInTheirOverlap) {
  Scene scene;
  const Vec2 ball(0.05, 1.0), robot(-0.05, -1.0);
  for (int i = 0; i < 40; ++i) {
    const double t = i * kFrame;
    FrameBuilder a(0, t), b(1, t);
    // The two cameras' calibrations disagree by a millimetre or two.
    a.ball(scene.noisy(ball + Vec2(0.001, 0.0)))
        .robot(TeamColor::kBlue, 1, scene.noisy(robot), 0.1);
    b.ball(scene.noisy(ball - Vec2(0.001, 0.0)))
        .robot(TeamColor::kBlue, 1, scene.noisy(robot + Vec2(0.0, 0.002)), 0.1);
    scene.tick_frames(t + kDelay, {a.frame(), b.frame()});
  }
  const WorldState& w = scene.tracker.world();
  EXPECT_EQ(w.ours.size(), 1u);
  EXPECT_EQ(scene.tracker.balls().track_count(), 1u) << "the second camera's ball is the same";
  EXPECT_LT((w.ball.position - ball).norm(), 0.002);
  EXPECT_LT((w.ours[0].position - (robot + Vec2(0.0, 0.001))).norm(), 0.002);
}

TEST(Tracker, FalseBallsAtTheDribblerAreNeverTheBall) {
  // The ball lies at a robot's dribbler; now and then the robot's light barrier is seen as a
  // ball at the front's corner, sometimes in a frame where the real ball is missed.
  Scene scene;
  const Vec2 robot(1.0, 0.0);
  const Vec2 ball = robot + Vec2(kDribbler + kRadius, 0.0);
  const double half_front = std::sqrt(0.09 * 0.09 - kDribbler * kDribbler);
  const Vec2 corner = robot + Vec2(kDribbler, -half_front);
  double worst = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double t = i * kFrame;
    const bool false_ball = i % 7 == 3;
    const bool missed = i % 14 == 3;
    const WorldState& w = scene.tick(t, [&](FrameBuilder& f) {
      f.robot(TeamColor::kYellow, 2, scene.noisy(robot), 0.0);
      if (!missed) f.ball(scene.noisy(ball));
      if (false_ball) f.ball(scene.noisy(corner));
    });
    if (i > 10) worst = std::max(worst, (w.ball.position - ball).norm());
  }
  EXPECT_LT(worst, 0.005);
  EXPECT_TRUE(scene.tracker.world().ball.visible);
}

TEST(Tracker, SingleFalseDetectionsElsewhereAreIgnored) {
  Scene scene;
  const Vec2 ball(0.0, 0.0);
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> x(-4.0, 4.0), y(-2.5, 2.5);
  for (int i = 0; i < 300; ++i) {
    const WorldState& w = scene.tick(i * kFrame, [&](FrameBuilder& f) {
      f.ball(scene.noisy(ball));
      if (i % 3 == 0) f.ball(Vec2(x(random), y(random)));
    });
    if (i > 5) {
      ASSERT_LT((w.ball.position - ball).norm(), 0.005) << "at frame " << i;
    }
  }
}

TEST(Tracker, TheBallAfterAKick) {
  Scene scene;
  const BallModel model;
  const Vec2 start(-1.0, 0.0);
  const double v0 = 3.0, slide = model.params().straight.acc_slide;
  const int kick = 40;
  auto x = [&](double t) -> Vec2 {
    const double tau = std::max(t - kick * kFrame, 0.0);
    return start + Vec2(v0 * tau - 0.5 * slide * tau * tau, 0.0);
  };
  for (int i = 0; i < kick + 30; ++i) {
    const double t = i * kFrame;
    const WorldState& w = scene.tick(t, [&](FrameBuilder& f) { f.ball(scene.noisy(x(t))); });
    // Three frames after the kick was captured the new track has taken over.
    if (i >= kick + 4) {
      const double now = t + kDelay;
      ASSERT_NEAR(w.ball.velocity.x(), v0 - slide * (now - kick * kFrame), 0.3) << "frame " << i;
      ASSERT_LT((w.ball.position - x(now)).norm(), 0.03) << "frame " << i;
    }
  }
}

TEST(Tracker, ABallOurRobotReportsOnItsDribblerStaysVisible) {
  // As below, but the robot reports the ball at its dribbler: hidden from the cameras for far
  // longer than max_occlusion, the ball is still known, at the robot's front; once the reports
  // stop saying so, it is not.
  Scene scene;
  const Vec2 offset(kDribbler + kRadius, 0.0);
  int i = 0;
  for (; i < 40; ++i) {
    scene.tick(i * kFrame, [&](FrameBuilder& f) {
      f.robot(TeamColor::kBlue, 0, Vec2::Zero(), 0.0);
      f.ball(offset);
    });
  }
  scene.feedback = {RobotFeedback{0, true}};
  const double hidden_for = 3.0 * TrackerParams{}.ball.max_occlusion;
  for (const int end = i + static_cast<int>(hidden_for / kFrame); i < end; ++i) {
    scene.tick(i * kFrame,
               [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 0, Vec2::Zero(), 0.0); });
  }
  const WorldState& w = scene.tracker.world();
  EXPECT_TRUE(w.ball.occluded);
  EXPECT_TRUE(w.ball.visible);
  EXPECT_LT((w.ball.position - offset).norm(), 0.01);
  scene.feedback = {RobotFeedback{0, false}};
  scene.tick(i * kFrame, [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 0, Vec2::Zero(), 0.0); });
  EXPECT_FALSE(scene.tracker.world().ball.visible);
}

TEST(Tracker, ABallHiddenByARobotMovesWithIt) {
  Scene scene;
  const Vec2 offset(kDribbler + kRadius, 0.0);
  Vec2 robot(0.0, 0.0);
  int i = 0;
  for (; i < 40; ++i) {
    scene.tick(i * kFrame, [&](FrameBuilder& f) {
      f.robot(TeamColor::kBlue, 0, robot, 0.0);
      f.ball(robot + offset);
    });
  }
  // The robot drives off with the ball on its dribbler, the cameras no longer see the ball.
  const double start = i * kFrame;
  for (; i < 90; ++i) {
    const double t = i * kFrame;
    robot = Vec2(1.0 * (t - start), 0.0);
    scene.tick(t, [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 0, robot, 0.0); });
  }
  const WorldState& w = scene.tracker.world();
  const Vec2 robot_now(1.0 * (w.time - start), 0.0);
  EXPECT_TRUE(w.ball.occluded);
  EXPECT_TRUE(w.ball.visible);
  EXPECT_LT((w.ball.position - (robot_now + offset)).norm(), 0.01);
  EXPECT_NEAR(w.ball.velocity.x(), 1.0, 0.05);
  // Hidden for too long: still where the robot carries it, but no longer visible.
  for (; i < 170; ++i) {
    scene.tick(i * kFrame, [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 0, robot, 0.0); });
  }
  EXPECT_FALSE(scene.tracker.world().ball.visible);
}

/// A ball at rest at (-1, -0.8), then chipped at `speed` [m/s] and 45 degrees towards (2, 1)
/// between two frames; camera 0 reports the ground projection of the ball in the air through
/// its centre of projection, with 1.4 mm of noise. `check(world, kick_time, flight, start,
/// direction, v)` sees the tracker's world every frame until the touchdown.
template <typename Check>
void chip_seen_by_camera_0(double speed, Check check) {
  Scene scene;
  std::mt19937_64 random(13);
  std::normal_distribution<double> noise(0.0, 0.0014);
  const Vec2 start(-1.0, -0.8);
  const Vec2 direction = Vec2(2.0, 1.0).normalized();
  const double v = speed / std::sqrt(2.0), g = 9.81;
  const int kick = 30;
  const double kick_time = kick * kFrame + 0.005;  // between two frames
  const double flight = 2.0 * v / g;
  for (int i = 0; kick_time + flight > i * kFrame; ++i) {
    const double t = i * kFrame;
    const double tau = std::max(t - kick_time, 0.0);
    const Vec2 ground = start + direction * v * tau;
    const double z = std::max(v * tau - 0.5 * g * tau * tau, 0.0);
    const Vec2 seen =
        test::seen_from(kCamera0, ground, z, kRadius) + Vec2(noise(random), noise(random));
    const WorldState& w = scene.tick(t, [&](FrameBuilder& f) { f.ball(seen); });
    check(w, kick_time, flight, start, direction, v);
  }
}

TEST(Tracker, ChipLandingPointFromTheCameraCalibration) {
  // Chipped at 4 m/s: flagged as flying, with the point below the ball and the landing.
  double worst_late = 0.0;
  bool flagged = false;
  chip_seen_by_camera_0(4.0, [&](const WorldState& w, double kick_time, double flight,
                                 const Vec2& start, const Vec2& direction, double v) {
    const double g = 9.81;
    const double since = w.time - kick_time;
    if (since < 0.1) {
      EXPECT_FALSE(w.ball.flying) << "too early to tell";
    }
    if (!w.ball.flying || w.time > kick_time + flight - kFrame) return;
    flagged = true;
    // The point below the ball, not where the camera sees it.
    const double tau_now = w.time - kick_time;
    const Vec2 ground_now = start + direction * v * tau_now;
    EXPECT_LT((w.ball.position - ground_now).norm(), 0.05);
    if (since >= 0.3) {
      const Vec2 landing = start + direction * v * flight;
      worst_late = std::max(worst_late, (w.ball.landing_point - landing).norm());
      EXPECT_NEAR(w.ball.z, v * tau_now - 0.5 * g * tau_now * tau_now, 0.08);
      EXPECT_NEAR(w.ball.landing_time, kick_time + flight, 0.04);
    }
  });
  EXPECT_TRUE(flagged);
  EXPECT_LT(worst_late, 0.1);
}

TEST(Tracker, NoChipFasterThanAnyKick) {
  // Detections that only a 10 m/s chip would explain (no kicker gets near it; a ball jostled
  // among robots was once fitted so): never a ball in the air.
  chip_seen_by_camera_0(10.0, [](const WorldState& w, double, double, const Vec2&, const Vec2&,
                                 double) { EXPECT_FALSE(w.ball.flying) << "at " << w.time; });
}

// ---- geometry, referee, clocks, bad input -----------------------------------------------------

TEST(Tracker, FieldAndBallModelFromTheGeometryPacket) {
  Tracker tracker;
  EXPECT_FALSE(tracker.world().geometry_received);
  EXPECT_EQ(tracker.world().field.division, Division::kB) << "the default before any packet";
  Observation o = observation(
      0.1, {}, test::synthetic_geometry(FieldGeometry::division_a(), ball_presets::tigers(), {}));
  tracker.update(o);
  EXPECT_TRUE(tracker.world().geometry_received);
  EXPECT_EQ(tracker.world().field.division, Division::kA);
  EXPECT_EQ(tracker.world().ball_model.straight, ball_presets::tigers().straight);
  // A packet that cannot be read leaves the last good geometry in place.
  o.geometry->mutable_field()->set_field_length(0);
  o.time = 0.2;
  tracker.update(o);
  EXPECT_EQ(tracker.stats().geometry_errors, 1u);
  EXPECT_FALSE(tracker.stats().last_geometry_error.empty());
  EXPECT_EQ(tracker.world().field.division, Division::kA);
}

TEST(Tracker, RefereeFieldsInTheTeamFrame) {
  Tracker tracker;
  Observation o = observation(0.1, {});
  o.own_color = TeamColor::kYellow;
  o.own_goal_on_positive_x = true;
  Referee referee;
  referee.set_packet_timestamp(0);
  referee.set_stage(Referee_Stage_NORMAL_FIRST_HALF);
  referee.set_command(Referee_Command_BALL_PLACEMENT_YELLOW);
  referee.set_command_counter(1);
  referee.set_command_timestamp(0);
  for (Referee_TeamInfo* team : {referee.mutable_blue(), referee.mutable_yellow()}) {
    team->set_name("x");
    team->set_score(0);
    team->set_red_cards(0);
    team->set_yellow_cards(0);
    team->set_timeouts(0);
    team->set_timeout_time(0);
  }
  referee.mutable_blue()->set_goalkeeper(3);
  referee.mutable_yellow()->set_goalkeeper(5);
  referee.mutable_designated_position()->set_x(1000.0f);
  referee.mutable_designated_position()->set_y(-500.0f);
  referee.set_blue_team_on_positive_half(false);
  o.referee = referee;
  const WorldState& w = tracker.update(o);
  EXPECT_EQ(w.own_color, TeamColor::kYellow);
  EXPECT_EQ(w.our_keeper, 5u);
  EXPECT_EQ(w.their_keeper, 3u);
  EXPECT_EQ(w.situation, GameSituation::kOurPlacement);
  ASSERT_TRUE(w.designated_position.has_value());
  EXPECT_TRUE(w.designated_position->isApprox(Vec2(-1.0, 0.5)));
}

TEST(Tracker, CaptureTimesOnAnotherClock) {
  // A vision that stamps UNIX time: the offset between the clocks comes from t_sent (here the
  // frames arrive as they are sent, 45 ms after the capture).
  Tracker tracker;
  const double epoch = 1.7e9;
  const Vec2 v(1.0, 0.0);
  for (int i = 0; i < 60; ++i) {
    const double t = i * kFrame;
    FrameBuilder f(0, epoch + t);
    f.robot(TeamColor::kBlue, 0, v * t, 0.0).sent(epoch + t + kDelay);
    tracker.update(
        observation(t + kDelay, {f.frame()}, i == 0 ? std::optional(geometry()) : std::nullopt));
  }
  const TrackedRobot* r = find(tracker.world().ours, 0);
  ASSERT_NE(r, nullptr);
  EXPECT_LT((r->position - v * (59 * kFrame + kDelay)).norm(), 0.002);
}

TEST(Tracker, DropsLateAndBrokenFrames) {
  Scene scene;
  for (int i = 0; i < 20; ++i) {
    scene.tick(i * kFrame,
               [&](FrameBuilder& f) { f.robot(TeamColor::kBlue, 0, Vec2(1.0, 0.0), 0.0); });
  }
  // A frame captured before the newest one used, one with a NaN capture time, one with NaN
  // coordinates: none of them moves the robot or reaches the world as NaN.
  FrameBuilder late(1, 5 * kFrame), broken(1, std::nan("")), nan_values(0, 20 * kFrame);
  late.robot(TeamColor::kBlue, 0, Vec2(-3.0, 0.0), 0.0);
  broken.robot(TeamColor::kBlue, 0, Vec2(-3.0, 0.0), 0.0);
  nan_values.robot(TeamColor::kBlue, 0, Vec2(std::nan(""), 0.0), 0.0).ball(Vec2(0.0, std::nan("")));
  const WorldState& w =
      scene.tick_frames(20 * kFrame + kDelay, {late.frame(), broken.frame(), nan_values.frame()});
  EXPECT_EQ(scene.tracker.stats().late_frames, 1u);
  EXPECT_EQ(scene.tracker.stats().bad_frames, 1u);
  ASSERT_EQ(w.ours.size(), 1u);
  EXPECT_TRUE(w.ours[0].position.allFinite());
  EXPECT_LT((w.ours[0].position - Vec2(1.0, 0.0)).norm(), 0.002);
  EXPECT_FALSE(w.ball.visible) << "no usable ball detection yet";
}

TEST(Tracker, ResetForgetsEverything) {
  Scene scene;
  for (int i = 0; i < 10; ++i) {
    scene.tick(i * kFrame, [&](FrameBuilder& f) {
      f.robot(TeamColor::kBlue, 0, Vec2(1.0, 0.0), 0.0).ball(Vec2(0.0, 0.0));
    });
  }
  EXPECT_EQ(scene.tracker.stats().frames, 10u);
  ASSERT_EQ(scene.tracker.world().ours.size(), 1u);
  scene.tracker.reset();
  EXPECT_TRUE(scene.tracker.world().ours.empty());
  EXPECT_FALSE(scene.tracker.world().ball.visible);
  EXPECT_FALSE(scene.tracker.world().geometry_received);
  EXPECT_FALSE(scene.tracker.latest_capture().has_value());
  EXPECT_EQ(scene.tracker.stats().frames, 0u);
}

// ---- on a simulated match's frames ------------------------------------------------------------

void place_teams(test::TrackerHarness& h) {
  for (TeamColor team : kTeamColors) {
    const double side = team == TeamColor::kBlue ? -1.0 : 1.0;
    for (std::uint32_t id = 0; id < 11; ++id) {
      h.place_robot({team, id}, Vec2(side * (0.5 + 0.5 * (id % 5)), -4.0 + 0.8 * id), 0.0);
    }
  }
}

void drive_teams(test::TrackerHarness& h) {
  for (const sim::RobotState& r : h.simulator().robots()) {
    const double phase = 0.7 * h.time() + r.id.id;
    h.drive(r.id, Vec2(std::cos(phase), std::sin(phase)), 1.0);
  }
}

TEST(Tracker, AllocatesNothingPerTick) {
  test::TrackerHarness h(Division::kA, susano::ai::testing::realistic_vision_calibrated(), 3);
  place_teams(h);
  h.place_ball(Vec2(0.0, 0.0));
  // Warm up: every buffer reaches its size, a geometry packet and a kick have been seen.
  Tracker tracker;
  for (int i = 0; i < 200; ++i) {
    drive_teams(h);
    if (i == 100) h.kick_ball(Vec2(2.0, 1.0));
    tracker.update(h.advance());
  }
  std::size_t allocations = 0;
  for (int i = 0; i < 300; ++i) {
    drive_teams(h);
    if (i == 100) h.kick_ball(Vec2(-1.0, 2.0), 2.0);  // a chip
    const Observation& o = h.advance();
    const susano::test::AllocationCounter counter;
    tracker.update(o);
    allocations += counter.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(tracker.world().ours.size(), 11u);
  EXPECT_EQ(tracker.world().theirs.size(), 11u);
}

TEST(Tracker, FeedsThePossessionFinderAndTheLinearPrediction) {
  // The seed's modules read the tracked world: a ball on our robot's dribbler is ours, and a
  // crossing opponent's eq. (13) prediction lands where it will be. The ball is never hidden
  // here: ABallOurRobotReportsOnItsDribblerStaysVisible is about that.
  sim::VisionRealism realism = susano::ai::testing::realistic_vision_calibrated();
  realism.invisible_ball = false;
  test::TrackerHarness h(Division::kB, realism, 21);
  const RobotId ours{TeamColor::kBlue, 0}, theirs{TeamColor::kYellow, 1};
  h.place_robot(ours, Vec2(-1.0, 0.0), 0.0);
  h.place_robot(theirs, Vec2(-3.0, 2.0), 0.0);
  h.place_ball(Vec2(-1.0 + kDribbler + kRadius, 0.0));
  PossessionFinder finder;
  const Vec2 crossing(1.5, 0.0);
  for (int i = 0; i < 120; ++i) {
    h.drive(theirs, crossing);
    finder.update(h.tick());
  }
  EXPECT_EQ(finder.estimate(), Possession::kFriend);
  const TrackedRobot* r = find(h.tracker().world().theirs, theirs.id);
  ASSERT_NE(r, nullptr);
  const Vec2 predicted = predict_position(*r, 0.3);
  const Vec2 truth = h.simulator().robot(theirs)->position + crossing * 0.3;
  EXPECT_LT((predicted - truth).norm(), 0.05);
}

TEST(Tracker, SameFramesSameWorld) {
  auto run = [] {
    test::TrackerHarness h(Division::kA, susano::ai::testing::realistic_vision_calibrated(), 9);
    place_teams(h);
    h.place_ball(Vec2(0.0, 0.0));
    std::vector<double> values;
    for (int i = 0; i < 300; ++i) {
      drive_teams(h);
      if (i == 100) h.kick_ball(Vec2(2.0, 1.0));
      const WorldState& w = h.tick();
      values.push_back(w.ball.position.x());
      values.push_back(w.ball.velocity.y());
      for (const TrackedRobot& r : w.theirs) {
        values.push_back(r.position.x());
        values.push_back(r.acceleration.y());
      }
    }
    return values;
  };
  const std::vector<double> first = run();
  const std::vector<double> second = run();
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << "at " << i;
}

}  // namespace
}  // namespace susano::ai
