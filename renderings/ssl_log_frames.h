// SSL log files as trace frames, so that the renderer draws recorded games: vision 2014
// detections merged per camera cycle, the latest referee message, geometry packets.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/field_geometry.h"
#include "common/ssl_log.h"
#include "common/trace.h"

class SSL_DetectionFrame;
class SSL_GeometryData;

namespace susano::render {

/// What a file is, from its first bytes.
enum class InputKind { kTrace, kSslLog, kGzip };

/// kSslLog when the file starts with "SSL_LOG_FILE"; kGzip for a gzip-compressed SSL log (or
/// compressed data that cannot be read), which the log reader does not take; kTrace otherwise,
/// compressed or not (also when it cannot be read: the trace reader then says why).
InputKind detect_input_kind(const std::string& path);

/// Reads an SSL log file and yields one frame per vision cycle: the detection frames of all
/// cameras for one capture are merged (one detection per robot and one ball, the most confident
/// where cameras overlap), in metres; times are seconds since the first detection. A frame has
/// the referee state of the last referee message before its first detection; geometry packets
/// set the field.
/// Robot and ball velocities are not in detections and are left 0.
class SslLogFrames {
 public:
  /// Opens the file; throws SslLogError naming it when it is not a readable log.
  explicit SslLogFrames(const std::string& path);
  ~SslLogFrames();
  SslLogFrames(const SslLogFrames&) = delete;
  SslLogFrames& operator=(const SslLogFrames&) = delete;

  /// The next merged frame; false at the end. Throws SslLogError (file, byte offset) for a
  /// broken file. Messages that do not parse are skipped and counted.
  bool next(TraceFrame& frame);
  /// The field of the latest geometry packet read so far, if any.
  const std::optional<FieldGeometry>& field() const { return field_; }
  /// Messages that did not parse, or held values that could not be used.
  std::size_t skipped_messages() const { return skipped_; }

 private:
  void add_detection(const SSL_DetectionFrame& detection);
  void add_referee(const std::string& data);
  void add_geometry(const SSL_GeometryData& geometry);
  bool emit(TraceFrame& frame);

  SslLogReader reader_;
  std::optional<FieldGeometry> field_;
  TraceReferee referee_;
  std::optional<double> first_capture_;  // [s] t_capture of the first detection
  // The cycle being collected: its capture time and, per camera seen, one flag.
  std::optional<double> cycle_time_;
  TraceReferee cycle_referee_;
  std::vector<std::uint32_t> cycle_cameras_;
  std::vector<TraceRobot> robots_;
  std::vector<float> robot_confidence_;
  std::optional<TraceBall> ball_;
  float ball_confidence_ = 0.0f;
  // A detection that starts the next cycle, parsed while the current one was emitted.
  std::unique_ptr<SSL_DetectionFrame> pending_;
  std::size_t skipped_ = 0;
};

}  // namespace susano::render
