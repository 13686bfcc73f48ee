#include "sim/log_recorder.h"

#include <cmath>

namespace susano::sim {

namespace {
constexpr double kNanosPerSecond = 1e9;
// The game controller publishes its message about ten times a second, and at once on a change.
constexpr double kRefereeInterval = 0.1;  // [s]
}  // namespace

LogRecorder::LogRecorder(const std::string& path, std::int64_t epoch_ns)
    : writer_(path), epoch_ns_(epoch_ns) {}

void LogRecorder::on_tick(const MatchTick& tick) {
  const std::int64_t timestamp =
      epoch_ns_ + static_cast<std::int64_t>(std::llround(tick.time * kNanosPerSecond));
  for (const SSL_WrapperPacket& packet : tick.vision) {
    buffer_.clear();
    packet.SerializeToString(&buffer_);
    writer_.write(timestamp, SslLogMessageType::kVision2014, buffer_);
  }
  const bool changed = !referee_written_ ||
                       tick.referee.command_counter() != last_command_counter_ ||
                       !tick.game_events.empty();
  if (changed || tick.time >= next_referee_time_) {
    buffer_.clear();
    tick.referee.SerializeToString(&buffer_);
    writer_.write(timestamp, SslLogMessageType::kReferee2013, buffer_);
    last_command_counter_ = tick.referee.command_counter();
    next_referee_time_ = tick.time + kRefereeInterval;
    referee_written_ = true;
  }
}

}  // namespace susano::sim
