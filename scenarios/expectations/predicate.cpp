#include "scenarios/expectations/predicate.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include "common/geometry.h"
#include "scenarios/analysis/match_play_input.h"

namespace susano::scenarios {

namespace sp = susano::scenario;

namespace {

std::string format(const char* pattern, double a) {
  char text[96];
  std::snprintf(text, sizeof text, pattern, a);
  return text;
}

std::string point_text(const Eigen::Vector2d& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.3f, %.3f)", p.x(), p.y());
  return text;
}

std::string robot_text(const RobotId& id) {
  return std::string(to_string(id.team)) + " " + std::to_string(id.id);
}

std::optional<TeamColor> color_of(::Team team) {
  if (team == ::BLUE) return TeamColor::kBlue;
  if (team == ::YELLOW) return TeamColor::kYellow;
  return std::nullopt;
}

/// A set of robots from the file: a team, and optionally some of its ids. Empty: anyone.
struct RobotSet {
  std::optional<TeamColor> team;
  std::vector<std::uint32_t> ids;

  static RobotSet from(bool has, const sp::Robots& r) {
    RobotSet s;
    if (!has) return s;
    s.team = color_of(r.team());
    if (r.has_id()) s.ids.push_back(r.id());
    for (std::uint32_t id : r.ids()) s.ids.push_back(id);
    return s;
  }

  bool matches(const RobotId& id) const {
    if (team && id.team != *team) return false;
    return ids.empty() || std::find(ids.begin(), ids.end(), id.id) != ids.end();
  }

  std::string describe() const {
    if (!team) return "anyone";
    std::string s(to_string(*team));
    if (ids.size() == 1) return s + " " + std::to_string(ids[0]);
    if (ids.empty()) return s;
    s += " {";
    for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
    return s + "}";
  }
};

// ---- play events -------------------------------------------------------------------------------

/// True at a tick with a play event that `match` accepts.
class EventPredicate : public Predicate {
 public:
  bool evaluate(const TickView& view) override {
    seen_.reset();
    for (const PlayEvent& e : view.events) {
      if (match(e)) {
        seen_ = e;
        return true;
      }
    }
    return false;
  }
  std::string explain(const TickView& view) const override {
    if (seen_) {
      std::string text = what() + ": " + robot_text(seen_->robot) +
                         format(" at %.3f s", seen_->time) + ", ball at " +
                         point_text(seen_->ball_position);
      if (seen_->kick) {
        text += " (kick by " + robot_text(seen_->kick->kicker) +
                format(" at %.3f s", seen_->kick->time) + format(", %.2f m/s)", seen_->kick->speed);
      }
      return text;
    }
    return "no " + what() + " at this tick" +
           (view.recent_play.empty() ? std::string(" (no kicks so far)")
                                     : " (so far: " + view.recent_play + ")");
  }

 protected:
  virtual bool match(const PlayEvent& e) const = 0;
  virtual std::string what() const = 0;

 private:
  std::optional<PlayEvent> seen_;
};

class PassCompletedPredicate : public EventPredicate {
 public:
  explicit PassCompletedPredicate(const sp::PassCompleted& p)
      : from_(RobotSet::from(p.has_from(), p.from())),
        to_(RobotSet::from(p.has_to(), p.to())),
        min_length_(p.min_length()) {}

 protected:
  bool match(const PlayEvent& e) const override {
    return e.type == PlayEventType::kPass && e.kick && from_.matches(e.kick->kicker) &&
           to_.matches(e.robot) && (e.ball_position - e.kick->position).norm() >= min_length_;
  }
  std::string what() const override {
    return "pass from " + from_.describe() + " to " + to_.describe() +
           (min_length_ > 0.0 ? format(" of at least %.2f m", min_length_) : "");
  }

 private:
  RobotSet from_, to_;
  double min_length_;
};

class PassInterceptedPredicate : public EventPredicate {
 public:
  explicit PassInterceptedPredicate(const sp::PassIntercepted& p)
      : from_(RobotSet::from(p.has_from(), p.from())), by_(RobotSet::from(p.has_by(), p.by())) {}

 protected:
  bool match(const PlayEvent& e) const override {
    return e.type == PlayEventType::kInterception && e.kick && !e.kick->shot &&
           from_.matches(e.kick->kicker) && by_.matches(e.robot);
  }
  std::string what() const override {
    return "pass from " + from_.describe() + " intercepted by " + by_.describe();
  }

 private:
  RobotSet from_, by_;
};

class ShotPredicate : public EventPredicate {
 public:
  explicit ShotPredicate(const sp::Shot& p)
      : by_(RobotSet::from(p.has_by(), p.by())), on_target_(p.on_target()) {}

