// PNG files through libpng: the renderer's frames out, golden images and thumbnails in.
#pragma once

#include <string>

#include "renderings/image.h"

namespace susano::render {

/// How hard zlib works. Fast is about 4 times faster at 1280x960 for files about a third larger:
/// the choice for frame sequences; small for files that are kept (golden images, examples).
enum class PngCompression { kFast, kSmall };

/// Writes `image` as an 8-bit RGBA PNG. Throws RenderError naming the file on failure.
void write_png(const std::string& path, const Image& image,
               PngCompression compression = PngCompression::kFast);

/// Reads any PNG (palette, grey, 16-bit and interlaced are converted) as 8-bit RGBA.
/// Throws RenderError naming the file when it cannot be read or is not a valid PNG.
Image read_png(const std::string& path);

}  // namespace susano::render
