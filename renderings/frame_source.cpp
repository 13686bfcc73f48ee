#include "renderings/frame_source.h"

#include <filesystem>
#include <system_error>

#include "renderings/image.h"

namespace susano::render {

std::unique_ptr<FrameSource> open_frame_source(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw RenderError(path + ": is a directory, not a file");
  }
  switch (detect_input_kind(path)) {
    case InputKind::kGzip:
      throw RenderError(path + ": a gzip-compressed SSL log file; decompress it first (gunzip)");
    case InputKind::kSslLog:
      return std::make_unique<LogSource>(path);
    case InputKind::kTrace:
      break;
  }
  return std::make_unique<TraceSource>(path);
}

}  // namespace susano::render
