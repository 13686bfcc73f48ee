// The ball possession finder of the seed (TDP section 2.2, eq. (1)-(8)): which team owns the
// ball, rated from each robot's distance to the ball and the ball's angle off its heading.
// The equations and Susano's readings of them: docs/ai.md section 3.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "ai/world_state.h"
#include "common/geometry.h"

namespace susano::ai {

/// Which team the finder thinks owns the ball (TDP eq. (7)).
enum class Possession { kFriend, kOpponent, kAmbiguous };
/// "friend", "opponent" or "ambiguous", for annotations and traces.
std::string_view to_string(Possession possession);

/// The finder's constants, with the seed's values as defaults.
struct PossessionParams {
  /// TDP eq. (2): filtering coefficient alpha = 0.005, the weight of the newest speed sample,
  /// applied once per update when time_constant is 0 (the seed's literal form). At 66.7 Hz its
  /// time constant 1 / (alpha f) is 3 s, which loses a pass (docs/ai.md section 3).
  double alpha = 0.005;
  /// [s] Susano: eq. (2) per time instead of per update, alpha = 1 - exp(-dt / tau) for the dt
  /// since the last update, with tau = time_constant (0: per update, `alpha`). 0.05 s: a kick is
  /// seen on its first tick, while the kicker still owns the ball, and a ball stopped from
  /// 6.5 m/s is rated again 0.15 s later (docs/ai.md section 3).
  double time_constant = 0.05;
  /// TDP section 2.2 and eq. (8): speed threshold V_stop = 0.3 m/s [m/s].
  double stop_speed = 0.3;
  /// TDP eq. (3): limit distance of ball domination L_limit = 500 mm [m].
  double distance_limit = 0.5;
  /// TDP eq. (4): limit angle for controlling the ball with the dribbler, theta_robot =
  /// 90 degrees [rad].
  double angle_limit = to_radians(90.0);
  /// TDP eq. (7): minimum difference of the team ratings E_th = 0.005 (E is dimensionless).
  double evaluation_threshold = 0.005;
};

/// TDP eq. (1): a velocity as a speed and the polar angle of its direction.
struct PolarVelocity {
  double speed = 0.0;  // v_r [m/s], the speed scalar |v|
  double angle = 0.0;  // v_theta [rad] in (-pi, pi]: 0 towards the opponent's goal (+x)
};

/// TDP eq. (1) in the seed's polar frame at our goal centre: |v| and the team-frame direction
/// (the origin does not change a velocity; docs/ai.md section 3).
PolarVelocity polar_velocity(const Vec2& velocity);

/// TDP eq. (2): V_n = alpha v_n + (1 - alpha) V_{n-1}, on the speed scalar v_rn [m/s] (the
/// speed, not the vector: docs/ai.md section 3).
double filter_speed(double previous_filtered, double speed, double alpha);

/// TDP eq. (3): E_L = 1 - r_ball / L_limit for r_ball < L_limit, else 0. `distance` [m].
double distance_evaluation(double distance, double distance_limit);

/// TDP eq. (4): E_theta = 1 - |theta_ball| / theta_robot for |theta_ball| <= theta_robot,
/// else 0. `angle` [rad].
double angle_evaluation(double angle, double angle_limit);

/// One robot's rating of ball domination, TDP eq. (3)-(5), for annotations.
struct RobotPossessionEvaluation {
  std::uint32_t id = 0;
  bool ours = false;
  double distance = 0.0;    // r_ball [m], robot centre to ball centre
  double angle = 0.0;       // theta_ball [rad] in (-pi, pi], from the heading to the ball
  double e_distance = 0.0;  // E_L, eq. (3)
  double e_angle = 0.0;     // E_theta, eq. (4)
  double e_robot = 0.0;     // E_robot = E_L E_theta, eq. (5)
};

/// TDP eq. (3)-(5) for `robot` and a ball at `ball` [m]: r_ball between the centres, theta_ball
/// from the robot's heading to the direction of the ball.
RobotPossessionEvaluation evaluate_robot(const TrackedRobot& robot, const Vec2& ball,
                                         const PossessionParams& params);

/// TDP eq. (7): friend when E_friend > E_opponent + E_th, opponent when E_opponent > E_friend +
/// E_th, else ambiguous.
Possession compare_teams(double e_friend, double e_opponent, double evaluation_threshold);

/// TDP eq. (8): the filtered speed has just crossed above V_stop (V_n > V_stop and V_{n-1} <=
/// V_stop), which the seed takes for a kick.
bool kick_detected(double filtered_speed, double previous_filtered_speed, double stop_speed);

/// What the finder computed in its last update, for annotations.
struct PossessionReport {
  Possession estimate = Possession::kAmbiguous;
  bool ball_visible = false;             // false: nothing was computed, the estimate was kept
  bool ball_out = false;                 // the ball was out of the field: the estimate was reset
  PolarVelocity velocity;                // eq. (1), this update's measured ball velocity
  double filtered_speed = 0.0;           // V_n [m/s], eq. (2)
  double previous_filtered_speed = 0.0;  // V_{n-1} [m/s]
  bool evaluated = false;   // V_n <= V_stop: the estimate came from eq. (7) this update
  bool kick = false;        // eq. (8) fired this update
  bool holding = false;     // V_n > V_stop: the previous estimate was retained
  double e_friend = 0.0;    // E_friend, eq. (6)
  double e_opponent = 0.0;  // E_opponent, eq. (6)
};

/// TDP section 2.2 as a per-tick filter: filter the speed, reset to ambiguous when the ball is out
/// (FieldGeometry::ball_out), rate and compare while V_n <= V_stop, else keep the estimate
/// (docs/ai.md section 3 has the details). Allocation-free per update.
class PossessionFinder {
 public:
  explicit PossessionFinder(PossessionParams params = {});

  /// One tick: the new estimate.
  Possession update(const WorldState& world);

  /// The current estimate (ambiguous before the first update).
  Possession estimate() const { return report_.estimate; }
  /// The numbers behind the last update.
  const PossessionReport& report() const { return report_; }
  /// Our robots' ratings of the last update, in the world state's order.
  std::span<const RobotPossessionEvaluation> friends() const { return friends_; }
  /// The opponent's robots' ratings of the last update, in the world state's order.
  std::span<const RobotPossessionEvaluation> opponents() const { return opponents_; }
  const PossessionParams& params() const { return params_; }

  /// Forget the history (filter and estimate), as before the first update.
  void reset();

 private:
  PossessionParams params_;
  PossessionReport report_;
  bool started_ = false;    // the filter holds a value
  double last_time_ = 0.0;  // [s] world time of the last update with a visible ball
  std::vector<RobotPossessionEvaluation> friends_;
  std::vector<RobotPossessionEvaluation> opponents_;
};

}  // namespace susano::ai
