#include "tracker_measurement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "ai/linear_prediction.h"
#include "common/geometry.h"
#include "tracker_harness.h"

namespace susano::ai::test {

namespace {

const TrackedRobot* find(const std::vector<TrackedRobot>& robots, std::uint32_t id) {
  for (const TrackedRobot& r : robots) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

/// Drives every robot from one random target to the next at up to 2.5 m/s, braking in time,
/// turning towards a random heading: the accelerations of a match. Each robot keeps to its own
/// cell of a grid over the field, so that robots never collide (a collision is an acceleration
/// no filter predicts, and not what this measures).
class WaypointDriver {
 public:
  WaypointDriver(const FieldGeometry& field, std::uint64_t seed) : field_(field), random_(seed) {}

  /// The centre of cell `index` [m].
  Vec2 cell_center(int index) const {
    const Vec2 size = cell_size();
    return Vec2(-field_.half_length() + size.x() * (index % kColumns + 0.5),
                -field_.half_width() + size.y() * (index / kColumns + 0.5));
  }
  static int cell_index(RobotId id) {
    return static_cast<int>(id.id) + (id.team == TeamColor::kBlue ? 0 : kCellsPerTeam);
  }

  void drive(TrackerHarness& h) {
    const Vec2 half = cell_size() / 2.0 - Vec2::Constant(kCellMargin);
    for (const sim::RobotState& r : h.simulator().robots()) {
      const int index = cell_index(r.id);
      Target& target = targets_[index];
      if (!target.set || (target.position - r.position).norm() < kArrival) {
        std::uniform_real_distribution<double> x(-half.x(), half.x());
        std::uniform_real_distribution<double> y(-half.y(), half.y());
        std::uniform_real_distribution<double> heading(-kPi, kPi);
        target = {true, cell_center(index) + Vec2(x(random_), y(random_)), heading(random_)};
      }
      const Vec2 to = target.position - r.position;
      const double distance = to.norm();
      const double speed = std::min(kMaxSpeed, std::sqrt(2.0 * kBraking * distance));
      const Vec2 v = distance > 0.0 ? Vec2(to * (speed / distance)) : Vec2::Zero();
      const double turn = angle_difference(target.heading, r.orientation);
      h.drive(r.id, v, std::clamp(kHeadingGain * turn, -kMaxAngular, kMaxAngular));
    }
  }

  static constexpr int kCellsPerTeam = 11;

 private:
  static constexpr int kColumns = 6;
  static constexpr int kRows = 4;
  static constexpr double kCellMargin = 0.12;  // [m] robot radius plus a gap
  static constexpr double kMaxSpeed = 2.5;     // [m/s]
  static constexpr double kBraking = 2.5;      // [m/s^2]
  static constexpr double kArrival = 0.05;     // [m]
  static constexpr double kHeadingGain = 4.0;  // [1/s]
  static constexpr double kMaxAngular = 4.0;   // [rad/s]
  struct Target {
    bool set = false;
    Vec2 position = Vec2::Zero();
    double heading = 0.0;
  };
  Vec2 cell_size() const {
    return Vec2(field_.field_length / kColumns, field_.field_width / kRows);
  }
  FieldGeometry field_;
  std::mt19937_64 random_;
  std::array<Target, kColumns * kRows> targets_{};
};

constexpr double kChipSpeed = 4.0;         // [m/s]
constexpr std::size_t kHistoryTicks = 10;  // truth kept for capture-time comparisons (150 ms)
constexpr double kSameTime = 1e-6;         // [s]
constexpr double kMetresPerMillimetre = 0.001;
constexpr double kPredictionHorizon = 0.3;  // [s] eq. (13) is measured this far ahead
constexpr double kSameHop = 0.1;  // [s] touchdown times closer than this are one touchdown
/// [s] after a kick, the vision delay (35 ms, 45 ms by the tick) and two frames to confirm the
/// new track pass before any tracker can know the ball's new velocity.
constexpr double kNewsOfTheKick = 0.1;
/// [m/s] a change of the true ball velocity within one tick beyond this is a kick or an impact
/// (the model's deceleration changes it by 0.04 m/s per tick at most).
constexpr double kVelocityJump = 0.3;
constexpr double kChipAngle = kPi / 4.0;

}  // namespace

void ErrorStats::add(double error) {
  sum_squares_ += error * error;
  max_ = std::max(max_, std::abs(error));
  ++count_;
}

double ErrorStats::rms() const {
  return count_ > 0 ? std::sqrt(sum_squares_ / count_) : 0.0;
}

RollingBallResult measure_rolling_ball(const TrackerParams& params,
                                       const sim::VisionRealism& realism, int kicks,
                                       std::optional<BallModelParams> published_ball_model) {
  RollingBallResult result;
  for (int k = 0; k < kicks; ++k) {
    TrackerHarness h(Division::kA, realism, 1 + k, params, published_ball_model);
    // From a corner across the field and through the cameras' overlaps.
    const double angle = 0.5 + 0.2 * k;
    h.place_ball(Vec2(-4.5, -3.0));
    h.run(0.5);
    h.kick_ball(4.0 * Vec2(std::cos(angle), std::sin(angle)));
    // The last change of the ball's velocity no tracker can know in advance: the kick, a
    // bounce off a wall.
    double last_jump = h.time();
    Vec2 previous = h.simulator().ball().velocity;
    for (int i = 0; i < 300; ++i) {
      const WorldState& w = h.tick();
      const sim::BallState truth = h.simulator().ball();
      if ((truth.velocity - previous).norm() > kVelocityJump) last_jump = h.time();
      previous = truth.velocity;
      if (truth.phase == BallPhase::kSliding && h.time() - last_jump >= kNewsOfTheKick) {
        result.sliding_velocity.add((w.ball.velocity - truth.velocity).norm());
      }
      if (truth.phase != BallPhase::kRolling) continue;
      result.position.add((w.ball.position - truth.position).norm());
      result.velocity.add((w.ball.velocity - truth.velocity).norm());
    }
  }
  return result;
}

MovingRobotsResult measure_moving_robots(const TrackerParams& params,
                                         const sim::VisionRealism& realism, double duration) {
  MovingRobotsResult result;
  TrackerHarness h(Division::kA, realism, 7, params);
  WaypointDriver driver(h.simulator().config().geometry, 11);
  for (TeamColor team : kTeamColors) {
    for (std::uint32_t id = 0; id < WaypointDriver::kCellsPerTeam; ++id) {
      h.place_robot({team, id}, driver.cell_center(WaypointDriver::cell_index({team, id})), 0.0);
    }
  }
  h.place_ball(Vec2(0.0, 0.0));
  constexpr double kSettle = 0.5;  // [s] the tracks start
  // The truth of the last ticks, to compare with estimates at capture times.
  std::vector<std::pair<double, std::vector<sim::RobotState>>> history;
  WorldState filtered;
  struct Prediction {
    double due = 0.0;  // [s]
    RobotId id;
    Vec2 position = Vec2::Zero();
  };
  std::vector<Prediction> predictions;
  while (h.time() < duration) {
    driver.drive(h);
    const WorldState& w = h.tick();
    const auto robots = h.simulator().robots();
    history.emplace_back(h.time(), std::vector<sim::RobotState>(robots.begin(), robots.end()));
    if (history.size() > kHistoryTicks) history.erase(history.begin());
    if (h.time() < kSettle) continue;
    if (const std::optional<double> capture = h.tracker().latest_capture()) {
      h.tracker().predict(*capture, filtered);
      for (std::size_t k = 0; k < history.size(); ++k) {
        const auto& [t, states] = history[k];
        if (std::abs(t - *capture) > kSameTime) continue;
        if (k > 0) {
          const auto& before = history[k - 1].second;
          const auto& now = history.back().second;
          const double dt = t - history[k - 1].first;
          const double ahead = h.time() - t;
          for (std::size_t i = 0; i < states.size() && i < before.size() && i < now.size(); ++i) {
            const Vec2 a = (states[i].velocity - before[i].velocity) / dt;
            const Vec2 p =
                states[i].position + states[i].velocity * ahead + 0.5 * ahead * ahead * a;
            result.oracle_position.add((p - now[i].position).norm());
          }
        }
        for (const sim::RobotState& truth : states) {
          const TrackedRobot* r = find(
              truth.id.team == TeamColor::kBlue ? filtered.ours : filtered.theirs, truth.id.id);
          if (r == nullptr) continue;
          result.filtered_position.add((r->position - truth.position).norm());
          result.filtered_velocity.add((r->velocity - truth.velocity).norm());
        }
      }
    }
    for (auto it = predictions.begin(); it != predictions.end();) {
      if (it->due > h.time() + kSameTime) {
        ++it;
        continue;
      }
      result.prediction.add((it->position - h.simulator().robot(it->id)->position).norm());
      it = predictions.erase(it);
    }
    for (const sim::RobotState& truth : h.simulator().robots()) {
      const TrackedRobot* r =
          find(truth.id.team == TeamColor::kBlue ? w.ours : w.theirs, truth.id.id);
      if (r == nullptr) {
        ++result.lost;
        continue;
      }
      if (h.time() + kPredictionHorizon < duration) {
        predictions.push_back(
            {h.time() + kPredictionHorizon, truth.id, predict_position(*r, kPredictionHorizon)});
      }
      result.position.add((r->position - truth.position).norm());
      (truth.id.team == TeamColor::kBlue ? result.own_position : result.opponent_position)
          .add((r->position - truth.position).norm());
      result.velocity.add((r->velocity - truth.velocity).norm());
      result.orientation.add(angle_difference(r->orientation, truth.orientation));
    }
  }
  return result;
}

ChipResult measure_chips(const TrackerParams& params, const sim::VisionRealism& realism,
                         int chips) {
  ChipResult result;
  const double vxy = kChipSpeed * std::cos(kChipAngle);
  const double vz = kChipSpeed * std::sin(kChipAngle);
  for (int k = 0; k < chips; ++k) {
    TrackerHarness h(Division::kA, realism, 100 + k, params);
    const double g = h.simulator().config().ball_model.gravity;
    const Vec2 start(-4.0 + 1.1 * (k % 8), -2.5 + 0.7 * (k % 4));
    const double angle = 0.4 + 0.8 * k;
    const Vec2 direction(std::cos(angle), std::sin(angle));
    h.place_ball(start);
    h.run(0.5);
    const double kick = h.time();
    h.kick_ball(vxy * direction, vz);
    const double flight = 2.0 * vz / g;
    const Vec2 landing = start + direction * vxy * flight;
    ++result.chips;
    bool seen = false, after_0_2 = false, after_0_3 = false;
    double last_error = 0.0;
    while (h.time() + TrackerHarness::kStepsPerTick * h.simulator().config().dt < kick + flight) {
      const WorldState& w = h.tick();
      const double since = h.time() - kick;
      const Vec2 target = w.ball.flying ? w.ball.landing_point : w.ball.position;
      const double error = (target - landing).norm();
      if (!after_0_2 && since >= 0.2 - kSameTime) {
        after_0_2 = true;
        result.after_0_2.add(error);
      }
      if (!after_0_3 && since >= 0.3 - kSameTime) {
        after_0_3 = true;
        result.after_0_3.add(error);
      }
      if (!w.ball.flying) continue;
      if (!seen) {
        seen = true;
        ++result.detected;
        result.at_detection.add(error);
        result.detection_delay.add(since);
      }
      // Still the first hop's touchdown (not the next one, after an early touchdown).
      if (std::abs(w.ball.landing_time - (kick + flight)) < kSameHop) last_error = error;
    }
    if (seen) result.before_landing.add(last_error);
  }
  return result;
}

int count_false_chips(const TrackerParams& params, const sim::VisionRealism& realism, int kicks) {
  int flagged = 0;
  for (int k = 0; k < kicks; ++k) {
    TrackerHarness h(Division::kA, realism, 200 + k, params);
    const Vec2 start(-4.5 + 0.4 * (k % 24), -3.5 + 0.3 * (k % 24));
    const double angle = 0.3 + 1.3 * k;
    const double speed = 1.0 + 5.0 * (k % 6) / 5.0;
    h.place_ball(start);
    h.run(0.5);
    h.kick_ball(speed * Vec2(std::cos(angle), std::sin(angle)));
    for (int i = 0; i < 100; ++i) flagged += h.tick().ball.flying;
  }
  return flagged;
}

PredictionJitterResult measure_prediction_jitter(const TrackerParams& params,
                                                 const sim::VisionRealism& realism,
                                                 TeamColor team) {
  PredictionJitterResult result;
  TrackerHarness h(Division::kA, realism, 5, params);
  const RobotId id{team, 0};
  h.place_robot(id, Vec2(-5.0, -1.0), 0.0);
  h.place_ball(Vec2(0.0, 3.0));
  const Vec2 velocity(1.5, 0.4);
  constexpr double kCruiseFrom = 1.0;   // [s] up to speed by then (3 m/s^2 from rest)
  constexpr double kCruiseUntil = 6.0;  // [s] still inside the field
  struct Prediction {
    double due = 0.0;  // [s]
    Vec2 tracked = Vec2::Zero();
    Vec2 raw = Vec2::Zero();
  };
  std::vector<Prediction> predictions;
  // The last three capture times and detections of the robot (one camera's).
  std::vector<std::pair<double, Vec2>> raw;
  while (h.time() < kCruiseUntil + kPredictionHorizon) {
    h.drive(id, velocity);
    const WorldState& w = h.tick();
    for (const SSL_DetectionFrame& frame : h.observation().detections) {
      const auto& robots = team == TeamColor::kBlue ? frame.robots_blue() : frame.robots_yellow();
      for (const SSL_DetectionRobot& r : robots) {
        if (r.robot_id() != id.id || (!raw.empty() && raw.back().first >= frame.t_capture())) {
          continue;
        }
        raw.emplace_back(frame.t_capture(), Vec2(r.x(), r.y()) * kMetresPerMillimetre);
        if (raw.size() > 3) raw.erase(raw.begin());
      }
    }
    const TrackedRobot* r = find(team == TeamColor::kBlue ? w.ours : w.theirs, id.id);
    if (r == nullptr || raw.size() < 3 || h.time() < kCruiseFrom || h.time() > kCruiseUntil) {
      continue;
    }
    const double dt1 = raw[2].first - raw[1].first, dt0 = raw[1].first - raw[0].first;
    TrackedRobot with_raw = *r;
    with_raw.acceleration =
        ((raw[2].second - raw[1].second) / dt1 - (raw[1].second - raw[0].second) / dt0) /
        (0.5 * (dt1 + dt0));
    predictions.push_back({h.time() + kPredictionHorizon, predict_position(*r, kPredictionHorizon),
                           predict_position(with_raw, kPredictionHorizon)});
    result.acceleration.add(r->acceleration.norm());
  }
  // The robot moves at constant velocity, so the truth at the end gives every earlier one.
  const sim::RobotState end = *h.simulator().robot(id);
  for (const Prediction& p : predictions) {
    const Vec2 truth = end.position + end.velocity * (p.due - h.time());
    result.error.add((p.tracked - truth).norm());
    result.raw_difference_error.add((p.raw - truth).norm());
  }
  return result;
}

}  // namespace susano::ai::test
