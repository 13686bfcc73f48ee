// A contact sheet: one PNG with a grid of evenly spaced frames, for a quick look at a run.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "renderings/image.h"
#include "renderings/style.h"

namespace susano::render {

struct ContactSheetOptions {
  int columns = 4;            // thumbnails per row
  std::size_t count = 16;     // at most this many thumbnails
  int thumbnail_width = 400;  // [px]; the height keeps the frames' aspect ratio
  int gap = 6;                // [px] between thumbnails and around the grid
  Color background = style::kBackground;
};

/// `count` indices spread evenly over [0, total), the first and the last included.
std::vector<std::size_t> evenly_spaced(std::size_t total, std::size_t count);

/// A grid of thumbnails of the PNG files (an even selection when there are more than
/// options.count). Throws RenderError naming a file that cannot be read, or when there is none.
Image make_contact_sheet(std::span<const std::string> frame_paths,
                         const ContactSheetOptions& options = {});

/// make_contact_sheet, written to `out_path`.
void write_contact_sheet(std::span<const std::string> frame_paths, const std::string& out_path,
                         const ContactSheetOptions& options = {});

}  // namespace susano::render
