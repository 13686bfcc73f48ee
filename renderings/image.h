// RGBA images in memory: the renderer's output, PNG input and output, scaling and comparison.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace susano::render {

/// Anything the renderings library cannot do (no OpenGL context, missing font, unwritable file).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An 8-bit RGBA colour, not premultiplied.
struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  bool operator==(const Color&) const = default;
  /// The same colour with alpha `alpha` (0..1).
  constexpr Color with_alpha(double alpha) const {
    return {r, g, b, static_cast<std::uint8_t>(alpha * 255.0 + 0.5)};
  }
};

/// Image dimensions [px].
struct ImageSize {
  int width = 1280;
  int height = 960;
  bool operator==(const ImageSize&) const = default;
};

/// The largest width or height accepted anywhere [px].
inline constexpr int kMaxImageDimension = 8192;
/// The smallest width or height that still shows a field [px].
inline constexpr int kMinImageDimension = 64;

/// Parses "WxH" (e.g. "1280x960"); nullopt unless both are within [kMinImageDimension,
/// kMaxImageDimension].
std::optional<ImageSize> parse_image_size(std::string_view text);

/// Row-major RGBA pixels, top row first, 4 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h, Color fill = {});

  ImageSize size() const { return {width, height}; }
  Color pixel(int x, int y) const;
  void set_pixel(int x, int y, Color c);
  bool operator==(const Image&) const = default;
};

/// Downscales by averaging the source pixels under each destination pixel (an area filter);
/// used for thumbnails. Upscaling repeats pixels.
Image resize_area(const Image& source, ImageSize size);

/// Copies `source` into `target` with its top-left corner at (x, y), clipped to `target`.
void blit(const Image& source, Image& target, int x, int y);

/// Peak signal-to-noise ratio [dB] of the RGB channels; infinity for identical images.
/// Throws RenderError when the sizes differ.
double psnr(const Image& a, const Image& b);

}  // namespace susano::render