 protected:
  bool match(const PlayEvent& e) const override {
    return e.type == PlayEventType::kKick && e.kick && e.kick->shot &&
           (!on_target_ || e.kick->on_target) && by_.matches(e.robot);
  }
  std::string what() const override {
    return std::string(on_target_ ? "shot on target" : "shot") + " by " + by_.describe();
  }

 private:
  RobotSet by_;
  bool on_target_;
};

class GoalPredicate : public EventPredicate {
 public:
  explicit GoalPredicate(const sp::Goal& p)
      : team_(p.has_team() ? color_of(p.team()) : std::nullopt) {}

 protected:
  bool match(const PlayEvent& e) const override {
    return e.type == PlayEventType::kGoal && (!team_ || e.team == *team_);
  }
  std::string what() const override {
    return "goal" + (team_ ? " for " + std::string(to_string(*team_)) : std::string());
  }

 private:
  std::optional<TeamColor> team_;
};

class TouchPredicate : public EventPredicate {
 public:
  explicit TouchPredicate(const sp::Touch& p) : by_(RobotSet::from(p.has_by(), p.by())) {}

 protected:
  bool match(const PlayEvent& e) const override {
    return e.type == PlayEventType::kTouch && by_.matches(e.robot);
  }
  std::string what() const override { return "touch by " + by_.describe(); }

 private:
  RobotSet by_;
};

class KickPredicate : public EventPredicate {
 public:
  explicit KickPredicate(const sp::KickMade& p)
      : by_(RobotSet::from(p.has_by(), p.by())),
        chip_(p.has_chip() ? std::optional<bool>(p.chip()) : std::nullopt) {}

 protected:
  bool match(const PlayEvent& e) const override {
    return e.type == PlayEventType::kKick && e.kick && by_.matches(e.robot) &&
           (!chip_ || e.kick->chip() == *chip_);
  }
  std::string what() const override {
    return std::string(chip_ ? (*chip_ ? "chip" : "straight kick") : "kick") + " by " +
           by_.describe();
  }

 private:
  RobotSet by_;
  std::optional<bool> chip_;
};

/// A touch by `by` before a time and before the ball crossed a line.
class BallInterceptedPredicate : public Predicate {
 public:
  explicit BallInterceptedPredicate(const sp::BallIntercepted& p)
      : by_(RobotSet::from(true, p.by())),
        before_time_(p.has_before_time() ? std::optional<double>(p.before_time()) : std::nullopt) {
    if (p.has_before_line()) {
      line_ = Segment{{p.before_line().a().x(), p.before_line().a().y()},
                      {p.before_line().b().x(), p.before_line().b().y()}};
    }
  }

  bool evaluate(const TickView& view) override {
    const Eigen::Vector2d ball = view.tick.simulator.ball().position;
    bool touched = false;
    for (const PlayEvent& e : view.events) {
      if (e.type == PlayEventType::kTouch && by_.matches(e.robot)) touched = true;
    }
    const bool in_time = !before_time_ || view.tick.time <= *before_time_;
    const bool result = touched && in_time && !crossed_at_;
    if (line_ && previous_ball_ && !crossed_at_ &&
        segment_intersection(Segment{*previous_ball_, ball}, *line_)) {
      crossed_at_ = view.tick.time;
    }
    previous_ball_ = ball;
    return result;
  }

  std::string explain(const TickView& view) const override {
    if (crossed_at_) return format("the ball crossed the line at %.3f s", *crossed_at_);
    if (before_time_ && view.tick.time > *before_time_) {
      return "not touched by " + by_.describe() + format(" before %.3f s", *before_time_);
    }
    return "no touch by " + by_.describe() + " at this tick; ball at " +
           point_text(view.tick.simulator.ball().position);
  }

