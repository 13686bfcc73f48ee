// A batch of coloured (optionally textured) triangles in output pixels, built on the CPU and
// drawn with one glDrawArrays call: the shapes the renderer is made of.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "renderings/image.h"

namespace susano::render {

/// A point or a direction in output pixels (x right, y down), in float as the GL vertex buffer
/// takes it; field coordinates are common's Vec2 [m].
struct GlVec2 {
  float x = 0.0f;
  float y = 0.0f;
};
inline GlVec2 operator+(GlVec2 a, GlVec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline GlVec2 operator-(GlVec2 a, GlVec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline GlVec2 operator*(GlVec2 a, float s) {
  return {a.x * s, a.y * s};
}
float length(GlVec2 v);
/// `v` scaled to length 1 (or zero when `v` is zero).
GlVec2 normalized(GlVec2 v);
/// `v` turned by +90 degrees on screen.
inline GlVec2 perpendicular(GlVec2 v) {
  return {-v.y, v.x};
}

/// One vertex: position [output px], texture coordinate [0..1] in the glyph atlas, colour.
struct Vertex {
  float x, y;
  float u, v;
  std::uint8_t r, g, b, a;
};

/// How a batch of triangles is drawn. Software rasterisation pays per fragment for blending
/// and texturing, so opaque shapes (most of the area) are drawn without either.
enum class BatchMode : std::uint8_t {
  kOpaque,       // flat colour, no blending
  kTranslucent,  // flat colour, alpha blending
  kText,         // alpha from the glyph atlas, blending
};

/// A run of consecutive vertices drawn with one mode.
struct Batch {
  BatchMode mode = BatchMode::kOpaque;
  std::size_t first = 0;  // index of the first vertex
  std::size_t count = 0;
};

/// Triangles in drawing order (later ones paint over earlier ones), split into batches whose
/// mode follows from the colours: opaque colours need no blending.
class DrawList {
 public:
  /// `pixels_per_unit` is the number of framebuffer pixels per output pixel (the supersampling
  /// factor), used to pick how many segments a circle needs.
  explicit DrawList(float pixels_per_unit);

  void clear() {
    vertices_.clear();
    batches_.clear();
  }
  std::span<const Vertex> vertices() const { return vertices_; }
  std::span<const Batch> batches() const { return batches_; }

  void triangle(GlVec2 a, GlVec2 b, GlVec2 c, Color color);
  /// A quadrilateral a-b-c-d (in order around it).
  void quad(GlVec2 a, GlVec2 b, GlVec2 c, GlVec2 d, Color color);
  /// An axis-aligned rectangle between two corners.
  void rect(GlVec2 min, GlVec2 max, Color color);
  /// A convex polygon (points in order around it).
  void convex_polygon(std::span<const GlVec2> points, Color color);
  void disc(GlVec2 center, float radius, Color color);
  /// A ring between radius - width/2 and radius + width/2.
  void ring(GlVec2 center, float radius, float width, Color color);
  /// A straight stroke of `width`, ending flat at a and b (no caps).
  void line(GlVec2 a, GlVec2 b, float width, Color color);
  /// A line with its ends extended by half its width (square caps), so that lines meeting at a
  /// corner close it.
  void line_square_caps(GlVec2 a, GlVec2 b, float width, Color color);
  /// An axis-aligned rectangle between any two corners, its edges rounded to whole output
  /// pixels: crisp, whatever the supersampling (an ordered sample grid resolves axis-aligned
  /// edges worst of all).
  void pixel_rect(GlVec2 a, GlVec2 b, Color color);
  /// A horizontal or vertical line snapped like pixel_rect (its width rounded to whole pixels,
  /// at least one), with square caps when `caps`. Any other line is drawn as line() does.
  void pixel_line(GlVec2 a, GlVec2 b, float width, Color color, bool caps);
  /// A stroke through `points` with mitred joins; each point has its own colour (fades).
  void polyline(std::span<const GlVec2> points, std::span<const Color> colors, float width);
  /// A dashed line: `dash` drawn, `gap` left out, starting at a.
  void dashed_line(GlVec2 a, GlVec2 b, float width, float dash, float gap, Color color);
  /// A filled triangular arrow head with its tip at `tip`, pointing along `direction`.
  void arrow_head(GlVec2 tip, GlVec2 direction, float length, float width, Color color);
  /// A textured rectangle (a glyph): corners in output pixels and atlas coordinates.
  void textured_rect(GlVec2 min, GlVec2 max, GlVec2 uv_min, GlVec2 uv_max, Color color);

  /// Segments for a circle of `radius` [output px] so that no chord is further than a quarter of
  /// a framebuffer pixel from the true circle.
  int circle_segments(float radius) const;

 private:
  /// Starts (or continues) a batch of `mode` for the next primitive.
  void begin(BatchMode mode);
  void begin(Color c) { begin(c.a == 255 ? BatchMode::kOpaque : BatchMode::kTranslucent); }
  void vertex(GlVec2 p, Color c) {
    vertices_.push_back({p.x, p.y, 0.0f, 0.0f, c.r, c.g, c.b, c.a});
  }

  std::vector<Vertex> vertices_;
  std::vector<Batch> batches_;
  float pixels_per_unit_;
};

}  // namespace susano::render
