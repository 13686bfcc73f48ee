// Tessellation of the renderer's shapes into triangles.
#include "renderings/draw_list.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace susano::render {
namespace {
constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
// Largest distance of a chord from its circle [framebuffer px]: below what the eye sees.
constexpr float kMaxChordError = 0.25f;
constexpr int kMinCircleSegments = 12;
constexpr int kMaxCircleSegments = 256;
// A mitre longer than this many half-widths is cut (sharp turns of a ball trail).
constexpr float kMaxMiterScale = 2.0f;
}  // namespace

float length(GlVec2 v) {
  return std::sqrt(v.x * v.x + v.y * v.y);
}

GlVec2 normalized(GlVec2 v) {
  const float l = length(v);
  return l > 0.0f ? GlVec2{v.x / l, v.y / l} : GlVec2{};
}

DrawList::DrawList(float pixels_per_unit) : pixels_per_unit_(pixels_per_unit) {}

void DrawList::begin(BatchMode mode) {
  if (batches_.empty() || batches_.back().mode != mode) {
    batches_.push_back({mode, vertices_.size(), 0});
  }
}

int DrawList::circle_segments(float radius) const {
  const float r = radius * pixels_per_unit_;
  if (r <= kMaxChordError) return kMinCircleSegments;
  const float step = 2.0f * std::acos(1.0f - kMaxChordError / r);
  const int n = static_cast<int>(std::ceil(kTwoPi / step));
  return std::clamp(n, kMinCircleSegments, kMaxCircleSegments);
}

void DrawList::triangle(GlVec2 a, GlVec2 b, GlVec2 c, Color color) {
  begin(color);
  vertex(a, color);
  vertex(b, color);
  vertex(c, color);
  batches_.back().count += 3;
}

void DrawList::quad(GlVec2 a, GlVec2 b, GlVec2 c, GlVec2 d, Color color) {
  triangle(a, b, c, color);
  triangle(a, c, d, color);
}

void DrawList::rect(GlVec2 min, GlVec2 max, Color color) {
  quad(min, {max.x, min.y}, max, {min.x, max.y}, color);
}

void DrawList::convex_polygon(std::span<const GlVec2> points, Color color) {
  for (std::size_t i = 1; i + 1 < points.size(); ++i)
    triangle(points[0], points[i], points[i + 1], color);
}

void DrawList::disc(GlVec2 center, float radius, Color color) {
  const int n = circle_segments(radius);
  GlVec2 previous{center.x + radius, center.y};
  for (int i = 1; i <= n; ++i) {
    const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(n);
    const GlVec2 p{center.x + radius * std::cos(a), center.y + radius * std::sin(a)};
    triangle(center, previous, p, color);
    previous = p;
  }
}

void DrawList::ring(GlVec2 center, float radius, float width, Color color) {
  const float inner = std::max(0.0f, radius - width / 2.0f);
  const float outer = radius + width / 2.0f;
  const int n = circle_segments(outer);
  for (int i = 0; i < n; ++i) {
    const float a0 = kTwoPi * static_cast<float>(i) / static_cast<float>(n);
    const float a1 = kTwoPi * static_cast<float>(i + 1) / static_cast<float>(n);
    const GlVec2 d0{std::cos(a0), std::sin(a0)};
    const GlVec2 d1{std::cos(a1), std::sin(a1)};
    quad(center + d0 * inner, center + d0 * outer, center + d1 * outer, center + d1 * inner, color);
  }
}

void DrawList::line(GlVec2 a, GlVec2 b, float width, Color color) {
  const GlVec2 n = perpendicular(normalized(b - a)) * (width / 2.0f);
  quad(a + n, b + n, b - n, a - n, color);
}

void DrawList::line_square_caps(GlVec2 a, GlVec2 b, float width, Color color) {
  const GlVec2 d = normalized(b - a) * (width / 2.0f);
  line(a - d, b + d, width, color);
}

void DrawList::pixel_rect(GlVec2 a, GlVec2 b, Color color) {
  const GlVec2 min{std::round(std::min(a.x, b.x)), std::round(std::min(a.y, b.y))};
  const GlVec2 max{std::round(std::max(a.x, b.x)), std::round(std::max(a.y, b.y))};
  if (max.x > min.x && max.y > min.y) rect(min, max, color);
}

