// OSMesa context with a supersampled framebuffer object and a CPU box-filter resolve.
//
// Why supersampling and not MSAA: OSMesa has no multisampled visual. llvmpipe does offer 4x MSAA
// renderbuffers, but resolving them (glBlitFramebuffer) cost about 12 ms per 1280x960 frame on
// one core, while reading back a 3x supersampled framebuffer and box-filtering it on the CPU costs
// about 7 ms and gives 9 samples per pixel instead of 4 (measurements in renderings/README.md).
#define GL_GLEXT_PROTOTYPES
#include "renderings/osmesa_context.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <string>

namespace susano::render {
namespace {

constexpr int kChannels = 4;
constexpr int kGlMajorVersion = 3;  // framebuffer objects; the compatibility profile keeps
constexpr int kGlMinorVersion = 0;  // client-side vertex arrays and GL_MODULATE texturing

// Averages each s x s block of `samples` (bottom-up rows, as glReadPixels gives them, but the
// projection already put the image's top row at the bottom) into `out`. The sample count per
// axis is a template parameter so that the compiler unrolls and vectorises the inner loops.
template <int S>
void box_filter(const std::uint8_t* samples, int width, int height, std::uint16_t* row_sums,
                std::uint8_t* out) {
  const std::size_t sample_row = static_cast<std::size_t>(width) * S * kChannels;
  constexpr unsigned kCount = S * S;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* block = samples + static_cast<std::size_t>(y) * S * sample_row;
    for (std::size_t k = 0; k < sample_row; ++k) row_sums[k] = block[k];
    for (int j = 1; j < S; ++j) {
      const std::uint8_t* row = block + j * sample_row;
      for (std::size_t k = 0; k < sample_row; ++k) row_sums[k] += row[k];
    }
    std::uint8_t* o = out + static_cast<std::size_t>(y) * width * kChannels;
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < kChannels; ++c) {
        unsigned sum = 0;
        for (int i = 0; i < S; ++i)
          sum += row_sums[(static_cast<std::size_t>(x) * S + i) * kChannels + c];
        o[x * kChannels + c] = static_cast<std::uint8_t>((sum + kCount / 2) / kCount);
      }
    }
  }
}

std::string gl_error_text(GLenum error) {
  switch (error) {
    case GL_OUT_OF_MEMORY:
      return "out of memory";
    case GL_INVALID_ENUM:
      return "invalid enum";
    case GL_INVALID_VALUE:
      return "invalid value";
    case GL_INVALID_OPERATION:
      return "invalid operation";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "invalid framebuffer operation";
    default:
      return "error " + std::to_string(error);
  }
}

}  // namespace

OsMesaContext::OsMesaContext(ImageSize size, int supersample)
    : default_buffer_(kChannels),
      size_(size),
      supersample_(std::clamp(supersample, 1, kMaxSupersample)) {
  if (size.width < 1 || size.height < 1 || size.width > kMaxImageDimension ||
      size.height > kMaxImageDimension) {
    throw RenderError("OSMesa: image size " + std::to_string(size.width) + "x" +
                      std::to_string(size.height) + " is out of range");
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            kGlMajorVersion,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            kGlMinorVersion,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw RenderError("OSMesa: cannot create an OpenGL " + std::to_string(kGlMajorVersion) + "." +
                      std::to_string(kGlMinorVersion) +
                      " context (is libosmesa6 with llvmpipe installed?)");
  }
  make_current();
  const GLubyte* name = glGetString(GL_RENDERER);
  renderer_name_ = name != nullptr ? reinterpret_cast<const char*>(name) : "unknown";

  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  while (supersample_ > 1 &&
         (size.width * supersample_ > max_size || size.height * supersample_ > max_size)) {
    --supersample_;
  }
  glGenFramebuffers(1, &framebuffer_);
  glGenRenderbuffers(1, &color_buffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_buffer_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.width * supersample_,
                        size.height * supersample_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_buffer_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  const GLenum error = glGetError();
  if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
    const std::string reason = error != GL_NO_ERROR
                                   ? gl_error_text(error)
                                   : "framebuffer status " + std::to_string(status);
    glDeleteRenderbuffers(1, &color_buffer_);
    glDeleteFramebuffers(1, &framebuffer_);
    OSMesaDestroyContext(context_);
    throw RenderError("OSMesa: cannot create a " + std::to_string(size.width * supersample_) + "x" +
                      std::to_string(size.height * supersample_) + " framebuffer: " + reason);
  }
  samples_.resize(static_cast<std::size_t>(size.width) * size.height * supersample_ * supersample_ *
                  kChannels);
  row_sums_.resize(static_cast<std::size_t>(size.width) * supersample_ * kChannels);
}

OsMesaContext::~OsMesaContext() {
  if (context_ == nullptr) return;
  // The framebuffer objects belong to this context: delete them while it is current.
  if (OSMesaMakeCurrent(context_, default_buffer_.data(), GL_UNSIGNED_BYTE, 1, 1) != 0) {
    glDeleteRenderbuffers(1, &color_buffer_);
    glDeleteFramebuffers(1, &framebuffer_);
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
}

void OsMesaContext::make_current() {
  if (OSMesaGetCurrentContext() == context_) return;
  // The default framebuffer is 1x1: every frame goes to the framebuffer object.
  if (OSMesaMakeCurrent(context_, default_buffer_.data(), GL_UNSIGNED_BYTE, 1, 1) == 0) {
    throw RenderError("OSMesa: cannot make the context current");
  }
}

void OsMesaContext::begin_frame() {
  make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, size_.width * supersample_, size_.height * supersample_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // y grows downwards in output pixels and maps to GL window rows from the bottom, so that the
  // first row glReadPixels returns is the image's top row: no flip needed.
  glOrtho(0.0, size_.width, 0.0, size_.height, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void OsMesaContext::finish_frame(Image& image) {
  const int w = size_.width * supersample_;
  const int h = size_.height * supersample_;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, samples_.data());
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) throw RenderError("OpenGL: " + gl_error_text(error) + " while drawing");

  if (image.width != size_.width || image.height != size_.height)
    image = Image(size_.width, size_.height);
  std::uint8_t* out = image.rgba.data();
  switch (supersample_) {
    case 1:
      std::copy(samples_.begin(), samples_.end(), image.rgba.begin());
      break;
    case 2:
      box_filter<2>(samples_.data(), size_.width, size_.height, row_sums_.data(), out);
      break;
    case 3:
      box_filter<3>(samples_.data(), size_.width, size_.height, row_sums_.data(), out);
      break;
    default:
      box_filter<kMaxSupersample>(samples_.data(), size_.width, size_.height, row_sums_.data(),
                                  out);
      break;
  }
}

}  // namespace susano::render

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer: OSMesaMakeCurrent keeps a record per (buffer, size, format) in a global list that
// Mesa never frees (there is no API to), so every context made leaves about 200 bytes behind at
// exit. This suppresses memory allocated inside libOSMesa (its symbols are stripped, so it cannot
// be narrower), for every program that renders (tests, `susano` under the asan preset), without an
// environment variable. Leaks allocated by Susano's own code are still reported.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
#endif
