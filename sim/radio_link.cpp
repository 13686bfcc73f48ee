// A FIFO ring of commands in flight (they all take the same delay, so they arrive in the order
// they were sent), and one seeded stream per kind of loss.
#include "sim/radio_link.h"

#include <algorithm>

#include "sim/simulator.h"

namespace susano::sim {

namespace {
// Times closer than this [s] count as equal, so that a command due at t + delay arrives at a
// step computed as a sum of steps that lands a rounding error before it.
constexpr double kTimeTolerance = 1e-9;
// Commands the ring holds before it must grow: a tick of two full teams, several times over.
constexpr std::size_t kInitialRingSize = 256;
// Reports per team per tick the buffers hold before they must grow.
constexpr std::size_t kInitialFeedbackSize = 32;
}  // namespace

RadioLink::RadioLink(const RadioRealism& realism, std::uint64_t seed)
    : realism_(realism),
      command_loss_random_(stream_seed(seed, RandomStream::kCommandLoss)),
      response_loss_random_(stream_seed(seed, RandomStream::kResponseLoss)),
      ring_(kInitialRingSize) {
  for (auto& reports : feedback_) reports.reserve(kInitialFeedbackSize);
  events_.reserve(kInitialRingSize);
}

void RadioLink::send(TeamColor team, std::span<const RobotCommand> commands, double now,
                     Simulator& simulator, std::vector<std::string>& errors) {
  for (const RobotCommand& command : commands) {
    if (command_loss_random_.bernoulli(realism_.command_loss)) {
      SimEvent lost;
      lost.type = SimEventType::kCommandLost;
      lost.time = now;
      lost.robot = {team, command.id};
      events_.push_back(lost);
      continue;
    }
    const InFlight message{now + realism_.command_delay, team, command};
    // Nothing in flight and due already: hand it over at once, in sending order.
    if (count_ == 0 && message.arrival <= now + kTimeTolerance) {
      hand_over(message, simulator, errors);
    } else {
      push(message);
    }
  }
}

void RadioLink::deliver(double now, Simulator& simulator, std::vector<std::string>& errors) {
  while (count_ > 0 && ring_[head_].arrival <= now + kTimeTolerance) {
    const InFlight message = ring_[head_];
    head_ = (head_ + 1) % ring_.size();
    --count_;
    hand_over(message, simulator, errors);
  }
}

void RadioLink::clear_feedback() {
  for (auto& reports : feedback_) reports.clear();
}

void RadioLink::hand_over(const InFlight& message, Simulator& simulator,
                          std::vector<std::string>& errors) {
  if (auto error = simulator.command(message.team, message.command)) {
    errors.push_back(error->message);
    return;
  }
  if (response_loss_random_.bernoulli(realism_.response_loss)) {
    ++responses_lost_;
    return;
  }
  const std::optional<RobotState> robot = simulator.robot({message.team, message.command.id});
  feedback_[static_cast<int>(message.team)].push_back(
      {message.command.id, robot && robot->dribbler_ball_contact});
}

void RadioLink::push(const InFlight& message) {
  if (count_ == ring_.size()) {
    // Grow, keeping the order: unroll the ring into a new one twice the size.
    std::vector<InFlight> grown(2 * ring_.size());
    for (std::size_t i = 0; i < count_; ++i) grown[i] = ring_[(head_ + i) % ring_.size()];
    ring_ = std::move(grown);
    head_ = 0;
  }
  ring_[(head_ + count_) % ring_.size()] = message;
  ++count_;
}

}  // namespace susano::sim
