#include "scenarios/bench/bench_observer.h"

#include <algorithm>
#include <cmath>

#include "ai/team_frame.h"
#include "sim/referee/game_event_rules.h"
#include "sim/referee/game_events.h"

namespace susano::scenarios {

namespace {

void copy_play_statistics(const TeamPlayStatistics& s, TeamTally& t) {
  t.passes_attempted = s.passes_attempted;
  t.passes_completed = s.passes_completed;
  t.interceptions = s.interceptions;
  t.shots = s.shots;
  t.shots_on_target = s.shots_on_target;
  t.possession_touch = s.possession_time;
}

/// A foul for the statistics: an offence that counts towards the foul counter, or unsporting
/// behaviour the referee booked. Not the cards that follow from fouls (MULTIPLE_FOULS,
/// MULTIPLE_CARDS): the cards are counted apart.
bool is_foul(GameEvent::Type type) {
  return sim::increments_foul_counter(type) || type == GameEvent::UNSPORTING_BEHAVIOR_MINOR ||
         type == GameEvent::UNSPORTING_BEHAVIOR_MAJOR;
}

/// The cell of `position` [m] (AI frame) on a grid over the field with its boundary lines, or -1.
int heat_map_cell(const FieldGeometry& field, const Vec2& position) {
  const double u = (position.x() + field.half_length()) / field.field_length;
  const double v = (position.y() + field.half_width()) / field.field_width;
  if (!(u >= 0.0 && u < 1.0 && v >= 0.0 && v < 1.0)) return -1;
  const int column = std::min(HeatMap::kColumns - 1, static_cast<int>(u * HeatMap::kColumns));
  const int row = std::min(HeatMap::kRows - 1, static_cast<int>(v * HeatMap::kRows));
  return row * HeatMap::kColumns + column;
}

}  // namespace

void HeatMap::add(const HeatMap& other) {
  for (std::size_t i = 0; i < counts.size() && i < other.counts.size(); ++i) {
    counts[i] += other.counts[i];
  }
}

BenchObserver::BenchObserver(const FieldGeometry& field, TeamColor ai_color)
    : ai_color_(ai_color), field_(field), analyzer_(field) {
  world_.own_color = ai_color;
  world_.field = field;
  world_.geometry_received = true;
  world_.ball.visible = true;
}

void BenchObserver::on_tick(const sim::MatchTick& tick) {
  const PlayInput& input = input_.read(tick);
  analyzer_.update(input);
  count_fouls(tick);
  const bool blue_positive = tick.referee.blue_team_on_positive_half();
  const bool ai_on_positive_half = (ai_color_ == TeamColor::kBlue) == blue_positive;
  const Referee_TeamInfo& ai_info =
      ai_color_ == TeamColor::kBlue ? tick.referee.blue() : tick.referee.yellow();
  const Referee_TeamInfo& opponent_info =
      ai_color_ == TeamColor::kBlue ? tick.referee.yellow() : tick.referee.blue();
  ai_.yellow_cards = static_cast<int>(ai_info.yellow_cards());
  ai_.red_cards = static_cast<int>(ai_info.red_cards());
  opponent_.yellow_cards = static_cast<int>(opponent_info.yellow_cards());
  opponent_.red_cards = static_cast<int>(opponent_info.red_cards());
  if (!input.ball_in_play) return;
  ++ball_in_play_ticks_;
  update_possession_finder(tick, ai_on_positive_half);
  const ai::TeamFrame frame(ai_on_positive_half);
  const int cell = heat_map_cell(field_, frame.to_team(input.ball_position));
  if (cell >= 0) ++heat_map_.counts[static_cast<std::size_t>(cell)];
}

void BenchObserver::update_possession_finder(const sim::MatchTick& tick, bool ai_on_positive_half) {
  // The finder on the ground truth in the AI's team frame: what a perfect tracker would give it.
  const ai::TeamFrame frame(ai_on_positive_half);
  const sim::BallState ball = tick.simulator.ball();
  world_.time = tick.time;
  world_.ball.position = frame.to_team(ball.position);
  world_.ball.velocity = frame.to_team(ball.velocity);
  world_.ball.z = ball.z;
  world_.ball.last_seen = tick.time;
  world_.ours.clear();
  world_.theirs.clear();
  for (const sim::RobotState& r : tick.simulator.robots()) {
    ai::TrackedRobot t;
    t.id = r.id.id;
    t.ours = r.id.team == ai_color_;
    t.position = frame.to_team(r.position);
    t.velocity = frame.to_team(r.velocity);
    t.orientation = frame.to_team(r.orientation);
    t.angular_velocity = r.angular_velocity;
    t.last_seen = tick.time;
    (t.ours ? world_.ours : world_.theirs).push_back(t);
  }
  switch (finder_.update(world_)) {
    case ai::Possession::kFriend:
      ++ai_.possession_finder_ticks;
      break;
    case ai::Possession::kOpponent:
      ++opponent_.possession_finder_ticks;
      break;
    case ai::Possession::kAmbiguous:
      ++ambiguous_ticks_;
      break;
  }
}

void BenchObserver::count_fouls(const sim::MatchTick& tick) {
  for (const GameEvent& event : tick.game_events) {
    if (!is_foul(event.type())) continue;
    const std::optional<TeamColor> team = sim::event_team(event);
    if (!team) continue;
    TeamTally& tally = *team == ai_color_ ? ai_ : opponent_;
    ++tally.fouls[GameEvent::Type_Name(event.type())];
  }
}

void BenchObserver::fill(MatchRecord& record) const {
  const PlayStatistics& s = analyzer_.statistics();
  const TeamColor other = opponent(ai_color_);
  TeamTally ai = ai_;
  TeamTally them = opponent_;
  copy_play_statistics(s.team(ai_color_), ai);
  copy_play_statistics(s.team(other), them);
  ai.goals = record.ai.goals;
  them.goals = record.opponent_team.goals;
  record.ai = ai;
  record.opponent_team = them;
  record.ball_in_play_ticks = ball_in_play_ticks_;
  record.ambiguous_ticks = ambiguous_ticks_;
  record.heat_map = heat_map_;
}

}  // namespace susano::scenarios
