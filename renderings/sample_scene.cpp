// Hand-placed positions of a plausible Division A attack.
#include "renderings/sample_scene.h"

#include <cmath>
#include <numbers>

#include "common/geometry.h"

namespace susano::render {
namespace {

constexpr double kTime = 83.415;            // [s] into the first half
constexpr double kStageTimeLeft = 216.585;  // [s]
constexpr double kPassSpeed = 3.2;          // [m/s] the rolling pass
constexpr double kTickPeriod = 0.015;       // [s] vision period (about 66.7 Hz)
constexpr int kTrailTicks = 67;             // one second of ticks

struct Place {
  std::uint32_t id;
  double x, y, theta;
};

// Blue: keeper, back four, midfield, forwards; the passer at (1.2, 1.6) towards (3.1, -0.9).
constexpr Place kBlue[] = {
    {0, -5.6, 0.1, 0.0},  {1, -3.9, 1.8, 0.3}, {2, -4.1, -1.2, 0.1}, {3, -2.6, 3.1, -0.2},
    {4, -2.4, -3.3, 0.4}, {5, -0.8, 0.4, 0.2}, {6, 1.2, 1.6, -0.92}, {7, 0.4, -2.2, 0.6},
    {8, 3.1, -0.9, 2.2},  {9, 4.0, 2.4, -1.9}, {10, 2.2, 3.6, -0.6},
};
// Yellow: keeper on its line at +x, defenders marking blue's forwards.
constexpr Place kYellow[] = {
    {0, 5.75, -0.2, std::numbers::pi},
    {1, 4.3, -0.6, 2.9},
    {2, 4.5, 1.9, -2.8},
    {3, 3.4, -1.6, 2.6},
    {4, 3.0, 2.9, -2.5},
    {5, 1.9, 0.6, 3.0},
    {6, 0.9, -1.0, 2.4},
    {7, -0.3, 2.5, -2.9},
    {8, -1.6, -0.8, 3.1},
    {9, -0.9, -3.4, 2.0},
    {10, 2.6, -3.1, 2.2},
};

constexpr double kPassFromX = 1.32, kPassFromY = 1.45;  // just in front of blue 6
constexpr double kPassToX = 3.1, kPassToY = -0.9;       // blue 8

double pass_heading() {
  return std::atan2(kPassToY - kPassFromY, kPassToX - kPassFromX);
}

}  // namespace

TraceFrame sample_frame_11v11() {
  TraceFrame f;
  f.t = kTime;
  const double h = pass_heading();
  const TrailPoint last = sample_trail_11v11().back();
  f.ball = TraceBall{last.x, last.y, 0.0, kPassSpeed * std::cos(h), kPassSpeed * std::sin(h), 0.0};
  for (const Place& p : kBlue)
    f.robots.push_back({TeamColor::kBlue, p.id, p.x, p.y, p.theta, 0, 0, 0, false});
  for (const Place& p : kYellow)
    f.robots.push_back({TeamColor::kYellow, p.id, p.x, p.y, p.theta, 0, 0, 0, false});
  f.referee.stage = "NORMAL_FIRST_HALF";
  f.referee.command = "FORCE_START";
  f.referee.blue_score = 2;
  f.referee.yellow_score = 1;
  f.referee.stage_time_left = kStageTimeLeft;
  TraceEvent kick;
  kick.type = "kick";
  kick.t = kTime - 0.4;
  kick.team = TeamColor::kBlue;
  kick.id = 6u;
  kick.speed = kPassSpeed + 0.8;
  f.events.push_back(kick);

  Annotations& blue = f.blue_annotations;
  blue.strategy = "PassShoot";
  blue.possession = "friend";
  blue.robots = {{0, "Goalie", "MovePos", Vec2(-5.75, 0.05)},
                 {5, "MovePos", "Move", Vec2(-0.2, 0.9)},
                 {6, "SendPass", "Pass_kick", std::nullopt},
                 {8, "ReceiveBallShoot", "Trap", Vec2(3.05, -0.85)},
                 {9, "MovePosShoot", "Move", Vec2(4.4, 1.6)}};
  blue.pass_line = std::pair{Vec2(kPassFromX, kPassFromY), Vec2(kPassToX, kPassToY)};
  blue.notes = {{"receiver", "8"}};

  Annotations& yellow = f.yellow_annotations;
  yellow.strategy = "Man2Man";
  yellow.possession = "opponent";
  yellow.robots = {{0, "Goalie", "MovePos", Vec2(5.75, -0.45)},
                   {1, "LockOn", "LockOn_move", Vec2(3.7, -0.75)},
                   {3, "PickBall", "Move", Vec2(2.75, -0.2)},
                   {5, "LockOn", "LockOn_move", Vec2(1.9, 0.9)}};
  yellow.intercept_point = Vec2(2.72, -0.4);
  return f;
}

std::vector<TrailPoint> sample_trail_11v11() {
  // A ball rolling at the pass speed from the passer towards the receiver for the last second.
  const double h = pass_heading();
  std::vector<TrailPoint> trail;
  for (int i = 0; i < kTrailTicks; ++i) {
    const double age = (kTrailTicks - 1 - i) * kTickPeriod;
    const double s = kPassSpeed * ((kTrailTicks - 1) * kTickPeriod - age) * 0.45;
    trail.push_back({kTime - age, kPassFromX + s * std::cos(h), kPassFromY + s * std::sin(h)});
  }
  return trail;
}

}  // namespace susano::render
