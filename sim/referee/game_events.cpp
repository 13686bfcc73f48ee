// GameEvent construction and reflection-based accessors.
#include "sim/referee/game_events.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include "sim/referee/game_state.h"

namespace susano::sim {

namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

void set(Vector2* out, const Vec2& v) {
  out->set_x(static_cast<float>(v.x()));
  out->set_y(static_cast<float>(v.y()));
}

float f(double v) {
  return static_cast<float>(v);
}

GameEvent typed(GameEvent::Type type) {
  GameEvent e;
  e.set_type(type);
  return e;
}

/// The message held by the event's oneof, or nullptr when none is set.
const Message* details(const GameEvent& event) {
  const auto* oneof = GameEvent::descriptor()->FindOneofByName("event");
  if (oneof == nullptr) return nullptr;
  const auto* reflection = event.GetReflection();
  const FieldDescriptor* field = reflection->GetOneofFieldDescriptor(event, oneof);
  if (field == nullptr || field->type() != FieldDescriptor::TYPE_MESSAGE) return nullptr;
  return &reflection->GetMessage(event, field);
}

}  // namespace

std::optional<TeamColor> event_team(const GameEvent& event) {
  const Message* m = details(event);
  if (m == nullptr) return std::nullopt;
  const FieldDescriptor* field = m->GetDescriptor()->FindFieldByName("by_team");
  if (field == nullptr || field->type() != FieldDescriptor::TYPE_ENUM ||
      !m->GetReflection()->HasField(*m, field)) {
    return std::nullopt;
  }
  return team_from_proto(static_cast<::Team>(m->GetReflection()->GetEnumValue(*m, field)));
}

std::optional<Vec2> event_vector(const GameEvent& event, std::string_view name) {
  const Message* m = details(event);
  if (m == nullptr) return std::nullopt;
  const FieldDescriptor* field = m->GetDescriptor()->FindFieldByName(std::string(name));
  if (field == nullptr || field->type() != FieldDescriptor::TYPE_MESSAGE ||
      field->message_type() != Vector2::descriptor() || !m->GetReflection()->HasField(*m, field)) {
    return std::nullopt;
  }
  const auto& v = static_cast<const Vector2&>(m->GetReflection()->GetMessage(*m, field));
  return Vec2(v.x(), v.y());
}

namespace game_events {

GameEvent ball_left_field(GameEvent::Type type, std::optional<RobotId> by, const Vec2& location) {
  GameEvent e = typed(type);
  auto* d = type == GameEvent::BALL_LEFT_FIELD_GOAL_LINE ? e.mutable_ball_left_field_goal_line()
                                                         : e.mutable_ball_left_field_touch_line();
  d->set_by_team(by ? to_proto(by->team) : ::Team::UNKNOWN);
  if (by) d->set_by_bot(by->id);
  set(d->mutable_location(), location);
  return e;
}

GameEvent aimless_kick(TeamColor by_team, std::uint32_t by_bot, const Vec2& location,
                       const Vec2& kick_location) {
  GameEvent e = typed(GameEvent::AIMLESS_KICK);
  auto* d = e.mutable_aimless_kick();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  set(d->mutable_kick_location(), kick_location);
  return e;
}

GameEvent goal(GameEvent::Type type, const GoalInfo& info) {
  GameEvent e = typed(type);
  GameEvent_Goal* d = type == GameEvent::INVALID_GOAL    ? e.mutable_invalid_goal()
                      : type == GameEvent::POSSIBLE_GOAL ? e.mutable_possible_goal()
                                                         : e.mutable_goal();
  d->set_by_team(to_proto(info.by_team));
  if (info.kicking_team) d->set_kicking_team(to_proto(*info.kicking_team));
  if (info.kicking_bot) d->set_kicking_bot(*info.kicking_bot);
  set(d->mutable_location(), info.location);
  if (info.kick_location) set(d->mutable_kick_location(), *info.kick_location);
  d->set_max_ball_height(f(info.max_ball_height));
  d->set_num_robots_by_team(info.num_robots_by_team);
  if (info.last_touch_by_team) d->set_last_touch_by_team(*info.last_touch_by_team);
  if (!info.message.empty()) d->set_message(info.message);
  return e;
}

GameEvent bot_too_fast_in_stop(TeamColor by_team, std::uint32_t by_bot, const Vec2& location,
                               double speed) {
  GameEvent e = typed(GameEvent::BOT_TOO_FAST_IN_STOP);
  auto* d = e.mutable_bot_too_fast_in_stop();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  d->set_speed(f(speed));
  return e;
}

GameEvent defender_too_close_to_kick_point(TeamColor by_team, std::uint32_t by_bot,
                                           const Vec2& location, double distance) {
  GameEvent e = typed(GameEvent::DEFENDER_TOO_CLOSE_TO_KICK_POINT);
  auto* d = e.mutable_defender_too_close_to_kick_point();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  d->set_distance(f(distance));
  return e;
}

GameEvent attacker_touched_ball_in_defense_area(TeamColor by_team, std::uint32_t by_bot,
                                                const Vec2& location, double distance) {
  GameEvent e = typed(GameEvent::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA);
  auto* d = e.mutable_attacker_touched_ball_in_defense_area();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  d->set_distance(f(distance));
  return e;
}

GameEvent defender_in_defense_area(TeamColor by_team, std::uint32_t by_bot, const Vec2& location,
                                   double distance) {
  GameEvent e = typed(GameEvent::DEFENDER_IN_DEFENSE_AREA);
  auto* d = e.mutable_defender_in_defense_area();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  d->set_distance(f(distance));
  return e;
}

GameEvent attacker_too_close_to_defense_area(TeamColor by_team, std::uint32_t by_bot,
                                             const Vec2& location, double distance,
                                             const Vec2& ball_location) {
  GameEvent e = typed(GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA);
  auto* d = e.mutable_attacker_too_close_to_defense_area();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  d->set_distance(f(distance));
  set(d->mutable_ball_location(), ball_location);
  return e;
}

GameEvent bot_crash_unique(TeamColor by_team, std::uint32_t violator, std::uint32_t victim,
                           const Vec2& location, double crash_speed, double speed_diff) {
  GameEvent e = typed(GameEvent::BOT_CRASH_UNIQUE);
  auto* d = e.mutable_bot_crash_unique();
  d->set_by_team(to_proto(by_team));
  d->set_violator(violator);
  d->set_victim(victim);
  set(d->mutable_location(), location);
  d->set_crash_speed(f(crash_speed));
  d->set_speed_diff(f(speed_diff));
  return e;
}

GameEvent bot_crash_drawn(std::uint32_t bot_yellow, std::uint32_t bot_blue, const Vec2& location,
                          double crash_speed, double speed_diff) {
  GameEvent e = typed(GameEvent::BOT_CRASH_DRAWN);
  auto* d = e.mutable_bot_crash_drawn();
  d->set_bot_yellow(bot_yellow);
  d->set_bot_blue(bot_blue);
  set(d->mutable_location(), location);
  d->set_crash_speed(f(crash_speed));
  d->set_speed_diff(f(speed_diff));
  return e;
}

GameEvent bot_kicked_ball_too_fast(TeamColor by_team, std::uint32_t by_bot, const Vec2& location,
                                   double initial_ball_speed, bool chipped) {
  GameEvent e = typed(GameEvent::BOT_KICKED_BALL_TOO_FAST);
  auto* d = e.mutable_bot_kicked_ball_too_fast();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  d->set_initial_ball_speed(f(initial_ball_speed));
  d->set_chipped(chipped);
  return e;
}

GameEvent attacker_double_touched_ball(TeamColor by_team, std::uint32_t by_bot,
                                       const Vec2& location) {
  GameEvent e = typed(GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL);
  auto* d = e.mutable_attacker_double_touched_ball();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  return e;
}

GameEvent bot_dribbled_ball_too_far(TeamColor by_team, std::uint32_t by_bot, const Vec2& start,
                                    const Vec2& end) {
  GameEvent e = typed(GameEvent::BOT_DRIBBLED_BALL_TOO_FAR);
  auto* d = e.mutable_bot_dribbled_ball_too_far();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_start(), start);
  set(d->mutable_end(), end);
  return e;
}

