// An off-screen OpenGL context (OSMesa, software rendering through llvmpipe: no X server, no
// GPU) that draws into a supersampled framebuffer and resolves it into an RGBA image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderings/image.h"

struct osmesa_context;  // OSMesaContext, kept out of this header with the GL headers

namespace susano::render {

/// Owns one OSMesa context and its framebuffers. Anti-aliasing is supersampling: the scene is
/// drawn at `supersample` times the width and height and each output pixel is the mean of its
/// supersample x supersample block (a box filter). One context per thread at a time.
class OsMesaContext {
 public:
  /// Largest supersampling factor (per axis) the context accepts.
  static constexpr int kMaxSupersample = 4;

  /// Throws RenderError when OSMesa cannot create a context or the framebuffer.
  OsMesaContext(ImageSize size, int supersample);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes this the calling thread's current context.
  void make_current();
  /// Binds the supersampled framebuffer, sets the viewport and a projection in output pixels
  /// (x right, y down, origin at the top-left corner of the image).
  void begin_frame();
  /// Waits for drawing to finish and box-filters the framebuffer into `image` (top row first).
  void finish_frame(Image& image);

  ImageSize size() const { return size_; }
  /// Samples per axis actually used (may be lower than asked when the driver's framebuffer
  /// limit is smaller than size * supersample).
  int supersample() const { return supersample_; }
  /// The OpenGL renderer string ("llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& renderer_name() const { return renderer_name_; }

 private:
  osmesa_context* context_ = nullptr;
  std::string renderer_name_;
  std::vector<std::uint8_t> default_buffer_;  // OSMesa needs one; drawing goes to the FBO
  ImageSize size_;
  int supersample_ = 1;
  unsigned framebuffer_ = 0;
  unsigned color_buffer_ = 0;
  std::vector<std::uint8_t> samples_;  // the read-back supersampled framebuffer
  std::vector<std::uint16_t> row_sums_;
};

}  // namespace susano::render
