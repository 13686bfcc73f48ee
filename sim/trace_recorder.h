// Turns match ticks into trace lines (common/trace.h): ground truth, referee state, events and
// the controllers' annotations, in metres and the field frame.
#pragma once

#include <string>

#include "common/trace.h"
#include "sim/match.h"

namespace susano::sim {

/// Fills `frame` (cleared first) from one tick.
void make_trace_frame(const MatchTick& tick, TraceFrame& frame);

/// An observer that writes a JSON Lines trace to a file, one line per tick.
class TraceRecorder : public MatchObserver {
 public:
  /// Opens `path`; throws std::runtime_error naming the file when it cannot.
  TraceRecorder(const std::string& path, const FieldGeometry& field);

  void on_tick(const MatchTick& tick) override;
  void on_end() override { writer_.close(); }

 private:
  TraceWriter writer_;
  TraceFrame frame_;
};

}  // namespace susano::sim