 private:
  RobotSet by_;
  std::optional<double> before_time_;
  std::optional<Segment> line_;
  std::optional<Eigen::Vector2d> previous_ball_;
  std::optional<double> crossed_at_;
};

// ---- states ------------------------------------------------------------------------------------

/// The ball at `p`, `z` [m] high, lies in the region.
bool region_contains(const sp::Region& region, const TickView& view, const Eigen::Vector2d& p,
                     double z) {
  const FieldGeometry& g = view.config.sim.geometry;
  switch (region.shape_case()) {
    case sp::Region::kRectangle: {
      const auto& r = region.rectangle();
      return p.x() >= r.min().x() && p.x() <= r.max().x() && p.y() >= r.min().y() &&
             p.y() <= r.max().y();
    }
    case sp::Region::kCircle: {
      const auto& c = region.circle();
      return (p - Eigen::Vector2d(c.center().x(), c.center().y())).norm() <= c.radius();
    }
    case sp::Region::kArea:
      break;
    default:
      return true;  // no region: anywhere
  }
  const bool blue_positive = view.tick.referee.blue_team_on_positive_half();
  const auto side_of = [&](TeamColor team) {
    return (team == TeamColor::kBlue) == blue_positive ? 1 : -1;
  };
  switch (region.area()) {
    case sp::Region::FIELD:
      return g.in_field(p, g.ball_radius);
    case sp::Region::BLUE_HALF:
      return g.in_field(p, g.ball_radius) && p.x() * side_of(TeamColor::kBlue) >= 0.0;
    case sp::Region::YELLOW_HALF:
      return g.in_field(p, g.ball_radius) && p.x() * side_of(TeamColor::kYellow) >= 0.0;
    case sp::Region::BLUE_DEFENSE_AREA:
      return g.in_defense_area(side_of(TeamColor::kBlue), p);
    case sp::Region::YELLOW_DEFENSE_AREA:
      return g.in_defense_area(side_of(TeamColor::kYellow), p);
    case sp::Region::BLUE_GOAL:
    case sp::Region::YELLOW_GOAL: {
      const int side =
          side_of(region.area() == sp::Region::BLUE_GOAL ? TeamColor::kBlue : TeamColor::kYellow);
      const double beyond = g.half_length() + g.line_thickness / 2.0 + g.ball_radius;
      return p.x() * side > beyond && p.x() * side < g.half_length() + g.goal_depth &&
             std::abs(p.y()) < g.goal_width / 2.0 && z < g.goal_height;
    }
    case sp::Region::CENTER_CIRCLE:
      return p.norm() <= g.center_circle_radius;
  }
  return false;
}

std::string ball_text(const TickView& view) {
  const sim::BallState b = view.tick.simulator.ball();
  return "ball at " + point_text(b.position) +
         (b.z > 0.0 ? format(", %.3f m high", b.z) : std::string());
}

class BallInPredicate : public Predicate {
 public:
  explicit BallInPredicate(const sp::Region& region) : region_(region) {}

  bool evaluate(const TickView& view) override {
    const sim::BallState b = view.tick.simulator.ball();
    return region_contains(region_, view, b.position, b.z);
  }
  std::string explain(const TickView& view) const override { return ball_text(view); }

 private:
  sp::Region region_;
};

/// A touchdown: the ball was in the air at the last tick and is on the ground now, or bounced
/// (fell, and rises again) in between.
class BallLandedPredicate : public Predicate {
 public:
  explicit BallLandedPredicate(const sp::BallLanded& p) : region_(p.region()) {}

  bool evaluate(const TickView& view) override {
    const sim::BallState b = view.tick.simulator.ball();
    const bool landed = was_flying_ && (b.z <= 0.0 || (was_falling_ && b.vz > 0.0));
    if (landed) last_landing_ = b.position;
    was_flying_ = b.z > 0.0;
    was_falling_ = b.vz < 0.0;
    return landed && region_contains(region_, view, b.position, b.z);
  }
  std::string explain(const TickView& view) const override {
    return (last_landing_ ? "last touchdown near " + point_text(*last_landing_)
                          : std::string("no touchdown yet")) +
           "; " + ball_text(view);
  }

 private:
  sp::Region region_;
  bool was_flying_ = false;
  bool was_falling_ = false;
  std::optional<Eigen::Vector2d> last_landing_;
};

class RobotNearPredicate : public Predicate {
 public:
  explicit RobotNearPredicate(const sp::RobotNear& p)
      : robots_(RobotSet::from(true, p.robot())), near_(p) {
    if (p.has_other()) other_ = RobotSet::from(true, p.other());
  }

  bool evaluate(const TickView& view) override {
    return nearest(view).distance <= near_.distance();
  }
  std::string explain(const TickView& view) const override {
    const Nearest n = nearest(view);
    if (!n.robot) return "no robot of " + robots_.describe() + " on the field";
    std::string target = "the ball";
    if (near_.target_case() == sp::RobotNear::kPoint) {
      target = point_text({near_.point().x(), near_.point().y()});
    } else if (near_.target_case() == sp::RobotNear::kOther) {
      target = n.other ? robot_text(*n.other) : "no robot of " + other_.describe();
    }
    return "nearest: " + robot_text(*n.robot) + " at " + point_text(n.position) +
           format(", %.3f m from ", n.distance) + target +
           format(" (within %.3f m wanted)", near_.distance());
  }

