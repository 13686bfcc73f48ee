// Rendering a stream of trace frames to numbered PNG files (DIR/frame_000000.png, ...), as the
// `render` command and the match loop (`--render DIR`) do.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/field_geometry.h"
#include "common/trace.h"
#include "renderings/ball_trail.h"
#include "renderings/renderer.h"

namespace susano::render {

/// Which frames are drawn and how.
struct FrameSequenceOptions {
  RenderOptions render;  // image size, anti-aliasing, annotations
  int every = 1;         // draw every Nth frame inside the time window (1 = all)
  double from = -std::numeric_limits<double>::infinity();  // [s] first time drawn
  double to = std::numeric_limits<double>::infinity();     // [s] last time drawn
};

/// The file of frame `index` in `directory`: directory/frame_000042.png.
std::string frame_path(const std::string& directory, std::size_t index);

/// Keeps the ball trail over every frame it is given and writes the selected ones as PNG files
/// numbered from 0 in the order written. Frames before `from` still feed the trail, so the first
/// image drawn has its trail.
class FrameSequenceRenderer {
 public:
  /// Creates `directory` if needed. Throws RenderError when it cannot, or when OSMesa or the
  /// font is unavailable.
  FrameSequenceRenderer(std::string directory, ImageSize size, FieldGeometry field, int every = 1);
  FrameSequenceRenderer(std::string directory, FrameSequenceOptions options, FieldGeometry field);

  /// Remembers `frame` and, when it is selected, renders and writes it. Returns the file
  /// written, or nullopt. Throws RenderError when the file cannot be written.
  std::optional<std::string> add(const TraceFrame& frame);
  /// The geometry for the following frames (an SSL log may announce it late).
  void set_field(const FieldGeometry& field) { field_ = field; }

  std::size_t frames_written() const { return paths_.size(); }
  /// Files written so far, in order, and the trace time of each [s].
  const std::vector<std::string>& paths() const { return paths_; }
  const std::vector<double>& times() const { return times_; }
  const std::string& directory() const { return directory_; }
  /// The image of the last frame drawn.
  const Image* last_image() const { return last_image_; }

 private:
  std::string directory_;
  FrameSequenceOptions options_;
  FieldGeometry field_;
  Renderer renderer_;
  BallTrail trail_;
  std::size_t in_window_ = 0;  // frames seen inside [from, to]
  std::vector<std::string> paths_;
  std::vector<double> times_;
  const Image* last_image_ = nullptr;
};

}  // namespace susano::render
