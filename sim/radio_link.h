// The radio between the teams and their robots: a robot command arrives after a delay or not at
// all, and a robot's report back is lost now and then (ER-Force's command_delay,
// robot_command_loss, robot_response_loss). Seeded; no allocation once the queues have grown.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/ids.h"
#include "common/observation.h"
#include "common/robot_command.h"
#include "sim/random.h"
#include "sim/sim_event.h"

namespace susano::sim {

class Simulator;

/// Realism of the radio. The defaults are the `none` preset: every command arrives at once.
struct RadioRealism {
  double command_delay = 0.0;  // [s] from sending a command to the robot acting on it
  double command_loss = 0.0;   // [0-1] probability that a robot command never arrives
  double response_loss = 0.0;  // [0-1] probability that a robot's report never arrives
};

class RadioLink {
 public:
  /// `realism` must be valid (realism_problem); the two losses draw from their own streams of
  /// `seed`.
  RadioLink(const RadioRealism& realism, std::uint64_t seed);

  /// Sends `team`'s commands at simulated time `now` [s]. Each is lost with the command loss
  /// probability (an event says so) or arrives at now + command_delay; one that is already due
  /// is handed to `simulator` at once, so that without a delay nothing changes.
  void send(TeamColor team, std::span<const RobotCommand> commands, double now,
            Simulator& simulator, std::vector<std::string>& errors);
  /// Hands every command due at or before `now` [s] to `simulator`, in the order they were sent.
  /// A command the simulator refuses adds its error to `errors`; an accepted one makes the robot
  /// report back (RobotFeedback), unless the report is lost (counted).
  void deliver(double now, Simulator& simulator, std::vector<std::string>& errors);

  /// Reports of `team`'s robots since clear_feedback(), in arrival order.
  std::span<const RobotFeedback> feedback(TeamColor team) const {
    return feedback_[static_cast<int>(team)];
  }
  void clear_feedback();
  /// Lost commands (kCommandLost) since clear_events().
  std::span<const SimEvent> events() const { return events_; }
  void clear_events() { events_.clear(); }
  /// Reports lost since the link was made (too many for an event each: one per command).
  int responses_lost() const { return responses_lost_; }
  /// Commands sent but not yet delivered.
  std::size_t pending() const { return count_; }

 private:
  struct InFlight {
    double arrival = 0.0;  // [s]
    TeamColor team = TeamColor::kBlue;
    RobotCommand command;
  };
  void hand_over(const InFlight& message, Simulator& simulator, std::vector<std::string>& errors);
  void push(const InFlight& message);

  RadioRealism realism_;
  Random command_loss_random_;
  Random response_loss_random_;
  std::vector<InFlight> ring_;  // a ring buffer of commands in flight, oldest at head_
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::array<std::vector<RobotFeedback>, 2> feedback_;
  std::vector<SimEvent> events_;
  int responses_lost_ = 0;
};

}  // namespace susano::sim
