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

}  // namespace
}  // namespace susano::ai
