// Where things go in an image: the header bar and the field fitted below it, landscape, with
// its aspect ratio kept.
#pragma once

#include "common/field_geometry.h"
#include "renderings/draw_list.h"
#include "renderings/image.h"

namespace susano::render {

/// The mapping from the field frame [m] to output pixels for one image size and field.
struct FrameLayout {
  ImageSize size;
  float header_height = 0.0f;     // [px] the bar at the top
  float unit = 1.0f;              // [px] per reference pixel (image height / 960)
  float scale = 1.0f;             // [px/m]
  GlVec2 origin;                  // [px] where the field's centre is
  double view_half_length = 0.0;  // [m] half the world extent shown along x (carpet and walls)
  double view_half_width = 0.0;   // [m] along y

  /// The pixel of field point (x, y): x to the right, y upwards.
  GlVec2 to_pixel(double x, double y) const {
    return {origin.x + static_cast<float>(x) * scale, origin.y - static_cast<float>(y) * scale};
  }
  /// A world length [m] in pixels.
  float pixels(double metres) const { return static_cast<float>(metres) * scale; }
  /// A reference-pixel size in pixels, at least `floor` pixels.
  float reference(float reference_pixels, float floor) const;
  /// True when (x, y) [m] is within the shown world grown by `margin` [m].
  bool in_view(double x, double y, double margin) const;
};

FrameLayout make_layout(ImageSize size, const FieldGeometry& field);

}  // namespace susano::render
