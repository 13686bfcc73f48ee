// The header on top, the field centred in the rest with a margin.
#include "renderings/layout.h"

#include <algorithm>
#include <cmath>

#include "renderings/style.h"

namespace susano::render {

float FrameLayout::reference(float reference_pixels, float floor) const {
  return std::max(floor, reference_pixels * unit);
}

bool FrameLayout::in_view(double x, double y, double margin) const {
  return std::isfinite(x) && std::isfinite(y) && std::abs(x) <= view_half_length + margin &&
         std::abs(y) <= view_half_width + margin;
}

FrameLayout make_layout(ImageSize size, const FieldGeometry& field) {
  FrameLayout l;
  l.size = size;
  const float w = static_cast<float>(size.width);
  const float h = static_cast<float>(size.height);
  l.unit = h / style::kReferenceHeight;
  l.header_height = std::round(h * style::kHeaderHeightFraction);
  const float margin = std::round(h * style::kMarginFraction);
  l.view_half_length = field.carpet_half_length() + style::kFieldWallThickness;
  l.view_half_width = field.carpet_half_width() + style::kFieldWallThickness;
  const float area_w = std::max(1.0f, w - 2.0f * margin);
  const float area_h = std::max(1.0f, h - l.header_height - 2.0f * margin);
  l.scale = std::min(area_w / static_cast<float>(2.0 * l.view_half_length),
                     area_h / static_cast<float>(2.0 * l.view_half_width));
  l.origin = {w / 2.0f, l.header_height + margin + area_h / 2.0f};
  return l;
}

}  // namespace susano::render
