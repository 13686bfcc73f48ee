// What a game event means to the game controller: whether it is a foul that counts, gives a card,
// stops the game, spoils a penalty kick, or says that the ball left the field.
#pragma once

#include "ssl_gc_game_event.pb.h"

namespace susano::sim {

/// The event counts towards the team's fouls (every third one is a yellow card, rules 8.4).
bool increments_foul_counter(GameEvent::Type type);
/// The event gives the team a yellow card.
bool adds_yellow_card(GameEvent::Type type);
/// The event gives the team a red card.
bool adds_red_card(GameEvent::Type type);
/// The game is stopped (STOP) after the event.
bool stops_the_game(GameEvent::Type type);
/// The event is a rule violation that ends a penalty kick (rules 5.3.5).
bool is_rule_violation_during_penalty(GameEvent::Type type);
/// A foul that lets the game go on; it makes a goal scored soon after invalid.
bool is_non_stopping_foul(GameEvent::Type type);
/// The event says that the ball left the field (over a line or into a goal).
bool counts_as_ball_left_field(GameEvent::Type type);

}  // namespace susano::sim
