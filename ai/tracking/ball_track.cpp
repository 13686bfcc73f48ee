// A ball track: ground filter, chip test on young tracks that began at a kick, the fitted
// flight with its hops, and the hand-over back to the ground filter when the ball rolls.
#include "ai/tracking/ball_track.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

void BallTrack::start(const BallContext& context, double t, const TrackingCamera* camera,
                      const Eigen::Vector2d& seen, const std::optional<KickOrigin>& origin) {
  born_ = t;
  last_update_ = t;
  distinct_updates_ = 1;
  from_kick_ = origin.has_value();
  flight_.reset();
  ground_.reset(context.ball, t, seen, Eigen::Vector2d::Zero(), context.ball.initial_velocity_std,
                from_kick_);
  testing_for_chip_ = from_kick_;
  hypotheses_ = 0;
  if (!testing_for_chip_) return;
  const ChipParams& params = context.chip;
  const double gravity = context.model.params().gravity;
  const double noise = context.ball.position_noise;
  // Kicked at one of kKickTimes instants between the old track's last detection and now: the
  // start is uncertain by half the spacing of those instants at the fastest speed.
  const double window = std::max(t - origin->time, 0.0);
  const double spacing = window / kKickTimes;
  FlightPriorStd std;
  std.position = params.kick_position_std + 0.5 * spacing * context.ball.max_speed;
  std.velocity = context.ball.max_speed;
  std.height = params.kick_height_std + 0.5 * spacing * context.ball.max_speed;
  std.vz = context.ball.max_speed;
  for (int i = 0; i < kKickTimes; ++i) {
    BallFlight prior;
    prior.t0 = origin->time + (i + 0.5) * spacing;
    prior.position0 = origin->position + origin->velocity * (prior.t0 - origin->time);
    prior.gravity = gravity;
    chip_fits_[i].reset(prior, std, noise);
    ground_fits_[i].reset(prior.t0, prior.position0, std.position, noise);
  }
  hypotheses_ = kKickTimes;
  add_to_fits(context, t, camera, seen);
}

void BallTrack::take_over(const BallContext& context, const BallTrack& old, double t) {
  if (flight_ || old.flight_) return;
  const Eigen::Vector2d change =
      estimate_at(context, t).velocity - old.estimate_at(context, t).velocity;
  if (change.norm() >= context.ball.kick_speed_change) return;
  ground_.take_phase(old.ground_);
  testing_for_chip_ = false;
  from_kick_ = false;
}

void BallTrack::add_to_fits(const BallContext& context, double t, const TrackingCamera* camera,
                            const Eigen::Vector2d& seen) {
  for (int i = 0; i < hypotheses_; ++i) {
    ground_fits_[i].add(t, seen);
    if (camera != nullptr) chip_fits_[i].add(*camera, context.ball_radius, t, seen);
  }
}

Eigen::Vector2d BallTrack::expected_detection(const BallContext& context,
                                              const TrackingCamera* camera, double t) const {
  const BallTrackEstimate e = estimate_at(context, t);
  if (!e.flying || camera == nullptr) return e.position;
  return camera->project(e.position, e.z, context.ball_radius);
}

double BallTrack::gate(const BallContext& context, double t) const {
  if (flight_) return context.chip.gate;
  const double sigma =
      std::sqrt(ground_.detection_variance_at(context.ball, t, acceleration_noise(context)));
  return std::clamp(context.ball.gate_sigmas * sigma, context.ball.gate_min, context.ball.gate_max);
}

double BallTrack::acceleration_noise(const BallContext& context) const {
  return testing_for_chip_ ? context.chip.acceleration_noise : context.ball.acceleration_noise;
}

void BallTrack::follow_hops(const BallContext& context, double t) {
  while (flight_ && t > flight_->touchdown_time() + context.chip.touchdown_margin) {
    const BallFlight& hop = *flight_;
    const std::optional<BallFlight> next =
        hop.next_hop(context.model.params().chip, context.model.params().min_hop_height);
    if (!next) {
      // The ball rolls from the touchdown (the chip model's rolling phase).
      ground_.reset(context.ball, hop.touchdown_time(), hop.touchdown_point(),
                    hop.rolling_velocity(context.model.params().chip),
                    context.chip.hop_velocity_std, false);
      flight_.reset();
      return;
    }
    flight_ = next;
    // The next hop as the model predicts it, corrected by its own detections.
    FlightPriorStd std;
    std.position = context.chip.hop_position_std;
    std.velocity = context.chip.hop_velocity_std;
    std.height = context.chip.kick_height_std;
    std.vz = context.chip.hop_velocity_std;
    chosen_fit_ = 0;
    hypotheses_ = 1;
    chip_fits_[0].reset(*next, std, context.ball.position_noise);
  }
}