void DrawList::pixel_line(GlVec2 a, GlVec2 b, float width, Color color, bool caps) {
  const bool vertical = a.x == b.x;
  const bool horizontal = a.y == b.y;
  if (!vertical && !horizontal) {
    if (caps) {
      line_square_caps(a, b, width, color);
    } else {
      line(a, b, width, color);
    }
    return;
  }
  const float w = std::max(1.0f, std::round(width));
  const float cap = caps ? w / 2.0f : 0.0f;
  if (vertical) {
    const float x0 = std::round(a.x - w / 2.0f);
    pixel_rect({x0, std::min(a.y, b.y) - cap}, {x0 + w, std::max(a.y, b.y) + cap}, color);
  } else {
    const float y0 = std::round(a.y - w / 2.0f);
    pixel_rect({std::min(a.x, b.x) - cap, y0}, {std::max(a.x, b.x) + cap, y0 + w}, color);
  }
}

void DrawList::polyline(std::span<const GlVec2> points, std::span<const Color> colors,
                        float width) {
  const std::size_t n = std::min(points.size(), colors.size());
  if (n < 2) return;
  bool opaque = true;
  for (std::size_t i = 0; i < n; ++i) opaque = opaque && colors[i].a == 255;
  begin(opaque ? BatchMode::kOpaque : BatchMode::kTranslucent);
  const float half = width / 2.0f;
  auto offset = [&](std::size_t i) {
    const GlVec2 in = i > 0 ? normalized(points[i] - points[i - 1]) : GlVec2{};
    const GlVec2 out = i + 1 < n ? normalized(points[i + 1] - points[i]) : GlVec2{};
    const GlVec2 segment_normal = perpendicular(i > 0 ? in : out);
    const GlVec2 normal = normalized(perpendicular(in + out));
    if (length(normal) == 0.0f) return segment_normal * half;  // a reversal: no mitre
    const float cosine = normal.x * segment_normal.x + normal.y * segment_normal.y;
    const float scale = std::min(kMaxMiterScale, 1.0f / std::max(cosine, 1.0f / kMaxMiterScale));
    return normal * (half * scale);
  };
  GlVec2 previous_offset = offset(0);
  for (std::size_t i = 1; i < n; ++i) {
    const GlVec2 o = offset(i);
    const GlVec2 a0 = points[i - 1] + previous_offset;
    const GlVec2 a1 = points[i - 1] - previous_offset;
    const GlVec2 b0 = points[i] + o;
    const GlVec2 b1 = points[i] - o;
    vertex(a0, colors[i - 1]);
    vertex(b0, colors[i]);
    vertex(b1, colors[i]);
    vertex(a0, colors[i - 1]);
    vertex(b1, colors[i]);
    vertex(a1, colors[i - 1]);
    batches_.back().count += 6;
    previous_offset = o;
  }
}

void DrawList::dashed_line(GlVec2 a, GlVec2 b, float width, float dash, float gap, Color color) {
  const float total = length(b - a);
  if (total <= 0.0f || dash <= 0.0f) return;
  const GlVec2 d = (b - a) * (1.0f / total);
  for (float s = 0.0f; s < total; s += dash + gap) {
    line(a + d * s, a + d * std::min(total, s + dash), width, color);
  }
}

void DrawList::arrow_head(GlVec2 tip, GlVec2 direction, float length_px, float width, Color color) {
  const GlVec2 d = normalized(direction);
  const GlVec2 base = tip - d * length_px;
  const GlVec2 n = perpendicular(d) * (width / 2.0f);
  triangle(tip, base + n, base - n, color);
}

void DrawList::textured_rect(GlVec2 min, GlVec2 max, GlVec2 uv_min, GlVec2 uv_max, Color c) {
  begin(BatchMode::kText);
  batches_.back().count += 6;
  auto v = [&](float x, float y, float u, float w) {
    vertices_.push_back({x, y, u, w, c.r, c.g, c.b, c.a});
  };
  v(min.x, min.y, uv_min.x, uv_min.y);
  v(max.x, min.y, uv_max.x, uv_min.y);
  v(max.x, max.y, uv_max.x, uv_max.y);
  v(min.x, min.y, uv_min.x, uv_min.y);
  v(max.x, max.y, uv_max.x, uv_max.y);
  v(min.x, max.y, uv_min.x, uv_max.y);
}

}  // namespace susano::render
