// RGBA images: parsing sizes, area scaling, blitting and PSNR.
#include "renderings/image.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace susano::render {
namespace {
constexpr int kChannels = 4;
constexpr double kMaxChannelValue = 255.0;
}  // namespace

std::optional<ImageSize> parse_image_size(std::string_view text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string_view::npos) return std::nullopt;
  auto parse = [](std::string_view s) -> std::optional<int> {
    int value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    if (value < kMinImageDimension || value > kMaxImageDimension) return std::nullopt;
    return value;
  };
  const auto w = parse(text.substr(0, x));
  const auto h = parse(text.substr(x + 1));
  if (!w || !h) return std::nullopt;
  return ImageSize{*w, *h};
}

Image::Image(int w, int h, Color fill) : width(w), height(h) {
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * kChannels);
  for (std::size_t i = 0; i < rgba.size(); i += kChannels) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

Color Image::pixel(int x, int y) const {
  const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * kChannels];
  return {p[0], p[1], p[2], p[3]};
}

void Image::set_pixel(int x, int y, Color c) {
  std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * kChannels];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = c.a;
}

Image resize_area(const Image& source, ImageSize size) {
  Image out(size.width, size.height);
  if (source.width == 0 || source.height == 0) return out;
  const double sx = static_cast<double>(source.width) / size.width;
  const double sy = static_cast<double>(source.height) / size.height;
  for (int y = 0; y < size.height; ++y) {
    const int y0 = static_cast<int>(y * sy);
    const int y1 = std::max(y0 + 1, std::min(source.height, static_cast<int>((y + 1) * sy)));
    for (int x = 0; x < size.width; ++x) {
      const int x0 = static_cast<int>(x * sx);
      const int x1 = std::max(x0 + 1, std::min(source.width, static_cast<int>((x + 1) * sx)));
      unsigned sum[kChannels] = {0, 0, 0, 0};
      for (int v = y0; v < y1; ++v) {
        const std::uint8_t* p =
            &source.rgba[(static_cast<std::size_t>(v) * source.width + x0) * kChannels];
        for (int u = x0; u < x1; ++u, p += kChannels) {
          for (int c = 0; c < kChannels; ++c) sum[c] += p[c];
        }
      }
      const unsigned n = static_cast<unsigned>((y1 - y0) * (x1 - x0));
      std::uint8_t* o = &out.rgba[(static_cast<std::size_t>(y) * size.width + x) * kChannels];
      for (int c = 0; c < kChannels; ++c) o[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

void blit(const Image& source, Image& target, int x, int y) {
  const int x0 = std::max(0, x);
  const int x1 = std::min(target.width, x + source.width);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(target.height, y + source.height); ++row) {
    const std::uint8_t* from =
        &source.rgba[(static_cast<std::size_t>(row - y) * source.width + (x0 - x)) * kChannels];
    std::uint8_t* to =
        &target.rgba[(static_cast<std::size_t>(row) * target.width + x0) * kChannels];
    std::copy(from, from + static_cast<std::size_t>(x1 - x0) * kChannels, to);
  }
}

double psnr(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) {
    throw RenderError("psnr: images differ in size (" + std::to_string(a.width) + "x" +
                      std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                      std::to_string(b.height) + ")");
  }
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += kChannels) {
    for (int c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.rgba[i + c]) - b.rgba[i + c];
      sum += d * d;
      ++n;
    }
  }
  if (n == 0 || sum == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = sum / static_cast<double>(n);
  return 10.0 * std::log10(kMaxChannelValue * kMaxChannelValue / mse);
}

}  // namespace susano::render
