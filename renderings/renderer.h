// Draws one trace frame (ball, robots, referee, annotations) on its field into an RGBA image,
// off-screen with OSMesa.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "common/field_geometry.h"
#include "common/trace.h"
#include "renderings/ball_trail.h"
#include "renderings/image.h"

namespace susano::render {

/// How frames are drawn.
struct RenderOptions {
  ImageSize size;              // [px] of the output image
  int supersample = 2;         // anti-aliasing: samples per axis (1 = none, at most 4)
  bool annotations = true;     // draw what the controllers report
  std::string font_directory;  // where DejaVuSans.ttf is; empty: Debian's fonts-dejavu-core path
};

/// Owns an OpenGL context, a glyph atlas and the output image. Rendering never changes its
/// inputs. One renderer per thread (it makes its own context current).
class Renderer {
 public:
  /// Throws RenderError when OSMesa or the font is not available.
  explicit Renderer(RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `frame` on `field` with the ball's `trail` (oldest first). The image stays valid until
  /// the next call.
  const Image& render(const TraceFrame& frame, const FieldGeometry& field,
                      std::span<const TrailPoint> trail = {});

  const RenderOptions& options() const;
  /// Supersampling actually used (lower than asked when the image is too large for it).
  int supersample() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace susano::render