GameEvent bot_interfered_placement(TeamColor by_team, std::uint32_t by_bot, const Vec2& location) {
  GameEvent e = typed(GameEvent::BOT_INTERFERED_PLACEMENT);
  auto* d = e.mutable_bot_interfered_placement();
  d->set_by_team(to_proto(by_team));
  d->set_by_bot(by_bot);
  set(d->mutable_location(), location);
  return e;
}

GameEvent placement_succeeded(TeamColor by_team, double time_taken, double precision,
                              double distance) {
  GameEvent e = typed(GameEvent::PLACEMENT_SUCCEEDED);
  auto* d = e.mutable_placement_succeeded();
  d->set_by_team(to_proto(by_team));
  d->set_time_taken(f(time_taken));
  d->set_precision(f(precision));
  d->set_distance(f(distance));
  return e;
}

GameEvent placement_failed(TeamColor by_team, double remaining_distance) {
  GameEvent e = typed(GameEvent::PLACEMENT_FAILED);
  auto* d = e.mutable_placement_failed();
  d->set_by_team(to_proto(by_team));
  d->set_remaining_distance(f(remaining_distance));
  return e;
}

GameEvent no_progress_in_game(const Vec2& location, double time) {
  GameEvent e = typed(GameEvent::NO_PROGRESS_IN_GAME);
  auto* d = e.mutable_no_progress_in_game();
  set(d->mutable_location(), location);
  d->set_time(f(time));
  return e;
}

GameEvent keeper_held_ball(TeamColor by_team, const Vec2& location, double duration) {
  GameEvent e = typed(GameEvent::KEEPER_HELD_BALL);
  auto* d = e.mutable_keeper_held_ball();
  d->set_by_team(to_proto(by_team));
  set(d->mutable_location(), location);
  d->set_duration(f(duration));
  return e;
}

GameEvent penalty_kick_failed(TeamColor by_team, std::optional<Vec2> location,
                              std::string_view reason) {
  GameEvent e = typed(GameEvent::PENALTY_KICK_FAILED);
  auto* d = e.mutable_penalty_kick_failed();
  d->set_by_team(to_proto(by_team));
  if (location) set(d->mutable_location(), *location);
  d->set_reason(std::string(reason));
  return e;
}

GameEvent multiple_fouls(TeamColor by_team, std::span<const GameEvent> caused) {
  GameEvent e = typed(GameEvent::MULTIPLE_FOULS);
  auto* d = e.mutable_multiple_fouls();
  d->set_by_team(to_proto(by_team));
  for (const GameEvent& c : caused) *d->add_caused_game_events() = c;
  return e;
}

GameEvent multiple_cards(TeamColor by_team) {
  GameEvent e = typed(GameEvent::MULTIPLE_CARDS);
  e.mutable_multiple_cards()->set_by_team(to_proto(by_team));
  return e;
}

}  // namespace game_events
}  // namespace susano::sim
