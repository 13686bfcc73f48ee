// Where the renderer's frames come from: a trace (JSON Lines) or an SSL log file, behind one
// interface, each with the field it announces.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "common/field_geometry.h"
#include "common/trace.h"
#include "renderings/ssl_log_frames.h"

namespace susano::render {

/// Frames from a recording, with the field it announces.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame; false at the end. Throws TraceError or SslLogError for a broken file.
  virtual bool next(TraceFrame& frame) = 0;
  /// The field the recording announced so far, if any.
  virtual std::optional<FieldGeometry> field() const = 0;
  /// Messages skipped because they did not parse (SSL logs; a trace rejects a bad line).
  virtual std::size_t skipped_messages() const { return 0; }
};

/// The frames of a trace (common/trace.h), its field from the first line.
class TraceSource : public FrameSource {
 public:
  /// Opens the trace; throws TraceError naming it when it cannot be read.
  explicit TraceSource(const std::string& path) : reader_(path) {}
  bool next(TraceFrame& frame) override { return reader_.next(frame); }
  std::optional<FieldGeometry> field() const override { return reader_.field(); }

 private:
  TraceReader reader_;
};

/// The frames of an SSL log file (SslLogFrames), its field from the geometry packets.
class LogSource : public FrameSource {
 public:
  /// Opens the log; throws SslLogError naming it when it is not a readable log.
  explicit LogSource(const std::string& path) : frames_(path) {}
  bool next(TraceFrame& frame) override { return frames_.next(frame); }
  std::optional<FieldGeometry> field() const override { return frames_.field(); }
  std::size_t skipped_messages() const override { return frames_.skipped_messages(); }

 private:
  SslLogFrames frames_;
};

/// The source for the file at `path`, by its first bytes (detect_input_kind). Throws RenderError
/// naming the file for a directory or a gzip-compressed file, and TraceError or SslLogError when
/// it cannot be read.
std::unique_ptr<FrameSource> open_frame_source(const std::string& path);

}  // namespace susano::render
