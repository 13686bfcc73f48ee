#include "sim/trace_recorder.h"

#include "common/geometry.h"
#include "sim/referee/game_events.h"

namespace susano::sim {

namespace {

constexpr double kMetresPerMillimetre = 0.001;
constexpr double kSecondsPerMicrosecond = 1e-6;

TraceEvent sim_event_line(const SimEvent& e) {
  TraceEvent line;
  line.t = e.time;
  line.team = e.robot.team;
  line.id = e.robot.id;
  switch (e.type) {
    case SimEventType::kTouch:
      line.type = "touch";
      break;
    case SimEventType::kKick:
      line.type = "kick";
      line.speed = e.speed;
      if (e.kick_angle > 0.0) line.detail = "chip";
      break;
    case SimEventType::kRobotCollision:
      line.type = "collision";
      line.speed = e.speed;
      line.detail = std::string(to_string(e.other.team)) + " " + std::to_string(e.other.id);
      break;
  }
  return line;
}

// "goal" for goals, "out" when the ball left the field, "foul" for the rest of the game events.
std::string game_event_kind(const GameEvent& event) {
  switch (event.type()) {
    case GameEvent_Type_GOAL:
      return "goal";
    case GameEvent_Type_BALL_LEFT_FIELD_TOUCH_LINE:
    case GameEvent_Type_BALL_LEFT_FIELD_GOAL_LINE:
    case GameEvent_Type_AIMLESS_KICK:
      return "out";
    case GameEvent_Type_PLACEMENT_SUCCEEDED:
    case GameEvent_Type_PLACEMENT_FAILED:
    case GameEvent_Type_NO_PROGRESS_IN_GAME:
    case GameEvent_Type_POSSIBLE_GOAL:
    case GameEvent_Type_INVALID_GOAL:
      return "game";
    default:
      return "foul";
  }
}

}  // namespace

void make_trace_frame(const MatchTick& tick, TraceFrame& frame) {
  frame.t = tick.time;
  const BallState ball = tick.simulator.ball();
  frame.ball = TraceBall{ball.position.x(), ball.position.y(), ball.z,
                         ball.velocity.x(), ball.velocity.y(), ball.vz};
  frame.robots.clear();
  for (const RobotState& r : tick.simulator.robots()) {
    frame.robots.push_back({r.id.team, r.id.id, r.position.x(), r.position.y(), r.orientation,
                            r.velocity.x(), r.velocity.y(), r.angular_velocity,
                            r.dribbler_ball_contact});
  }
  const Referee& referee = tick.referee;
  frame.referee.stage = Referee_Stage_Name(referee.stage());
  frame.referee.command = Referee_Command_Name(referee.command());
  frame.referee.blue_score = referee.blue().score();
  frame.referee.yellow_score = referee.yellow().score();
  frame.referee.designated_position.reset();
  if (referee.has_designated_position()) {
    frame.referee.designated_position =
        Vec2(referee.designated_position().x(), referee.designated_position().y()) *
        kMetresPerMillimetre;
  }
  frame.referee.stage_time_left.reset();
  if (referee.has_stage_time_left()) {
    frame.referee.stage_time_left =
        static_cast<double>(referee.stage_time_left()) * kSecondsPerMicrosecond;
  }
  frame.events.clear();
  if (tick.new_referee_command) {
    frame.events.push_back(
        {"command", tick.time, std::nullopt, std::nullopt, std::nullopt, frame.referee.command});
  }
  for (const SimEvent& e : tick.sim_events) frame.events.push_back(sim_event_line(e));
  for (const GameEvent& e : tick.game_events) {
    TraceEvent line;
    line.type = game_event_kind(e);
    line.t = tick.time;
    line.team = event_team(e);
    line.detail = GameEvent_Type_Name(e.type());
    frame.events.push_back(std::move(line));
  }
  for (const std::string& error : tick.command_errors) {
    frame.events.push_back(
        {"command_error", tick.time, std::nullopt, std::nullopt, std::nullopt, error});
  }
  frame.blue_annotations = tick.blue.annotations;
  frame.yellow_annotations = tick.yellow.annotations;
}

TraceRecorder::TraceRecorder(const std::string& path, const FieldGeometry& field)
    : writer_(path, field) {}

void TraceRecorder::on_tick(const MatchTick& tick) {
  make_trace_frame(tick, frame_);
  writer_.write(frame_);
}

}  // namespace susano::sim