 private:
  struct Nearest {
    double distance = std::numeric_limits<double>::infinity();
    std::optional<RobotId> robot;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    std::optional<RobotId> other;  // the nearest robot of `other`
  };

  Nearest nearest(const TickView& view) const {
    Nearest best;
    const auto robots = view.tick.simulator.robots();
    for (const sim::RobotState& r : robots) {
      if (!robots_.matches(r.id)) continue;
      double d = std::numeric_limits<double>::infinity();
      std::optional<RobotId> other;
      switch (near_.target_case()) {
        case sp::RobotNear::kPoint:
          d = (r.position - Eigen::Vector2d(near_.point().x(), near_.point().y())).norm();
          break;
        case sp::RobotNear::kBall:
          d = (r.position - view.tick.simulator.ball().position).norm();
          break;
        case sp::RobotNear::kOther:
          for (const sim::RobotState& o : robots) {
            if (o.id == r.id || !other_.matches(o.id)) continue;
            const double od = (r.position - o.position).norm();
            if (od < d) {
              d = od;
              other = o.id;
            }
          }
          break;
        default:
          break;
      }
      if (d < best.distance) {
        best.distance = d;
        best.robot = r.id;
        best.position = r.position;
        best.other = other;
      }
    }
    return best;
  }

  RobotSet robots_;
  RobotSet other_;
  sp::RobotNear near_;
};

class HasBallPredicate : public Predicate {
 public:
  explicit HasBallPredicate(const sp::HasBall& p) : robots_(RobotSet::from(true, p.robot())) {}

  bool evaluate(const TickView& view) override {
    for (const sim::RobotState& r : view.tick.simulator.robots()) {
      if (robots_.matches(r.id) && r.dribbler_ball_contact) return true;
    }
    return false;
  }
  std::string explain(const TickView& view) const override {
    const Eigen::Vector2d ball = view.tick.simulator.ball().position;
    std::string nearest = "no robot of " + robots_.describe();
    double best = std::numeric_limits<double>::infinity();
    for (const sim::RobotState& r : view.tick.simulator.robots()) {
      if (!robots_.matches(r.id)) continue;
      const double d = (r.position - ball).norm();
      if (d < best) {
        best = d;
        nearest = robot_text(r.id) + format(" is %.3f m from it", d);
      }
    }
    return "nobody of " + robots_.describe() + " holds the ball at " + point_text(ball) + ": " +
           nearest;
  }

 private:
  RobotSet robots_;
};

class LastTouchPredicate : public Predicate {
 public:
  explicit LastTouchPredicate(const sp::LastTouch& p) : by_(RobotSet::from(true, p.by())) {}

  bool evaluate(const TickView& view) override {
    return view.play.last_touch() && by_.matches(*view.play.last_touch());
  }
  std::string explain(const TickView& view) const override {
    return view.play.last_touch() ? "last touch by " + robot_text(*view.play.last_touch())
                                  : std::string("no touch since play started");
  }

 private:
  RobotSet by_;
};

class BallSpeedPredicate : public Predicate {
 public:
  explicit BallSpeedPredicate(const sp::BallSpeed& p)
      : min_(p.has_min() ? p.min() : 0.0),
        max_(p.has_max() ? p.max() : std::numeric_limits<double>::infinity()) {}

  bool evaluate(const TickView& view) override {
    const double s = speed(view);
    return s >= min_ && s <= max_;
  }
  std::string explain(const TickView& view) const override {
    return format("ball speed %.3f m/s", speed(view));
  }

 private:
  static double speed(const TickView& view) {
    const sim::BallState b = view.tick.simulator.ball();
    return std::sqrt(b.velocity.squaredNorm() + b.vz * b.vz);
  }
  double min_, max_;
};

class BallHeightPredicate : public Predicate {
 public:
  explicit BallHeightPredicate(const sp::BallHeight& p)
      : min_(p.has_min() ? p.min() : 0.0),
        max_(p.has_max() ? p.max() : std::numeric_limits<double>::infinity()) {}

  bool evaluate(const TickView& view) override {
    const double z = view.tick.simulator.ball().z;
    return z >= min_ && z <= max_;
  }
  std::string explain(const TickView& view) const override {
    return format("ball %.3f m high", view.tick.simulator.ball().z);
  }

 private:
  double min_, max_;
};

/// The ball against the model's prediction from the last kick, until the next touch.
class BallFollowsModelPredicate : public Predicate {
 public:
  explicit BallFollowsModelPredicate(const sp::BallFollowsModel& p) : tolerance_(p.tolerance()) {}

