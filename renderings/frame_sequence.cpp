// Selection by time window and stride; files numbered by output order so ffmpeg reads them.
#include "renderings/frame_sequence.h"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "renderings/png_io.h"

namespace susano::render {
namespace {
constexpr int kIndexDigits = 6;
}  // namespace

std::string frame_path(const std::string& directory, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%0*zu.png", kIndexDigits, index);
  return (std::filesystem::path(directory) / name).string();
}

namespace {
FrameSequenceOptions sized(ImageSize size, int every) {
  FrameSequenceOptions options;
  options.render.size = size;
  options.every = every;
  return options;
}
}  // namespace

FrameSequenceRenderer::FrameSequenceRenderer(std::string directory, ImageSize size,
                                             FieldGeometry field, int every)
    : FrameSequenceRenderer(std::move(directory), sized(size, every), field) {}

FrameSequenceRenderer::FrameSequenceRenderer(std::string directory, FrameSequenceOptions options,
                                             FieldGeometry field)
    : directory_(std::move(directory)),
      options_(std::move(options)),
      field_(field),
      renderer_(options_.render) {
  if (options_.every < 1) throw RenderError("render every N frames: N must be at least 1");
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec || !std::filesystem::is_directory(directory_)) {
    throw RenderError("cannot create the frame directory '" + directory_ + "'" +
                      (ec ? ": " + ec.message() : ""));
  }
}

std::optional<std::string> FrameSequenceRenderer::add(const TraceFrame& frame) {
  trail_.add(frame);
  if (frame.t < options_.from || frame.t > options_.to) return std::nullopt;
  const bool selected = in_window_ % static_cast<std::size_t>(options_.every) == 0;
  ++in_window_;
  if (!selected) return std::nullopt;
  const Image& image = renderer_.render(frame, field_, trail_.points());
  std::string path = frame_path(directory_, paths_.size());
  write_png(path, image);
  last_image_ = &image;
  paths_.push_back(path);
  times_.push_back(frame.t);
  return path;
}

}  // namespace susano::render
