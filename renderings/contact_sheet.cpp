// Thumbnails by area averaging, laid out row by row.
#include "renderings/contact_sheet.h"

#include <algorithm>

#include "renderings/png_io.h"

namespace susano::render {

std::vector<std::size_t> evenly_spaced(std::size_t total, std::size_t count) {
  std::vector<std::size_t> picks;
  if (total == 0 || count == 0) return picks;
  if (count == 1) return {0};
  if (count >= total) {
    for (std::size_t i = 0; i < total; ++i) picks.push_back(i);
    return picks;
  }
  for (std::size_t i = 0; i < count; ++i) {
    // Rounded position of i on [0, total - 1]; strictly increasing because count < total.
    picks.push_back((i * (total - 1) + (count - 1) / 2) / (count - 1));
  }
  return picks;
}

Image make_contact_sheet(std::span<const std::string> frame_paths,
                         const ContactSheetOptions& options) {
  if (frame_paths.empty()) throw RenderError("contact sheet: there are no frames");
  const std::vector<std::size_t> picks = evenly_spaced(frame_paths.size(), options.count);
  const int columns = std::max(1, std::min(options.columns, static_cast<int>(picks.size())));
  const int rows = (static_cast<int>(picks.size()) + columns - 1) / columns;
  const int gap = std::max(0, options.gap);

  int thumb_w = std::clamp(options.thumbnail_width, kMinImageDimension, kMaxImageDimension);
  int thumb_h = 0;
  Image sheet;
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const Image frame = read_png(frame_paths[picks[k]]);
    if (k == 0) {
      thumb_w = std::min(thumb_w, frame.width);
      thumb_h =
          std::max(1, static_cast<int>(static_cast<long>(frame.height) * thumb_w / frame.width));
      const long width = static_cast<long>(columns) * (thumb_w + gap) + gap;
      const long height = static_cast<long>(rows) * (thumb_h + gap) + gap;
      if (width > kMaxImageDimension || height > kMaxImageDimension) {
        throw RenderError("contact sheet: " + std::to_string(width) + "x" + std::to_string(height) +
                          " pixels is too large; use fewer or smaller thumbnails");
      }
      sheet = Image(static_cast<int>(width), static_cast<int>(height), options.background);
    }
    const Image thumb = resize_area(frame, {thumb_w, thumb_h});
    const int column = static_cast<int>(k) % columns;
    const int row = static_cast<int>(k) / columns;
    blit(thumb, sheet, gap + column * (thumb_w + gap), gap + row * (thumb_h + gap));
  }
  return sheet;
}

void write_contact_sheet(std::span<const std::string> frame_paths, const std::string& out_path,
                         const ContactSheetOptions& options) {
  write_png(out_path, make_contact_sheet(frame_paths, options), PngCompression::kSmall);
}

}  // namespace susano::render