  bool evaluate(const TickView& view) override {
    const sim::BallState ball = view.tick.simulator.ball();
    if (!model_) model_.emplace(view.config.sim.ball_model);
    for (const sim::SimEvent& e : view.tick.sim_events) {
      if (e.type == sim::SimEventType::kKick) {
        Kick k;
        k.time = e.time;
        k.position = e.position;
        k.robot = e.robot;
        // The ball's flight since the kick changed only its vertical speed (no friction in the
        // air); on the ground the model starts from the kick's speed itself.
        const double elapsed = view.tick.time - e.time;
        k.direction = ball.velocity.norm() > 0.0 ? Eigen::Vector2d(ball.velocity.normalized())
                                                 : Eigen::Vector2d::Zero();
        k.chip = e.kick_angle > 0.0;
        if (k.chip) {
          const double vz0 = ball.vz + view.config.sim.ball_model.gravity * elapsed;
          const double vxy = ball.velocity.norm();
          k.speed = std::hypot(vxy, vz0);
          k.angle = std::atan2(vz0, vxy);
        } else {
          k.speed = e.speed;
          k.angle = 0.0;
        }
        kick_ = k;
      } else if (e.type == sim::SimEventType::kTouch && kick_ && e.robot != kick_->robot) {
        kick_.reset();  // touched: the model no longer applies
      }
    }
    if (!kick_) return true;
    predicted_ = prediction(view.tick.time);
    error_ = (ball.position - predicted_).norm();
    return error_ <= tolerance_;
  }

  std::string explain(const TickView& view) const override {
    if (!kick_) return "no kick to follow";
    return "ball at " + point_text(view.tick.simulator.ball().position) + ", model " +
           point_text(predicted_) + format(": %.3f m off", error_) +
           format(" %.3f s after the kick", view.tick.time - kick_->time) +
           format(" (tolerance %.3f m)", tolerance_);
  }

 private:
  struct Kick {
    double time = 0.0;
    RobotId robot;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d direction = Eigen::Vector2d::Zero();
    double speed = 0.0;  // [m/s] 3D at the kick
    double angle = 0.0;  // [rad]
    bool chip = false;
  };

  Eigen::Vector2d prediction(double now) const {
    const double t = now - kick_->time;
    const double distance = kick_->chip
                                ? model_->chip_state_at(kick_->speed, kick_->angle, t).distance
                                : model_->state_at(kick_->speed, t).distance;
    return kick_->position + kick_->direction * distance;
  }

  double tolerance_;
  std::optional<BallModel> model_;
  std::optional<Kick> kick_;
  Eigen::Vector2d predicted_ = Eigen::Vector2d::Zero();
  double error_ = 0.0;
};

class PossessionPredicate : public Predicate {
 public:
  explicit PossessionPredicate(const sp::Possession& p)
      : team_(*color_of(p.team())), estimate_(p.estimate()) {}

  bool evaluate(const TickView& view) override {
    return view.tick.command(team_).annotations.possession == estimate_;
  }
  std::string explain(const TickView& view) const override {
    const std::string& now = view.tick.command(team_).annotations.possession;
    return std::string(to_string(team_)) + " estimates possession as " +
           (now.empty() ? std::string("nothing (no annotation)") : "'" + now + "'");
  }

 private:
  TeamColor team_;
  std::string estimate_;
};

// ---- rules -------------------------------------------------------------------------------------

/// Robots of `team` (or both) during a command, after a grace period.
class CommandRulePredicate : public Predicate {
 public:
  CommandRulePredicate(std::optional<TeamColor> team, double grace, Referee_Command command)
      : team_(team), grace_(grace), command_(command) {}

  bool evaluate(const TickView& view) override {
    problem_.clear();
    // The referee placing the ball (it jumps) starts the grace again: nobody can be blamed for
    // a ball put down next to it.
    const Eigen::Vector2d ball = view.tick.simulator.ball().position;
    if (last_ball_ && (ball - *last_ball_).norm() > kBallJump) placed_at_ = view.tick.time;
    last_ball_ = ball;
    if (view.tick.referee.command() != command_) return true;
    const double since = std::max(view.command_since, placed_at_.value_or(view.command_since));
    if (view.tick.time - since < grace_) return true;
    for (const sim::RobotState& r : view.tick.simulator.robots()) {
      if (team_ && r.id.team != *team_) continue;
      problem_ = check(view, r);
      if (!problem_.empty()) return false;
    }
    return true;
  }
  std::string explain(const TickView& view) const override {
    if (view.tick.referee.command() != command_) {
      return "the command is " + Referee_Command_Name(view.tick.referee.command());
    }
    if (!problem_.empty()) {
      return problem_ + format(" %.3f s after ", view.tick.time - view.command_since) +
             Referee_Command_Name(command_);
    }
    return "every robot keeps the " + Referee_Command_Name(command_) + " rules";
  }

