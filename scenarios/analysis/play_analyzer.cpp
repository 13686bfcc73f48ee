#include "scenarios/analysis/play_analyzer.h"

#include <cmath>
#include <limits>

namespace susano::scenarios {

namespace {

// A ball slower than this [m/s] gives no direction to a kick: the kick point to the ball does.
constexpr double kMinDirectionSpeed = 0.05;
constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

}  // namespace

std::string_view to_string(KickOutcome outcome) {
  switch (outcome) {
    case KickOutcome::kReceived:
      return "received";
    case KickOutcome::kIntercepted:
      return "intercepted";
    case KickOutcome::kGoal:
      return "goal";
    case KickOutcome::kOut:
      return "out";
    case KickOutcome::kStopped:
      return "stopped";
    case KickOutcome::kRetouched:
      return "retouched";
  }
  return "?";
}

std::string_view to_string(PlayEventType type) {
  switch (type) {
    case PlayEventType::kTouch:
      return "touch";
    case PlayEventType::kKick:
      return "kick";
    case PlayEventType::kPass:
      return "pass";
    case PlayEventType::kInterception:
      return "interception";
    case PlayEventType::kKickEnded:
      return "kick_ended";
    case PlayEventType::kGoal:
      return "goal";
  }
  return "?";
}

PlayAnalyzer::PlayAnalyzer(const FieldGeometry& field, PlayAnalysisParams params)
    : field_(field), params_(params), model_(params.ball_model) {
  events_.reserve(16);
}

TeamColor PlayAnalyzer::attacker_of(int side, bool blue_on_positive_half) const {
  // The goal on the positive side belongs to the team on the positive half; the other attacks it.
  const TeamColor defender =
      (side > 0) == blue_on_positive_half ? TeamColor::kBlue : TeamColor::kYellow;
  return opponent(defender);
}

void PlayAnalyzer::classify(Kick& kick, const PlayInput& input) const {
  kick.shot = false;
  kick.on_target = false;
  if (kick.direction.isZero()) return;
  // The goal this kicker attacks: the one its opponent defends.
  const bool kicker_positive =
      (kick.kicker.team == TeamColor::kBlue) == input.blue_on_positive_half;
  const int side = kicker_positive ? -1 : 1;
  const double goal_x = side * field_.half_length();
  if (kick.direction.x() * side <= 0.0) return;
  const double t = (goal_x - kick.position.x()) / kick.direction.x();
  if (t < 0.0) return;
  const double y = kick.position.y() + t * kick.direction.y();
  const double half_mouth = field_.goal_width / 2.0;
  if (std::abs(y) > half_mouth + params_.shot_margin) return;
  // Does the ball get there?
  const double angle = kick.angle * kRadiansPerDegree;
  const double reach =
      kick.chip() ? model_.chip_state_at(kick.speed, angle, std::numeric_limits<double>::infinity())
                        .distance
                  : model_.stop_distance(kick.speed);
  if (reach < t) return;
  kick.shot = true;
  kick.on_target = std::abs(y) < half_mouth;
}

void PlayAnalyzer::end_kick(KickOutcome outcome, const PlayInput& input,
                            std::optional<RobotId> toucher) {
  if (!open_) return;
  PlayEvent e;
  e.time = input.time;
  e.kick = open_;
  e.outcome = outcome;
  e.ball_position = input.ball_position;
  e.robot = toucher.value_or(open_->kicker);
  e.team = e.robot.team;
  switch (outcome) {
    case KickOutcome::kReceived:
      e.type = PlayEventType::kPass;
      if (!open_->shot) ++statistics_.team(open_->kicker.team).passes_completed;
      break;
    case KickOutcome::kIntercepted:
      e.type = PlayEventType::kInterception;
      ++statistics_.team(e.team).interceptions;
      break;
    default:
      e.type = PlayEventType::kKickEnded;
      break;
  }
  open_.reset();
  emit(std::move(e));
}

void PlayAnalyzer::on_contact(const BallContact& contact, const PlayInput& input) {
  TeamPlayStatistics& stats = statistics_.team(contact.robot.team);
  if (contact.kind == BallContact::Kind::kTouch) {
    ++stats.touches;
    last_touch_ = contact.robot;
    if (open_) {
      if (contact.robot == open_->kicker) {
        if (contact.time - open_->time > params_.self_touch_grace) {
          end_kick(KickOutcome::kRetouched, input, contact.robot);
        }
      } else {
        end_kick(contact.robot.team == open_->kicker.team ? KickOutcome::kReceived
                                                          : KickOutcome::kIntercepted,
                 input, contact.robot);
      }
    }
    PlayEvent e;
    e.type = PlayEventType::kTouch;
    e.time = contact.time;
    e.robot = contact.robot;
    e.team = contact.robot.team;
    e.ball_position = contact.position;
    emit(std::move(e));
    return;
  }

  // A kick: a new kick ends the open one (the ball was kicked again before any touch counted).
  if (open_) {
    end_kick(contact.robot == open_->kicker             ? KickOutcome::kRetouched
             : contact.robot.team == open_->kicker.team ? KickOutcome::kReceived
                                                        : KickOutcome::kIntercepted,
             input, contact.robot);
  }
  last_touch_ = contact.robot;
  Kick kick;
  kick.kicker = contact.robot;
  kick.time = contact.time;
  kick.position = contact.position;
  kick.speed = contact.speed;
  kick.angle = contact.angle;
  if (input.ball_velocity.norm() > kMinDirectionSpeed) {
    kick.direction = input.ball_velocity.normalized();
  } else if ((input.ball_position - contact.position).norm() > 0.0) {
    kick.direction = (input.ball_position - contact.position).normalized();
  }
  classify(kick, input);
  ++stats.kicks;
  if (kick.shot) {
    ++stats.shots;
    stats.shots_on_target += kick.on_target;
  } else {
    ++stats.passes_attempted;
  }
  open_ = kick;
  last_kick_ = kick;
  PlayEvent e;
  e.type = PlayEventType::kKick;
  e.time = contact.time;
  e.robot = contact.robot;
  e.team = contact.robot.team;
  e.kick = kick;
  e.ball_position = contact.position;
  emit(std::move(e));
}

std::span<const PlayEvent> PlayAnalyzer::update(const PlayInput& input) {
  events_.clear();
  const double dt = last_time_ ? std::max(0.0, input.time - *last_time_) : 0.0;
  last_time_ = input.time;

  if (input.ball_in_play) {
    for (const BallContact& contact : input.contacts) on_contact(contact, input);
    statistics_.ball_in_play_time += dt;
    if (last_touch_) statistics_.team(last_touch_->team).possession_time += dt;
  }

  // The ball in a goal: the whole ball beyond the goal line between the posts, under the bar.
  const Eigen::Vector2d& p = input.ball_position;
  const double beyond_line =
      field_.half_length() + field_.line_thickness / 2.0 + field_.ball_radius;
  const bool in_goal_now =
      std::abs(p.x()) > beyond_line && std::abs(p.x()) < field_.half_length() + field_.goal_depth &&
      std::abs(p.y()) < field_.goal_width / 2.0 && input.ball_height < field_.goal_height;
  const int side = in_goal_now ? (p.x() > 0.0 ? 1 : -1) : 0;
  const bool entered = side != 0 && in_goal_ == 0;
  in_goal_ = side;
  std::optional<Kick> scoring_kick;
  if (entered && open_) {
    scoring_kick = open_;
    end_kick(KickOutcome::kGoal, input, std::nullopt);
  }
  std::optional<TeamColor> goal;
  if (params_.goals_from_referee) {
    goal = input.referee_goal;
  } else if (entered) {
    goal = attacker_of(side, input.blue_on_positive_half);
  }
  if (goal) {
    ++statistics_.team(*goal).goals;
    PlayEvent e;
    e.type = PlayEventType::kGoal;
    e.time = input.time;
    e.team = *goal;
    if (last_touch_) e.robot = *last_touch_;
    e.kick = scoring_kick ? scoring_kick : last_kick_;
    e.ball_position = p;
    emit(std::move(e));
  }

  if (!in_goal_now && !field_.in_field(p, field_.ball_radius) && open_) {
    end_kick(KickOutcome::kOut, input, std::nullopt);
  }
  if (!input.ball_in_play) {
    end_kick(KickOutcome::kStopped, input, std::nullopt);
    last_touch_.reset();
  }
  return events_;
}

}  // namespace susano::scenarios
