// GameEvent protos as the automatic referee and the game controller create them (type and oneof
// member set together), and generic accessors for the team and locations of any event.
// Locations and distances in metres, speeds in m/s, times in seconds (ssl_gc_game_event.proto).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "common/geometry.h"
#include "common/ids.h"
#include "ssl_gc_game_event.pb.h"

namespace susano::sim {

/// The team an event is against (its by_team); nullopt when it has none or it is UNKNOWN.
std::optional<TeamColor> event_team(const GameEvent& event);
/// A Vector2 field of the event's details ("location", "ball_location", "kick_location",
/// "start", "end") [m], nullopt when the event has no such field or it is unset.
std::optional<Vec2> event_vector(const GameEvent& event, std::string_view field);

namespace game_events {

/// BALL_LEFT_FIELD_TOUCH_LINE or BALL_LEFT_FIELD_GOAL_LINE, by the robot that touched last
/// (by_team UNKNOWN when no robot touched the ball).
GameEvent ball_left_field(GameEvent::Type type, std::optional<RobotId> by, const Vec2& location);
/// AIMLESS_KICK (division B): kicked from the own half over the opponent goal line.
GameEvent aimless_kick(TeamColor by_team, std::uint32_t by_bot, const Vec2& location,
                       const Vec2& kick_location);

/// What the referee knows about a ball in a goal.
struct GoalInfo {
  TeamColor by_team = TeamColor::kBlue;   // the team that scored (attacks this goal)
  std::optional<TeamColor> kicking_team;  // the team that touched the ball last
  std::optional<std::uint32_t> kicking_bot;
  Vec2 location = Vec2::Zero();                     // [m] where the ball entered
  std::optional<Vec2> kick_location;                // [m] where it was touched last
  double max_ball_height = 0.0;                     // [m] since the last touch
  std::uint32_t num_robots_by_team = 0;             // robots of the scoring team on the field
  std::optional<std::uint64_t> last_touch_by_team;  // [us] scoring team's last touch
  std::string message;
};
/// GOAL or INVALID_GOAL (or POSSIBLE_GOAL).
GameEvent goal(GameEvent::Type type, const GoalInfo& info);

GameEvent bot_too_fast_in_stop(TeamColor by_team, std::uint32_t by_bot, const Vec2& location,
                               double speed);
GameEvent defender_too_close_to_kick_point(TeamColor by_team, std::uint32_t by_bot,
                                           const Vec2& location, double distance);
GameEvent attacker_touched_ball_in_defense_area(TeamColor by_team, std::uint32_t by_bot,
                                                const Vec2& location, double distance);
GameEvent defender_in_defense_area(TeamColor by_team, std::uint32_t by_bot, const Vec2& location,
                                   double distance);
GameEvent attacker_too_close_to_defense_area(TeamColor by_team, std::uint32_t by_bot,
                                             const Vec2& location, double distance,
                                             const Vec2& ball_location);
GameEvent bot_crash_unique(TeamColor by_team, std::uint32_t violator, std::uint32_t victim,
                           const Vec2& location, double crash_speed, double speed_diff);
GameEvent bot_crash_drawn(std::uint32_t bot_yellow, std::uint32_t bot_blue, const Vec2& location,
                          double crash_speed, double speed_diff);
GameEvent bot_kicked_ball_too_fast(TeamColor by_team, std::uint32_t by_bot, const Vec2& location,
                                   double initial_ball_speed, bool chipped);
GameEvent attacker_double_touched_ball(TeamColor by_team, std::uint32_t by_bot,
                                       const Vec2& location);
GameEvent bot_dribbled_ball_too_far(TeamColor by_team, std::uint32_t by_bot, const Vec2& start,
                                    const Vec2& end);
GameEvent bot_interfered_placement(TeamColor by_team, std::uint32_t by_bot, const Vec2& location);
GameEvent placement_succeeded(TeamColor by_team, double time_taken, double precision,
                              double distance);
GameEvent placement_failed(TeamColor by_team, double remaining_distance);
GameEvent no_progress_in_game(const Vec2& location, double time);
GameEvent keeper_held_ball(TeamColor by_team, const Vec2& location, double duration);
GameEvent penalty_kick_failed(TeamColor by_team, std::optional<Vec2> location,
                              std::string_view reason);
/// MULTIPLE_FOULS with the fouls that caused it.
GameEvent multiple_fouls(TeamColor by_team, std::span<const GameEvent> caused);
GameEvent multiple_cards(TeamColor by_team);

}  // namespace game_events
}  // namespace susano::sim