 protected:
  /// What robot `r` does wrong, or nothing.
  virtual std::string check(const TickView& view, const sim::RobotState& r) const = 0;

 private:
  /// [m] farther than a ball can roll in a tick (15 m/s for 15 ms): it was placed.
  static constexpr double kBallJump = 0.25;

  std::optional<TeamColor> team_;
  double grace_;
  Referee_Command command_;
  std::string problem_;
  std::optional<Eigen::Vector2d> last_ball_;
  std::optional<double> placed_at_;  // [s] when the ball was last placed by the referee
};

class StopRulesPredicate : public CommandRulePredicate {
 public:
  explicit StopRulesPredicate(const sp::StopRules& p)
      : CommandRulePredicate(p.has_team() ? color_of(p.team()) : std::nullopt,
                             p.has_grace() ? p.grace() : kRulesGrace, Referee_Command_STOP) {}

 protected:
  std::string check(const TickView& view, const sim::RobotState& r) const override {
    const auto& rules = view.config.referee.rules;
    const double min_distance = rules.stop_ball_distance +
                                view.config.sim.geometry.max_robot_radius -
                                view.config.referee.distance_tolerance;
    const double speed = r.velocity.norm();
    if (speed > rules.stop_max_speed) {
      return robot_text(r.id) + format(" at %.3f m/s", speed) +
             format(" (STOP: at most %.2f m/s)", rules.stop_max_speed);
    }
    const double d = (r.position - view.tick.simulator.ball().position).norm();
    if (d < min_distance) {
      return robot_text(r.id) + " at " + point_text(r.position) +
             format(", %.3f m from the ball", d) +
             format(" (STOP: at least %.3f m, centre to ball)", min_distance);
    }
    return {};
  }

 private:
  static constexpr double kRulesGrace = 2.0;  // [s] to slow down and get away (rules 5.1.2)
};

class HaltRulesPredicate : public CommandRulePredicate {
 public:
  explicit HaltRulesPredicate(const sp::HaltRules& p)
      : CommandRulePredicate(p.has_team() ? color_of(p.team()) : std::nullopt,
                             p.has_grace() ? p.grace() : kBrakingTime, Referee_Command_HALT),
        speed_(p.has_speed() ? p.speed() : kStill) {}

 protected:
  std::string check(const TickView&, const sim::RobotState& r) const override {
    const double speed = r.velocity.norm();
    if (speed <= speed_) return {};
    return robot_text(r.id) + format(" moves at %.3f m/s", speed) +
           format(" (HALT: at most %.3f m/s)", speed_);
  }

 private:
  static constexpr double kBrakingTime = 2.0;  // [s] the rules give robots to stop (rules 5.1)
  static constexpr double kStill = 0.05;       // [m/s] slower counts as standing
  double speed_;
};

class NoCollisionPredicate : public Predicate {
 public:
  explicit NoCollisionPredicate(const sp::NoCollision& p)
      : speed_(p.speed()), team_(p.has_team() ? color_of(p.team()) : std::nullopt) {}

  bool evaluate(const TickView& view) override {
    last_.reset();
    for (const sim::SimEvent& e : view.tick.sim_events) {
      if (e.type != sim::SimEventType::kRobotCollision || e.speed <= speed_) continue;
      if (team_ && e.robot.team != *team_ && e.other.team != *team_) continue;
      last_ = e;
      return false;
    }
    return true;
  }
  std::string explain(const TickView&) const override {
    if (!last_) return format("no collision above %.2f m/s", speed_);
    return robot_text(last_->robot) + " and " + robot_text(last_->other) + " collided at " +
           format("%.3f m/s", last_->speed) + " at " + point_text(last_->position) +
           format(" (at most %.2f m/s)", speed_);
  }

 private:
  double speed_;
  std::optional<TeamColor> team_;
  std::optional<sim::SimEvent> last_;
};

class RefereeCommandPredicate : public Predicate {
 public:
  explicit RefereeCommandPredicate(Referee_Command command) : command_(command) {}
  bool evaluate(const TickView& view) override { return view.tick.referee.command() == command_; }
  std::string explain(const TickView& view) const override {
    return "the command is " + Referee_Command_Name(view.tick.referee.command());
  }

