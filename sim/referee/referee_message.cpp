// The Referee message the engine publishes: stage, command, counters, timestamps, team infos,
// designated position and game events, in the message's units (microseconds, millimetres).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/referee/referee_engine.h"

namespace susano::sim {

namespace {

constexpr double kMicrosecondsPerSecond = 1e6;
constexpr double kMillimetresPerMetre = 1000.0;

std::int64_t microseconds(double seconds) {
  return static_cast<std::int64_t>(std::llround(seconds * kMicrosecondsPerSecond));
}

std::uint32_t unsigned_microseconds(double seconds) {
  return seconds > 0.0 ? static_cast<std::uint32_t>(microseconds(seconds)) : 0u;
}

}  // namespace

std::uint64_t RefereeEngine::timestamp_us(double t) const {
  return config_.epoch_us + static_cast<std::uint64_t>(std::max<std::int64_t>(microseconds(t), 0));
}

void RefereeEngine::fill_team(Referee_TeamInfo* info, const TeamState& t) const {
  info->set_name(t.name);
  info->set_score(t.score);
  info->set_red_cards(t.red_cards);
  info->clear_yellow_card_times();
  for (const double left : t.yellow_cards) {
    if (left > 0.0) info->add_yellow_card_times(unsigned_microseconds(left));
  }
  info->set_yellow_cards(static_cast<std::uint32_t>(t.yellow_cards.size()));
  info->set_timeouts(t.timeouts_left);
  info->set_timeout_time(unsigned_microseconds(t.timeout_time_left));
  info->set_goalkeeper(t.goalkeeper);
  info->set_foul_counter(static_cast<std::uint32_t>(t.fouls.size()));
  info->set_ball_placement_failures(t.placement_failures);
  info->set_can_place_ball(t.can_place_ball);
  info->set_max_allowed_bots(static_cast<std::uint32_t>(std::max(t.max_allowed_bots, 0)));
  info->set_bot_substitution_intent(false);
  info->set_ball_placement_failures_reached(t.placement_failures_reached);
  info->set_bot_substitution_allowed(false);
}

void RefereeEngine::build_message() {
  Referee& m = message_;
  m.set_source_identifier(config_.source_identifier);
  m.set_match_type(config_.match_type);
  m.set_packet_timestamp(timestamp_us(time_));
  m.set_stage(stage_);
  m.set_stage_time_left(microseconds(stage_time_left_));
  m.set_command(to_proto(command_));
  m.set_command_counter(command_counter_);
  m.set_command_timestamp(command_timestamp_);
  fill_team(m.mutable_yellow(), team_state(TeamColor::kYellow));
  fill_team(m.mutable_blue(), team_state(TeamColor::kBlue));
  if (placement_pos_) {
    m.mutable_designated_position()->set_x(
        static_cast<float>(placement_pos_->x() * kMillimetresPerMetre));
    m.mutable_designated_position()->set_y(
        static_cast<float>(placement_pos_->y() * kMillimetresPerMetre));
  } else {
    m.clear_designated_position();
  }
  m.set_blue_team_on_positive_half(blue_on_positive_half_);
  if (next_command_) {
    m.set_next_command(to_proto(*next_command_));
  } else {
    m.clear_next_command();
  }
  if (game_events_changed_) {
    m.clear_game_events();
    for (const GameEvent& e : game_events_) *m.add_game_events() = e;
    game_events_changed_ = false;
  }
  m.set_current_action_time_remaining(microseconds(action_time_left_));
}

}  // namespace susano::sim
