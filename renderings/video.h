// Videos from numbered frames with ffmpeg (Debian's ffmpeg package): MP4 (H.264, yuv420p) or GIF.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace susano::render {

enum class VideoFormat { kMp4, kGif };

/// The format for a file name by its extension (.mp4, .gif, case-insensitive), or nullopt.
std::optional<VideoFormat> video_format_for(const std::string& path);

/// The ffmpeg executable found on PATH, or nullopt when it is not installed.
std::optional<std::string> find_ffmpeg();

/// The frames per second for frames drawn at `times` [s]: their mean rate, clamped to
/// [1, 120]; `fallback` when there are fewer than two or they do not advance.
double frames_per_second(const std::vector<double>& times, double fallback = 30.0);

/// Assembles the first `frame_count` files frame_000000.png ... of `frame_directory` into
/// `out_path` at `fps`. Throws RenderError with a clear message when ffmpeg is not installed,
/// the extension is not .mp4 or .gif, or ffmpeg fails (its exit status and last message).
void assemble_video(const std::string& frame_directory, std::size_t frame_count, double fps,
                    const std::string& out_path);

}  // namespace susano::render