 private:
  Referee_Command command_;
};

/// The team a game event is against (its details' by_team), read by reflection so that every
/// event type is covered.
std::optional<TeamColor> event_by_team(const GameEvent& event) {
  namespace pb = google::protobuf;
  const pb::Reflection* r = event.GetReflection();
  const pb::OneofDescriptor* oneof = GameEvent::descriptor()->FindOneofByName("event");
  if (oneof == nullptr) return std::nullopt;
  const pb::FieldDescriptor* set = r->GetOneofFieldDescriptor(event, oneof);
  if (set == nullptr || set->type() != pb::FieldDescriptor::TYPE_MESSAGE) return std::nullopt;
  const pb::Message& details = r->GetMessage(event, set);
  const pb::FieldDescriptor* by = details.GetDescriptor()->FindFieldByName("by_team");
  if (by == nullptr || by->type() != pb::FieldDescriptor::TYPE_ENUM) return std::nullopt;
  return color_of(static_cast<::Team>(details.GetReflection()->GetEnumValue(details, by)));
}

class GameEventPredicate : public Predicate {
 public:
  explicit GameEventPredicate(const sp::GameEventSeen& p)
      : type_(p.type()), team_(p.has_team() ? color_of(p.team()) : std::nullopt) {}

  bool evaluate(const TickView& view) override {
    for (const GameEvent& e : view.tick.game_events) {
      if (e.type() != type_) continue;
      if (team_ && event_by_team(e) != team_) continue;
      return true;
    }
    return false;
  }
  std::string explain(const TickView& view) const override {
    std::string seen;
    for (const GameEvent& e : view.tick.game_events) {
      seen += (seen.empty() ? "" : ", ") + GameEvent_Type_Name(e.type());
    }
    return "no " + GameEvent_Type_Name(type_) +
           (team_ ? " against " + std::string(to_string(*team_)) : std::string()) +
           " at this tick" + (seen.empty() ? std::string() : " (events: " + seen + ")");
  }

 private:
  GameEvent::Type type_;
  std::optional<TeamColor> team_;
};

// ---- annotations -------------------------------------------------------------------------------

class StrategyPredicate : public Predicate {
 public:
  explicit StrategyPredicate(const sp::Strategy& p) : team_(*color_of(p.team())), name_(p.name()) {}
  bool evaluate(const TickView& view) override {
    return view.tick.command(team_).annotations.strategy == name_;
  }
  std::string explain(const TickView& view) const override {
    return std::string(to_string(team_)) + " strategy is '" +
           view.tick.command(team_).annotations.strategy + "'";
  }

 private:
  TeamColor team_;
  std::string name_;
};

/// A robot's tactic or play in its team's annotations.
class RoleAnnotationPredicate : public Predicate {
 public:
  RoleAnnotationPredicate(const sp::RobotRef& robot, std::string name, bool play)
      : robot_{*color_of(robot.team()), robot.id()}, name_(std::move(name)), play_(play) {}
  bool evaluate(const TickView& view) override { return current(view) == name_; }
  std::string explain(const TickView& view) const override {
    return robot_text(robot_) + (play_ ? " play is '" : " tactic is '") + current(view) + "'";
  }

 private:
  std::string current(const TickView& view) const {
    for (const RobotAnnotation& a : view.tick.command(robot_.team).annotations.robots) {
      if (a.id == robot_.id) return play_ ? a.play : a.tactic;
    }
    return {};
  }
  RobotId robot_;
  std::string name_;
  bool play_;
};

// ---- logic -------------------------------------------------------------------------------------

class AllPredicate : public Predicate {
 public:
  explicit AllPredicate(std::vector<std::unique_ptr<Predicate>> of) : of_(std::move(of)) {}
  bool evaluate(const TickView& view) override {
    bool all = true;
    for (std::size_t i = 0; i < of_.size(); ++i) {
      values_[i] = of_[i]->evaluate(view);  // every child, every tick: they keep state
      all = all && values_[i];
    }
    return all;
  }
  std::string explain(const TickView& view) const override {
    for (std::size_t i = 0; i < of_.size(); ++i) {
      if (!values_[i]) return "not all: " + of_[i]->explain(view);
    }
    return "all hold";
  }

 private:
  std::vector<std::unique_ptr<Predicate>> of_;
  std::vector<char> values_ = std::vector<char>(of_.size(), 0);
};

class AnyPredicate : public Predicate {
 public:
  explicit AnyPredicate(std::vector<std::unique_ptr<Predicate>> of) : of_(std::move(of)) {}
  bool evaluate(const TickView& view) override {
    bool any = false;
    for (std::size_t i = 0; i < of_.size(); ++i) {
      values_[i] = of_[i]->evaluate(view);
      any = any || values_[i];
    }
    return any;
  }
  std::string explain(const TickView& view) const override {
    std::string text;
    for (std::size_t i = 0; i < of_.size(); ++i) {
      if (values_[i]) return "holds: " + of_[i]->explain(view);
      text += (text.empty() ? "none: " : "; ") + of_[i]->explain(view);
    }
    return text;
  }

