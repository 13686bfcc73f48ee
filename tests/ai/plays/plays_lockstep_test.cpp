// The plays in lock-step with the simulator under the realistic preset (vision noise, delay and
// dropouts, kicker noise, the dribbler's envelope, lost commands), through the AI's tracker and
// navigation: passes between two robots at several distances and angles, shots at the empty
// goal, a rolling ball trapped, and ball placement by dribbling. The figures are printed;
// docs/ai/plays.md reports them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include "ai/plays/ball_contact.h"
#include "ai/plays/dribble_play.h"
#include "ai/plays/kick_play.h"
#include "ai/plays/move_play.h"
#include "ai/plays/trap_play.h"
#include "play_harness.h"

namespace susano::ai {
namespace {

using test::PlayHarness;

const sim::Realism kRealistic = sim::realism_presets::realistic();
constexpr double kTick = 0.015;

/// [m] the true ball's centre from the true hold point of our robot `id`.
double true_hold_error(const PlayHarness& h, std::uint32_t id) {
  const auto r = h.truth(id);
  const double arm = h.specs().center_to_dribbler + h.field().ball_radius;
  const Vec2 hold = r->position + arm * unit_vector(r->orientation);
  return (h.simulator().ball().position - hold).norm();
}

struct PassResult {
  bool kicked = false;
  double kick_speed = 0.0;     // [m/s] as the ball left (event)
  double lateral_error = 0.0;  // [m] of the aim from the kick's line (the kicker's direction)
  double closest = 1e9;        // [m] the true ball's closest approach to the aim
  bool trapped = false;        // the receiver's Trap done with the ball truly on its front
  double trap_time = 0.0;      // [s] from the kick
  double contact_speed = 0.0;  // [m/s] the ball's speed relative to the receiver at contact
  double heading_error = 0.0;  // [rad] of the passer's heading from the ideal line at the kick
  double robot_lateral_speed = 0.0;  // [m/s] of the passer across the ideal line at the kick
  std::uint64_t state_hash = 0;      // the simulator's state at the end (determinism)
};

/// A pass of `distance` [m] along `angle` [rad] between robots 0 (passer, starting 0.5 m from
/// the ball towards `approach` [rad]) and 1 (receiver, at the receive point).
PassResult run_pass(std::uint64_t seed, double distance, double angle, double approach,
                    double arrival_speed = 1.5) {
  PlayHarness h(Division::kA, kRealistic, seed);
  const Vec2 u = unit_vector(angle);
  const Vec2 ball = -0.5 * distance * u;
  const Vec2 receive = 0.5 * distance * u;
  const double arm = h.specs().center_to_dribbler + h.field().ball_radius;
  const Vec2 aim = receive - arm * u;  // the receiver's front, facing the ball
  h.place_ball(ball);
  h.place_robot(0, ball + 0.5 * unit_vector(approach), approach + 1.0);
  h.place_robot(1, receive, angle + kPi + 0.5);
  h.settle(0.3);

  KickPlay kick;
  TrapPlay trap;
  KickGoal goal;
  goal.aim = aim;
  goal.arrival_speed = arrival_speed;
  PassResult out;
  double kick_time = -1.0;
  int held_ticks = 0;
  PlayCommand last_trap;
  const double end = h.time() + 12.0;
  while (h.time() < end) {
    h.tick([&](PlayHarness& run) {
      if (auto c0 = run.context(0)) {
        // The tactic's part: once the kick is done (or failed), the passer stops.
        PlayCommand c =
            kick.status() == PlayStatus::kRunning ? kick.update(*c0, goal) : PlayCommand{};
        if (kick.status() != PlayStatus::kRunning && c.play == "Move") {
          c.motion = PlayMotion::kStop;
        }
        run.execute(0, c);
      }
      if (auto c1 = run.context(1)) {
        last_trap = trap.update(*c1, receive);
        run.execute(1, last_trap);
      }
    });
    for (const sim::SimEvent& e : h.events()) {
      if (e.type == sim::SimEventType::kKick && !out.kicked) {
        out.kicked = true;
        out.kick_speed = e.speed;
        kick_time = e.time;
        const Vec2 dir = unit_vector(e.kick_direction);
        out.lateral_error = std::abs(cross(dir, aim - e.position));
        const auto r0 = h.truth(0);
        const Vec2 ideal = (aim - e.position).normalized();
        out.heading_error = angle_difference(angle_of(ideal), r0->orientation);
        out.robot_lateral_speed = cross(ideal, r0->velocity);
      }
    }
    if (std::getenv("PLAYS_DEBUG")) {
      const auto r0 = h.truth(0);
      const auto r1 = h.truth(1);
      const sim::BallState b = h.simulator().ball();
      const TrackedRobot* tr = nullptr;
      for (const TrackedRobot& x : h.world().ours) {
        if (x.id == 1) tr = &x;
      }
      const BallOnFront f = ball_on_front(*tr, h.world().ball, h.specs(), h.field().ball_radius);
      std::printf(
          "t %.3f ball %.3f %.3f v %.2f %.2f | tracked %.3f %.3f v %.2f %.2f vis %d occ %d | p0 "
          "%.3f "
          "%.3f o %.2f k %d st %d | p1 %.3f %.3f o %.2f st %d hold %.3f T %.3f %.3f av %.2f %.2f K "
          "%d bt %.2f sl %.2f | F %.3f L %.3f rv %.2f | kc %.2f fc %d\n",
          h.time(), b.position.x(), b.position.y(), b.velocity.x(), b.velocity.y(),
          h.world().ball.position.x(), h.world().ball.position.y(), h.world().ball.velocity.x(),
          h.world().ball.velocity.y(), h.world().ball.visible, h.world().ball.occluded,
          r0->position.x(), r0->position.y(), r0->orientation, kick.striking(),
          static_cast<int>(kick.status()), r1->position.x(), r1->position.y(), r1->orientation,
          static_cast<int>(trap.status()), true_hold_error(h, 1), last_trap.move.target.x(),
          last_trap.move.target.y(), last_trap.move.arrival_velocity.x(),
          last_trap.move.arrival_velocity.y(),
          trap.target() ? static_cast<int>(trap.target()->kind) : -1,
          trap.target() ? trap.target()->ball_time : 0.0,
          trap.target() ? trap.target()->slack : 0.0, f.forward, f.lateral, f.relative_speed,
          kick.last_kick_speed(), r0->dribbler_ball_contact);
    }
    if (out.kicked) {
      out.closest = std::min(out.closest, (h.simulator().ball().position - aim).norm());
      const auto r = h.truth(1);
      const Vec2 front = r->velocity;
      if (out.contact_speed == 0.0 && true_hold_error(h, 1) < 0.01) {
        out.contact_speed = (h.simulator().ball().velocity - front).norm();
      }
    }
    if (out.kicked && trap.status() == PlayStatus::kDone && true_hold_error(h, 1) < 0.03) {
      if (++held_ticks == 1) out.trap_time = h.time() - kick_time;
      if (held_ticks >= 20) {  // held for 0.3 s
        out.trapped = true;
        break;
      }
    } else {
      held_ticks = 0;
    }
  }
  out.state_hash = h.simulator().state_hash();
  return out;
}

/// Sorted copy's value at fraction `q` of the way (0: smallest, 1: largest).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

TEST(PlaysLockstep, PassesOfTwoToSixMetresArriveAndAreTrapped) {
  // 5 distances x 5 directions x 2 seeds; the passer starts behind the ball, beside it or on
  // the wrong side (between the ball and the receiver) in turn.
  const double distances[] = {2.0, 3.0, 4.0, 5.0, 6.0};
  const double angles[] = {0.3, 1.6, 2.9, 4.2, 5.5};
  const double approaches[] = {kPi, 0.5 * kPi, 0.0};
  int runs = 0, kicked = 0, trapped = 0, within = 0;
  std::vector<double> closest, lateral_angle, trap_time, contact;
  std::uint64_t seed = 100;
  int turn = 0;
  for (double d : distances) {
    for (double a : angles) {
      for (int s = 0; s < 2; ++s) {
        const double approach = a + approaches[turn++ % 3];
        const PassResult r = run_pass(++seed, d, a, approach);
        ++runs;
        kicked += r.kicked;
        trapped += r.trapped;
        if (!r.kicked) {
          std::printf("  seed %llu d %.0f angle %.1f: not kicked\n",
                      static_cast<unsigned long long>(seed), d, a);
          continue;
        }
        within += r.closest <= 0.15;
        closest.push_back(r.closest);
        lateral_angle.push_back(r.lateral_error / d);
        if (r.trapped) trap_time.push_back(r.trap_time);
        contact.push_back(r.contact_speed);
        if (!r.trapped || std::getenv("PLAYS_VERBOSE")) {
          std::printf(
              "  seed %llu d %.0f angle %.1f: kicked %d trapped %d closest %.3f lateral %.3f "
              "heading %.4f across %.3f\n",
              static_cast<unsigned long long>(seed), d, a, r.kicked, r.trapped, r.closest,
              r.lateral_error, r.heading_error, r.robot_lateral_speed);
        }
      }
    }
  }
  double sum2 = 0.0;
  for (double x : lateral_angle) sum2 += x * x;
  const double rms_angle = std::sqrt(sum2 / std::max<std::size_t>(lateral_angle.size(), 1));
  std::printf(
      "passes: %d runs, %d kicked, %d trapped (%.0f%%); ball within 0.15 m of the aim in %d "
      "(%.0f%%); closest approach median %.3f m, 90%% %.3f m, max %.3f m; kick direction error "
      "RMS %.4f rad; trapped %.2f s after the kick (median); contact speed median %.2f m/s\n",
      runs, kicked, trapped, 100.0 * trapped / runs, within, 100.0 * within / runs,
      quantile(closest, 0.5), quantile(closest, 0.9), quantile(closest, 1.0), rms_angle,
      quantile(trap_time, 0.5), quantile(contact, 0.5));
  EXPECT_EQ(kicked, runs);
  EXPECT_GE(trapped, 0.9 * runs);
}

struct DribbleResult {
  bool done = false;        // the play reported kDone
  double time = 0.0;        // [s] until then
  double ball_error = 1e9;  // [m] the true ball from the point at the end
  double clearance = 0.0;   // [m] the true ball from the robot's hull at the end
  int regrabs = 0;          // times the ball was lost while carrying
  bool touching = false;    // the robot touches the ball at the end
};

/// Robot 0 starts 0.6 m from the ball towards `approach` [rad] and dribbles it to `point`,
/// facing `orientation` [rad] at the end; then 1 s more to see that it stays clear.
DribbleResult run_dribble(std::uint64_t seed, const Vec2& ball, double approach, const Vec2& point,
                          double orientation) {
  PlayHarness h(Division::kA, kRealistic, seed);
  h.place_ball(ball);
  const Vec2 start =
      h.field().playing_area().clamp_inside(ball + 0.6 * unit_vector(approach), 0.15);
  h.place_robot(0, start, approach + kPi);
  h.settle(0.3);
  DribblePlay play;
  DribbleResult out;
  bool was_carrying = false;
  const double begin = h.time();
  double done_at = -1.0;
  while (h.time() < begin + 25.0) {
    h.tick([&](PlayHarness& run) {
      if (auto c = run.context(0)) {
        PlayCommand command = play.update(*c, point, orientation);
        run.execute(0, command);
      }
    });
    if (was_carrying && !play.carrying() && !play.released()) ++out.regrabs;
    was_carrying = play.carrying();
    if (std::getenv("PLAYS_DEBUG")) {
      const auto r = h.truth(0);
      const sim::BallState b = h.simulator().ball();
      const WorldState& w = h.world();
      const BallOnFront f = ball_on_front(w.ours[0], w.ball, h.specs(), h.field().ball_radius);
      std::printf(
          "t %.3f ball %.3f %.3f v %.2f %.2f | r %.3f %.3f o %.2f v %.2f %.2f | carry %d rel %d st "
          "%d | tb %.3f %.3f vis %d occ %d F %.3f L %.3f rv %.2f\n",
          h.time(), b.position.x(), b.position.y(), b.velocity.x(), b.velocity.y(), r->position.x(),
          r->position.y(), r->orientation, r->velocity.x(), r->velocity.y(), play.carrying(),
          play.released(), static_cast<int>(play.status()), w.ball.position.x(),
          w.ball.position.y(), w.ball.visible, w.ball.occluded, f.forward, f.lateral,
          f.relative_speed);
    }
    if (play.status() == PlayStatus::kDone && done_at < 0.0) {
      done_at = h.time();
      out.done = true;
      out.time = done_at - begin;
    }
    if (done_at >= 0.0 && h.time() > done_at + 1.0) break;
  }
  const auto r = h.truth(0);
  const Vec2 b = h.simulator().ball().position;
  out.ball_error = (b - point).norm();
  out.clearance = (b - r->position).norm() - h.specs().radius - h.field().ball_radius;
  out.touching = r->touching_ball;
  return out;
}

TEST(PlaysLockstep, DribblesTheBallToThePointAndLetsGo) {
  // 1.5 m and 3 m in several directions, the robot starting on various sides (also on the
  // side of the point), seeds in turn.
  const double lengths[] = {1.5, 3.0};
  const double directions[] = {0.0, 1.3, 2.6, 3.9, 5.2};
  int runs = 0, placed = 0;
  std::vector<double> errors, times, clearances;
  std::uint64_t seed = 300;
  for (double length : lengths) {
    for (double direction : directions) {
      const Vec2 ball(-0.5, 0.3);
      const Vec2 point = ball + length * unit_vector(direction);
      const double approach = direction + 2.0 * static_cast<double>(runs % 3);
      const DribbleResult r = run_dribble(++seed, ball, approach, point, direction);
      ++runs;
      const bool ok = r.done && r.ball_error <= 0.15 && r.clearance >= 0.05 && !r.touching;
      placed += ok;
      errors.push_back(r.ball_error);
      clearances.push_back(r.clearance);
      if (r.done) times.push_back(r.time);
      if (!ok || std::getenv("PLAYS_VERBOSE")) {
        std::printf(
            "  seed %llu length %.1f direction %.1f: done %d in %.1f s, error %.3f m, clear %.3f "
            "m, regrabs %d\n",
            static_cast<unsigned long long>(seed), length, direction, r.done, r.time, r.ball_error,
            r.clearance, r.regrabs);
      }
    }
  }
  std::printf(
      "dribbling: %d runs, %d placed within 0.15 m and released (%.0f%%); ball error median %.3f "
      "m, "
      "max %.3f m; clearance min %.3f m; time median %.1f s, max %.1f s\n",
      runs, placed, 100.0 * placed / runs, quantile(errors, 0.5), quantile(errors, 1.0),
      quantile(clearances, 0.0), quantile(times, 0.5), quantile(times, 1.0));
  EXPECT_GE(placed, 0.9 * runs);
}

TEST(PlaysLockstep, PullsTheBallOutOfACornerAndOffAWall) {
  PlayHarness probe(Division::kA, kRealistic, 1);
  const Rect area = probe.field().playing_area();
  const double r = probe.field().ball_radius + 0.002;
  struct Case {
    Vec2 ball;
    Vec2 point;
  };
  const Case cases[] = {
      {Vec2(area.max.x() - r, area.max.y() - r), Vec2(5.0, 3.5)},    // corner
      {Vec2(area.min.x() + r, area.min.y() + r), Vec2(-5.0, -3.5)},  // the opposite corner
      {Vec2(1.0, area.max.y() - r), Vec2(1.0, 3.5)},                 // touch line wall
      {Vec2(area.max.x() - r, -2.5), Vec2(5.6, -2.8)},               // goal line wall, off the area
  };
  int placed = 0, runs = 0;
  std::uint64_t seed = 400;
  for (const Case& c : cases) {
    const double approach = angle_of(c.point - c.ball);
    const DribbleResult d = run_dribble(++seed, c.ball, approach, c.point, approach);
    ++runs;
    const bool ok = d.done && d.ball_error <= 0.15 && d.clearance >= 0.05 && !d.touching;
    placed += ok;
    std::printf("  wall case %d: done %d in %.1f s, error %.3f m, clear %.3f m, regrabs %d\n", runs,
                d.done, d.time, d.ball_error, d.clearance, d.regrabs);
  }
  EXPECT_EQ(placed, runs);
}

/// Robot 0 shoots at the empty goal's centre from the ball `distance` [m] away along `angle`
/// [rad] off the goal's axis, starting 0.5 m from the ball towards `approach` [rad]. True when
/// the true ball crosses the goal line between the posts.
struct ShotResult {
  bool kicked = false;
  bool goal = false;
  double speed = 0.0;   // [m/s] as the ball left
  double offset = 0.0;  // [m] from the goal centre where it crossed the line
};

ShotResult run_shot(std::uint64_t seed, double distance, double angle, double approach) {
  PlayHarness h(Division::kA, kRealistic, seed);
  const Vec2 goal_centre = h.field().goal_center(1);
  const Vec2 ball = goal_centre + distance * unit_vector(kPi + angle);
  h.place_ball(ball);
  h.place_robot(0, ball + 0.5 * unit_vector(approach), approach);
  h.settle(0.3);
  KickPlay kick;
  KickGoal goal;
  goal.aim = goal_centre;
  goal.shot = true;
  ShotResult out;
  Vec2 last = h.simulator().ball().position;
  const double end = h.time() + 8.0;
  while (h.time() < end) {
    h.tick([&](PlayHarness& run) {
      if (auto c = run.context(0)) {
        PlayCommand command =
            kick.status() == PlayStatus::kRunning ? kick.update(*c, goal) : PlayCommand{};
        if (kick.status() != PlayStatus::kRunning) command.motion = PlayMotion::kStop;
        run.execute(0, command);
      }
    });
    for (const sim::SimEvent& e : h.events()) {
      if (e.type == sim::SimEventType::kKick && !out.kicked) {
        out.kicked = true;
        out.speed = e.speed;
        if (std::getenv("PLAYS_VERBOSE")) {
          const auto r = h.truth(0);
          std::printf("    kick: commanded %.2f, robot speed %.2f, left at %.2f\n",
                      e.commanded_speed, r->velocity.norm(), e.speed);
        }
      }
    }
    const Vec2 now = h.simulator().ball().position;
    if (last.x() < goal_centre.x() && now.x() >= goal_centre.x()) {
      const double t = (goal_centre.x() - last.x()) / (now.x() - last.x());
      out.offset = last.y() + t * (now.y() - last.y()) - goal_centre.y();
      out.goal = std::abs(out.offset) < 0.5 * h.field().goal_width - h.field().ball_radius;
      break;
    }
    last = now;
  }
  return out;
}

TEST(PlaysLockstep, ShotsFromThreeMetresGoIntoTheEmptyGoal) {
  const double angles[] = {-0.7, -0.35, 0.0, 0.35, 0.7};
  const double approaches[] = {kPi, 0.5 * kPi, 0.0};  // behind, beside, between ball and goal
  int runs = 0, goals = 0, kicked = 0;
  std::vector<double> offsets, speeds;
  std::uint64_t seed = 500;
  for (double a : angles) {
    for (int s = 0; s < 2; ++s) {
      const double approach = a + kPi + approaches[runs % 3];
      const ShotResult r = run_shot(++seed, 3.0, a, approach);
      ++runs;
      goals += r.goal;
      kicked += r.kicked;
      if (r.kicked) {
        offsets.push_back(std::abs(r.offset));
        speeds.push_back(r.speed);
      }
      if (!r.goal || std::getenv("PLAYS_VERBOSE")) {
        std::printf("  seed %llu angle %.2f: kicked %d goal %d offset %.3f speed %.2f\n",
                    static_cast<unsigned long long>(seed), a, r.kicked, r.goal, r.offset, r.speed);
      }
    }
  }
  std::printf(
      "shots from 3 m: %d runs, %d kicked, %d goals; crossing the line %.3f m from the centre "
      "(median), %.3f m (max); speed median %.2f m/s\n",
      runs, kicked, goals, quantile(offsets, 0.5), quantile(offsets, 1.0), quantile(speeds, 0.5));
  EXPECT_EQ(goals, runs);
}

/// Robot 0 at `robot` [m] facing +y traps a ball rolling from `ball` [m] at `velocity` [m/s].
bool run_rolling_trap(std::uint64_t seed, const Vec2& robot, const Vec2& ball, const Vec2& velocity,
                      double* time) {
  PlayHarness h(Division::kA, kRealistic, seed);
  h.place_robot(0, robot, kPi / 2.0);
  h.place_ball(Vec2(-5.0, -4.0));
  h.settle(0.3);
  h.roll_ball(ball, velocity);
  // The tracker takes a teleported ball for a new one only after a while (a real ball is seen
  // rolling towards the robot long before): the robot waits that long.
  h.settle(0.5);
  TrapPlay trap;
  int held = 0;
  const double begin = h.time();
  while (h.time() < begin + 8.0) {
    h.tick([&](PlayHarness& run) {
      if (auto c = run.context(0)) run.execute(0, trap.update(*c, std::nullopt));
    });
    if (std::getenv("PLAYS_DEBUG") &&
        std::strtoull(std::getenv("PLAYS_DEBUG"), nullptr, 10) == seed) {
      const auto r = h.truth(0);
      const sim::BallState b = h.simulator().ball();
      std::printf(
          "t %.3f ball %.3f %.3f v %.2f %.2f | r %.3f %.3f o %.2f v %.2f %.2f | st %d hold %.3f K "
          "%d pt %.3f %.3f\n",
          h.time(), b.position.x(), b.position.y(), b.velocity.x(), b.velocity.y(), r->position.x(),
          r->position.y(), r->orientation, r->velocity.x(), r->velocity.y(),
          static_cast<int>(trap.status()), true_hold_error(h, 0),
          trap.target() ? static_cast<int>(trap.target()->kind) : -1,
          trap.target() ? trap.target()->point.x() : 0.0,
          trap.target() ? trap.target()->point.y() : 0.0);
    }
    if (trap.status() == PlayStatus::kDone && true_hold_error(h, 0) < 0.03) {
      if (++held >= 20) {
        *time = h.time() - begin;
        return true;
      }
    } else {
      held = 0;
    }
  }
  return false;
}

TEST(PlaysLockstep, ARollingBallCrossingInFrontIsTrapped) {
  // Balls crossing 0.3-1.2 m in front of the robot at 1.5-3 m/s, from either side, at angles.
  int runs = 0, trapped = 0;
  std::vector<double> times;
  std::uint64_t seed = 600;
  const Vec2 robot(0.0, -1.0);
  for (double speed : {1.5, 2.2, 3.0}) {
    for (double offset : {0.3, 0.7, 1.2}) {
      for (double side : {-1.0, 1.0}) {
        // Starts 4 m to the side (2.5-3.2 m when the robot starts to move), crossing the
        // robot's front line at `offset`, slightly angled.
        const Vec2 from(robot.x() + side * 4.0, robot.y() + offset + 0.3 * side);
        const Vec2 to(robot.x(), robot.y() + offset);
        const Vec2 v = speed * (to - from).normalized();
        double t = 0.0;
        const bool ok = run_rolling_trap(++seed, robot, from, v, &t);
        ++runs;
        trapped += ok;
        if (ok) times.push_back(t);
        if (!ok || std::getenv("PLAYS_VERBOSE")) {
          std::printf("  seed %llu speed %.1f offset %.1f side %.0f: trapped %d in %.2f s\n",
                      static_cast<unsigned long long>(seed), speed, offset, side, ok, t);
        }
      }
    }
  }
  std::printf("rolling balls: %d runs, %d trapped (%.0f%%), held %.2f s after the roll (median)\n",
              runs, trapped, 100.0 * trapped / runs, quantile(times, 0.5));
  EXPECT_GE(trapped, 0.9 * runs);
}

TEST(PlaysLockstep, SameSeedSamePassBitForBit) {
  const PassResult a = run_pass(7, 4.0, 1.0, 1.0 + kPi);
  const PassResult b = run_pass(7, 4.0, 1.0, 1.0 + kPi);
  const PassResult c = run_pass(8, 4.0, 1.0, 1.0 + kPi);
  EXPECT_EQ(a.state_hash, b.state_hash);
  EXPECT_DOUBLE_EQ(a.lateral_error, b.lateral_error);
  EXPECT_NE(a.state_hash, c.state_hash);  // the realism's noise does depend on the seed
}

/// A chip from robot 0 over an opponent standing 1 m ahead on the line to robot 1, 3.5 m away,
/// first landing `chip_distance` [m] from the kick; robot 1 traps it.
struct ChipResult {
  bool kicked = false;
  bool over = true;      // the ball never touched the opponent in the way
  double landing = 0.0;  // [m] of the first touchdown from the kick point
  bool trapped = false;
};

ChipResult run_chip(std::uint64_t seed, double angle, double chip_distance) {
  PlayHarness h(Division::kA, kRealistic, seed);
  const Vec2 u = unit_vector(angle);
  const Vec2 ball = -1.75 * u;
  const Vec2 receive = 1.75 * u;
  const double arm = h.specs().center_to_dribbler + h.field().ball_radius;
  h.place_ball(ball);
  h.place_robot(0, ball - 0.3 * u, angle);
  h.place_robot(1, receive, angle + kPi);
  h.place_robot(0, ball + 1.0 * u, angle + kPi, TeamColor::kYellow);
  h.settle(0.3);
  KickPlay kick;
  TrapPlay trap;
  KickGoal goal;
  goal.aim = receive - arm * u;
  goal.chip = true;
  goal.chip_distance = chip_distance;
  ChipResult out;
  Vec2 kick_point = Vec2::Zero();
  bool airborne = false, landed = false;
  double last_vz = 0.0;
  int held = 0;
  const double end = h.time() + 10.0;
  while (h.time() < end) {
    h.tick([&](PlayHarness& run) {
      if (auto c0 = run.context(0)) {
        PlayCommand c =
            kick.status() == PlayStatus::kRunning ? kick.update(*c0, goal) : PlayCommand{};
        if (kick.status() != PlayStatus::kRunning) c.motion = PlayMotion::kStop;
        run.execute(0, c);
      }
      if (auto c1 = run.context(1)) run.execute(1, trap.update(*c1, receive));
    });
    for (const sim::SimEvent& e : h.events()) {
      if (e.type == sim::SimEventType::kKick && !out.kicked) {
        out.kicked = true;
        kick_point = e.position;
      }
    }
    const sim::BallState b = h.simulator().ball();
    if (std::getenv("PLAYS_DEBUG") &&
        std::strtoull(std::getenv("PLAYS_DEBUG"), nullptr, 10) == seed) {
      const auto r0 = h.truth(0);
      const auto r1 = h.truth(1);
      const TrackedBall& tb = h.world().ball;
      std::printf(
          "t %.3f ball %.3f %.3f z %.3f v %.2f %.2f | tb %.3f %.3f fly %d occ %d vis %d | p0 %.3f "
          "%.3f o %.2f k %d st %d | p1 %.3f %.3f o %.2f st %d lt %.2f z %.3f\n",
          h.time(), b.position.x(), b.position.y(), b.z, b.velocity.x(), b.velocity.y(),
          tb.position.x(), tb.position.y(), tb.flying, tb.occluded, tb.visible, r0->position.x(),
          r0->position.y(), r0->orientation, kick.striking(), static_cast<int>(kick.status()),
          r1->position.x(), r1->position.y(), r1->orientation, static_cast<int>(trap.status()),
          tb.landing_time, tb.z);
    }
    const auto blocker = h.truth(0, TeamColor::kYellow);
    if (blocker && blocker->touching_ball) out.over = false;
    if (out.kicked && !landed) {
      // The first touchdown: the ball comes down and goes up again (or stays down) between two
      // ticks; interpolated back to the ground from its vertical speed.
      if (b.z > 0.02) airborne = true;
      if (airborne && (b.z <= 0.0 || (last_vz < 0.0 && b.vz > 0.0))) {
        landed = true;
        const double back = b.vz > 0.0 ? b.z / b.vz : 0.0;  // [s] since the bounce
        out.landing = (b.position - back * b.velocity - kick_point).norm();
      }
      last_vz = b.vz;
    }
    if (trap.status() == PlayStatus::kDone && true_hold_error(h, 1) < 0.03) {
      if (++held >= 20) {
        out.trapped = true;
        break;
      }
    } else {
      held = 0;
    }
  }
  return out;
}

TEST(PlaysLockstep, ChipsOverAnOpponentAndAreTrapped) {
  int runs = 0, over = 0, trapped = 0;
  std::vector<double> errors;
  std::uint64_t seed = 700;
  const double chip_distance = 2.0;
  for (double angle : {0.2, 1.4, 2.6, 3.8, 5.0}) {
    const ChipResult r = run_chip(++seed, angle, chip_distance);
    ++runs;
    over += r.kicked && r.over;
    trapped += r.trapped;
    if (r.kicked) errors.push_back(std::abs(r.landing - chip_distance));
    std::printf("  chip seed %llu angle %.1f: kicked %d over %d landed at %.2f m trapped %d\n",
                static_cast<unsigned long long>(seed), angle, r.kicked, r.over, r.landing,
                r.trapped);
  }
  std::printf(
      "chips of 2 m over an opponent 1 m ahead: %d runs, %d over, %d trapped; landing "
      "error median %.2f m, max %.2f m\n",
      runs, over, trapped, quantile(errors, 0.5), quantile(errors, 1.0));
  EXPECT_EQ(over, runs);
  EXPECT_EQ(trapped, runs);
}

}  // namespace
}  // namespace susano::ai
