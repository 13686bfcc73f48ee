// Writes a match as an SSL log file (vision 2014 wrappers and referee 2013 messages with
// simulated-time receiver timestamps) that the league's log players can replay.
#pragma once

#include <cstdint>
#include <string>

#include "common/ssl_log.h"
#include "sim/match.h"

namespace susano::sim {

class LogRecorder : public MatchObserver {
 public:
  /// Creates `path`; throws SslLogError naming the file when it cannot. `epoch_ns` is added to
  /// every simulated timestamp (0: timestamps count from the start of the match).
  explicit LogRecorder(const std::string& path, std::int64_t epoch_ns = 0);

  void on_tick(const MatchTick& tick) override;
  void on_end() override { writer_.flush(); }

 private:
  SslLogWriter writer_;
  std::int64_t epoch_ns_;
  std::uint32_t last_command_counter_ = 0;
  double next_referee_time_ = 0.0;  // [s]
  bool referee_written_ = false;
  std::string buffer_;  // reused serialization buffer
};

}  // namespace susano::sim