 private:
  std::vector<std::unique_ptr<Predicate>> of_;
  std::vector<char> values_ = std::vector<char>(of_.size(), 0);
};

class NotPredicate : public Predicate {
 public:
  explicit NotPredicate(std::unique_ptr<Predicate> inner) : inner_(std::move(inner)) {}
  bool evaluate(const TickView& view) override { return !inner_->evaluate(view); }
  std::string explain(const TickView& view) const override { return inner_->explain(view); }

 private:
  std::unique_ptr<Predicate> inner_;
};

class EverPredicate : public Predicate {
 public:
  explicit EverPredicate(std::unique_ptr<Predicate> inner) : inner_(std::move(inner)) {}
  bool evaluate(const TickView& view) override {
    if (inner_->evaluate(view) && !since_) since_ = view.tick.time;
    return since_.has_value();
  }
  std::string explain(const TickView& view) const override {
    if (since_) return format("true since %.3f s", *since_);
    return "never so far: " + inner_->explain(view);
  }

 private:
  std::unique_ptr<Predicate> inner_;
  std::optional<double> since_;
};

}  // namespace

std::unique_ptr<Predicate> compile_predicate(const sp::Predicate& p) {
  using P = sp::Predicate;
  const auto list = [](const auto& of) {
    std::vector<std::unique_ptr<Predicate>> out;
    for (const sp::Predicate& q : of) out.push_back(compile_predicate(q));
    return out;
  };
  switch (p.kind_case()) {
    case P::kPassCompleted:
      return std::make_unique<PassCompletedPredicate>(p.pass_completed());
    case P::kPassIntercepted:
      return std::make_unique<PassInterceptedPredicate>(p.pass_intercepted());
    case P::kBallIntercepted:
      return std::make_unique<BallInterceptedPredicate>(p.ball_intercepted());
    case P::kShot:
      return std::make_unique<ShotPredicate>(p.shot());
    case P::kGoal:
      return std::make_unique<GoalPredicate>(p.goal());
    case P::kTouch:
      return std::make_unique<TouchPredicate>(p.touch());
    case P::kKick:
      return std::make_unique<KickPredicate>(p.kick());
    case P::kBallIn:
      return std::make_unique<BallInPredicate>(p.ball_in().region());
    case P::kRobotNear:
      return std::make_unique<RobotNearPredicate>(p.robot_near());
    case P::kHasBall:
      return std::make_unique<HasBallPredicate>(p.has_ball());
    case P::kLastTouch:
      return std::make_unique<LastTouchPredicate>(p.last_touch());
    case P::kBallSpeed:
      return std::make_unique<BallSpeedPredicate>(p.ball_speed());
    case P::kBallHeight:
      return std::make_unique<BallHeightPredicate>(p.ball_height());
    case P::kBallLanded:
      return std::make_unique<BallLandedPredicate>(p.ball_landed());
    case P::kBallFollowsModel:
      return std::make_unique<BallFollowsModelPredicate>(p.ball_follows_model());
    case P::kPossession:
      return std::make_unique<PossessionPredicate>(p.possession());
    case P::kStopRules:
      return std::make_unique<StopRulesPredicate>(p.stop_rules());
    case P::kHaltRules:
      return std::make_unique<HaltRulesPredicate>(p.halt_rules());
    case P::kNoCollisionAbove:
      return std::make_unique<NoCollisionPredicate>(p.no_collision_above());
    case P::kRefereeCommand:
      return std::make_unique<RefereeCommandPredicate>(p.referee_command().command());
    case P::kGameEvent:
      return std::make_unique<GameEventPredicate>(p.game_event());
    case P::kStrategy:
      return std::make_unique<StrategyPredicate>(p.strategy());
    case P::kTactic:
      return std::make_unique<RoleAnnotationPredicate>(p.tactic().robot(), p.tactic().name(),
                                                       false);
    case P::kPlay:
      return std::make_unique<RoleAnnotationPredicate>(p.play().robot(), p.play().name(), true);
    case P::kAll:
      return std::make_unique<AllPredicate>(list(p.all().of()));
    case P::kAny:
      return std::make_unique<AnyPredicate>(list(p.any().of()));
    case P::kNot:
      return std::make_unique<NotPredicate>(compile_predicate(p.not_()));
    case P::kEver:
      return std::make_unique<EverPredicate>(compile_predicate(p.ever()));
    case P::KIND_NOT_SET:
      break;
  }
  throw std::invalid_argument("scenario predicate without a kind (the file was not checked)");
}

}  // namespace susano::scenarios
