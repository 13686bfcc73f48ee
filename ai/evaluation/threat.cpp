// Threat rating: a weighted sum of proximity to our goal, the open angle of our goal past our
// keeper, and the chance that a pass from the ball reaches the opponent past our robots; the
// ball holder is the top threat.
#include "ai/evaluation/threat.h"

#include <algorithm>
#include <cmath>

#include "ai/evaluation/open_angles.h"
#include "ai/evaluation/pass_path.h"
#include "ai/evaluation/shot.h"

namespace susano::ai {

namespace {

/// Guards divisions by a parameter that may be zero.
constexpr double kMinDivisor = 1e-9;
/// Our robots that can intercept: every id fits.
constexpr std::size_t kMaxInterceptors = static_cast<std::size_t>(kMaxRobotId) + 1;

}  // namespace

Threats rate_threats(const WorldState& world, const BallModel& model, const ThreatParams& params,
                     std::span<const std::uint32_t> ignore) {
  Threats out;
  const FieldGeometry& field = world.field;
  const Vec2 goal = world.own_goal();
  const Segment mouth = goal_mouth(field, -1, params.post_margin);

  // Our keeper is the only obstacle of the open angle; the others but `ignore` intercept (the
  // keeper stays in its area).
  std::array<Circle, 1> keeper;
  std::size_t keepers = 0;
  std::array<TrackedRobot, kMaxInterceptors> interceptors;
  std::size_t n_interceptors = 0;
  for (const TrackedRobot& r : world.ours) {
    if (r.id == world.our_keeper) {
      if (keepers == 0)
        keeper[keepers++] = {r.position, field.max_robot_radius + field.ball_radius};
      continue;
    }
    if (std::find(ignore.begin(), ignore.end(), r.id) != ignore.end()) continue;
    if (n_interceptors < interceptors.size()) interceptors[n_interceptors++] = r;
  }
  const std::span<const TrackedRobot> ours(interceptors.data(), n_interceptors);

  // The ball holder: the opponent nearest the ball, if near enough.
  int holder = -1;
  double holder_distance = params.ball_holder_distance;
  for (std::size_t i = 0; i < world.theirs.size(); ++i) {
    const double d = (world.theirs[i].position - world.ball.position).norm();
    if (world.ball.visible && !world.ball.flying && d <= holder_distance) {
      holder_distance = d;
      holder = static_cast<int>(i);
    }
  }

  const double weights = params.proximity_weight + params.angle_weight + params.receive_weight;
  const std::size_t n = std::min(world.theirs.size(), out.ratings.size());
  for (std::size_t i = 0; i < n; ++i) {
    const TrackedRobot& r = world.theirs[i];
    ThreatRating& t = out.ratings[out.count++];
    t.id = r.id;
    t.index = static_cast<int>(i);
    if (!is_finite(r.position)) continue;  // a bad track rates 0
    const double d = (r.position - goal).norm();
    t.proximity = std::clamp((params.far_distance - d) /
                                 std::max(params.far_distance - params.near_distance, kMinDivisor),
                             0.0, 1.0);
    if (r.position.x() > goal.x()) {  // behind our goal line it has no angle on it
      const OpenAngles angles = open_angles(r.position, mouth, std::span(keeper).first(keepers));
      const AngleInterval* widest = angles.widest();
      t.open_angle = widest ? widest->width() : 0.0;
    }
    t.angle_factor = std::min(1.0, t.open_angle / std::max(params.good_open_angle, kMinDivisor));
    t.has_ball = static_cast<int>(i) == holder;
    if (t.has_ball) {
      t.receive = 1.0;
    } else {
      const double distance = (r.position - world.ball.position).norm();
      const double kick =
          std::min(model.kick_speed_for(distance, params.receive_speed), params.max_kick_speed);
      const PassPath path = PassPath::straight(model, world.ball.position, r.position, kick);
      t.receive = 1.0 - pass_risk(path, ours, field.max_robot_radius + field.ball_radius,
                                  params.interception)
                            .risk;
    }
    t.threat = t.has_ball
                   ? 1.0
                   : (params.proximity_weight * t.proximity + params.angle_weight * t.angle_factor +
                      params.receive_weight * t.receive) /
                         std::max(weights, kMinDivisor);
  }
  std::sort(out.ratings.begin(), out.ratings.begin() + out.count,
            [](const ThreatRating& a, const ThreatRating& b) {
              if (a.threat != b.threat) return a.threat > b.threat;
              return a.id < b.id;
            });
  return out;
}

}  // namespace susano::ai
