// libpng through its simplified API (png_image), which handles every colour type and keeps
// errors out of longjmp territory.
#include "renderings/png_io.h"

#include <png.h>

#include <cstring>

namespace susano::render {
namespace {
constexpr int kChannels = 4;
}  // namespace

void write_png(const std::string& path, const Image& image, PngCompression compression) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * kChannels) {
    throw RenderError("cannot write PNG '" + path + "': the image is empty or malformed");
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  if (compression == PngCompression::kFast) png.flags |= PNG_IMAGE_FLAG_FAST;
  const int ok = png_image_write_to_file(&png, path.c_str(), /*convert_to_8bit=*/0,
                                         image.rgba.data(), /*row_stride=*/0, nullptr);
  if (ok == 0) {
    const std::string reason = png.message[0] != '\0' ? png.message : "unknown error";
    png_image_free(&png);
    throw RenderError("cannot write PNG '" + path + "': " + reason);
  }
}

Image read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    const std::string reason = png.message[0] != '\0' ? png.message : "unknown error";
    png_image_free(&png);
    throw RenderError("cannot read PNG '" + path + "': " + reason);
  }
  if (png.width == 0 || png.height == 0 || png.width > kMaxImageDimension ||
      png.height > kMaxImageDimension) {
    png_image_free(&png);
    throw RenderError("cannot read PNG '" + path + "': size " + std::to_string(png.width) + "x" +
                      std::to_string(png.height) + " is out of range");
  }
  png.format = PNG_FORMAT_RGBA;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0) {
    const std::string reason = png.message[0] != '\0' ? png.message : "unknown error";
    png_image_free(&png);
    throw RenderError("cannot read PNG '" + path + "': " + reason);
  }
  return image;
}

}  // namespace susano::render
