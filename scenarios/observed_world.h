// The world as a scripted controller sees it: ball and robots merged from the detection frames of
// all cameras, in metres, with velocities from successive frames. Deliberately simple (no
// filtering beyond averaging); the AI has its own tracker.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "common/ids.h"
#include "common/observation.h"
#include "common/referee_situation.h"

namespace susano::scenarios {

struct SeenBall {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
};

struct SeenRobot {
  RobotId id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m]
  double orientation = 0.0;                            // [rad]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
  double last_seen = 0.0;  // [s] when a camera last reported it (earlier: position predicted)
};

class ObservedWorld {
 public:
  /// A robot not reported for longer than this [s] is taken off the picture (vision misses a
  /// detection now and then: 2% of frames in the realistic preset).
  static constexpr double kKeepUnseen = 0.2;

  explicit ObservedWorld(TeamColor own_color) : own_color_(own_color), referee_(own_color) {}

  /// Takes this tick's observation: merges its frames, updates geometry and referee state.
  void update(const Observation& observation);

  double time() const { return time_; }
  TeamColor own_color() const { return own_color_; }
  const FieldGeometry& field() const { return field_; }
  /// The ball model of the geometry packet (the default model until a packet carries one).
  const BallModel& ball_model() const { return ball_model_; }
  /// The ball: the cameras' (kept where last seen while they miss it), or on the front of an own
  /// robot whose radio feedback says the ball touches its dribbler while no camera sees the
  /// ball (under `realistic` the robot hides a ball it holds).
  const std::optional<SeenBall>& ball() const { return ball_; }
  /// True when own robot `id`'s latest radio feedback said the ball touches its dribbler.
  bool dribbler_contact(std::uint32_t id) const { return id < contact_.size() && contact_[id]; }
  /// Own and opponent robots, ordered by id. A robot the cameras missed for a moment (less than
  /// kKeepUnseen) stays, moved on at its last velocity.
  const std::vector<SeenRobot>& own_robots() const { return own_; }
  const std::vector<SeenRobot>& opponents() const { return opponents_; }
  const RefereeSituationTracker& referee() const { return referee_; }
  /// The referee's situation, except that a kickoff, free kick or penalty counts as running play
  /// once the ball has moved 0.05 m (the rules' "in play"): the command itself stays unchanged.
  GameSituation situation() const { return situation_; }

  /// +1 when our goal is at positive x, -1 otherwise.
  int own_side() const { return referee_.own_goal_on_positive_x() ? 1 : -1; }
  Eigen::Vector2d own_goal() const { return field_.goal_center(own_side()); }
  Eigen::Vector2d opponent_goal() const { return field_.goal_center(-own_side()); }

 private:
  void update_situation(const Observation& observation);
  void merge_robots(const std::vector<const SSL_DetectionFrame*>& frames, bool blue,
                    std::vector<SeenRobot>& robots, double dt);

  struct RobotSum {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d heading = Eigen::Vector2d::Zero();
    int count = 0;
  };

  TeamColor own_color_;
  std::vector<const SSL_DetectionFrame*> frames_;  // this tick's latest frame per camera
  std::array<RobotSum, kRobotIdsPerTeam> sums_{};  // per pattern id, reused every tick
  std::vector<SeenRobot> merged_;                  // scratch, swapped with own_ / opponents_
  double time_ = 0.0;
  FieldGeometry field_ = FieldGeometry::division_b();
  bool field_from_packet_ = false;
  BallModel ball_model_;
  std::optional<SeenBall> ball_;
  std::array<bool, kRobotIdsPerTeam> contact_{};  // per own id: the latest feedback's contact
  std::vector<SeenRobot> own_;
  std::vector<SeenRobot> opponents_;
  RefereeSituationTracker referee_;
  /// Drops own robots beyond the referee's max_allowed_bots (the ones a card took off).
  void keep_allowed_robots(const Observation& observation);
  GameSituation situation_ = GameSituation::kHalt;
  std::uint32_t command_counter_ = 0;
  std::optional<Eigen::Vector2d> ball_at_command_;  // where the ball was when the command came
  std::optional<double> command_time_;              // [s] when the command came

  /// Time [s] to take a kickoff or free kick before the ball is in play anyway (rules 5.4).
  double kick_timeout() const {
    constexpr double kDivisionA = 5.0, kDivisionB = 10.0;  // [s]
    return field_.division == Division::kA ? kDivisionA : kDivisionB;
  }
};

}  // namespace susano::scenarios