void BallTrack::update(const BallContext& context, double t, const TrackingCamera* camera,
                       const Eigen::Vector2d& seen) {
  if (t > last_update_) {
    ++distinct_updates_;
    last_update_ = t;
  }
  follow_hops(context, t);
  if (flight_) {
    if (camera == nullptr ||
        std::abs(t - flight_->touchdown_time()) <= context.chip.touchdown_margin) {
      return;
    }
    ChipFitter& fit = chip_fits_[chosen_fit_];
    fit.add(*camera, context.ball_radius, t, seen);
    const std::optional<ChipFitResult> result = fit.solve();
    if (result && result->rms <= context.chip.max_residual &&
        result->count >= (flight_->touchdowns == 0 ? 1 : context.chip.min_detections)) {
      const int touchdowns = flight_->touchdowns;
      flight_ = result->flight;
      flight_->touchdowns = touchdowns;
    }
    return;
  }
  ground_.update(context.ball, context.model, t, seen, acceleration_noise(context));
  if (!testing_for_chip_) return;
  add_to_fits(context, t, camera, seen);
  test_for_chip(context);
  if (t - born_ > context.chip.detection_window) testing_for_chip_ = false;
}

void BallTrack::test_for_chip(const BallContext& context) {
  const ChipParams& params = context.chip;
  // The kick time that explains the detections best, as a chip and as a ground ball.
  std::optional<ChipFitResult> chip;
  int chosen = 0;
  double ground_rss = std::numeric_limits<double>::infinity();
  const double max_deceleration =
      context.model.params().straight.acc_slide + params.ground_acceleration_tolerance;
  for (int i = 0; i < hypotheses_; ++i) {
    const ChipFitter& fit = chip_fits_[i];
    if (fit.count() < params.min_detections ||
        fit.last_time() - fit.first_time() < params.min_duration) {
      continue;
    }
    std::optional<ChipFitResult> result = fit.solve();
    if (result && (!chip || result->rms < chip->rms)) {
      chip = result;
      chosen = i;
    }
    if (const std::optional<KickedGroundFitResult> ground =
            ground_fits_[i].solve(max_deceleration)) {
      ground_rss = std::min(ground_rss, ground->rss);
    }
  }
  if (!chip) return;
  const BallFlight& f = chip->flight;
  // With the start pinned both models have three free unknowns: the one that explains the
  // detections better by a margin the noise does not reach wins.
  const double chip_rss = chip->rms * chip->rms * 2.0 * chip->count;
  const double noise = context.ball.position_noise;
  const double margin = params.evidence * noise * noise;
  if (chip_rss - ground_rss >= margin ||
      f.vz + params.vz_significance * chip->vz_std < params.min_vz) {
    testing_for_chip_ = false;  // clearly on the ground
    return;
  }
  if (f.vz < params.min_vz || f.vz < params.vz_significance * chip->vz_std ||
      chip->rms > params.max_residual || f.touchdown_time() <= last_update_) {
    return;
  }
  // No kicker chips faster than the ball can go: a fit that needs it is the image of something
  // else (a ball jostled among robots and half hidden fitted as a 10 m/s chip out of the field,
  // and the keeper followed its projection away from the real ball).
  if (f.velocity.squaredNorm() + f.vz * f.vz > context.ball.max_speed * context.ball.max_speed) {
    return;
  }
  if (ground_rss - chip_rss < margin) return;
  flight_ = f;
  chosen_fit_ = chosen;
  testing_for_chip_ = false;
}

BallTrackEstimate BallTrack::estimate_at(const BallContext& context, double t) const {
  BallTrackEstimate e;
  if (flight_) {
    // Walk the hops forward to t without changing the track.
    BallFlight hop = *flight_;
    const ChipFixedLossParams& chip = context.model.params().chip;
    while (t > hop.touchdown_time()) {
      const std::optional<BallFlight> next =
          hop.next_hop(chip, context.model.params().min_hop_height);
      if (!next) {
        BallFilter rolling;
        rolling.reset(context.ball, hop.touchdown_time(), hop.touchdown_point(),
                      hop.rolling_velocity(chip), 0.0, false);
        const BallGroundEstimate g = rolling.estimate_at(context.model, t);
        e.position = g.position;
        e.velocity = g.velocity;
        return e;
      }
      hop = *next;
    }
    e.flying = true;
    e.position = hop.position_at(t);
    e.velocity = hop.velocity;
    e.z = std::max(hop.height_at(t), 0.0);
    e.vz = hop.vz_at(t);
    e.landing_time = hop.touchdown_time();
    e.landing_point = hop.touchdown_point();
    return e;
  }
  const BallGroundEstimate g = ground_.estimate_at(context.model, t);
  e.position = g.position;
  e.velocity = g.velocity;
  e.sliding = g.sliding;
  return e;
}

}  // namespace susano::ai
