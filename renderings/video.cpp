// ffmpeg runs as a child process with an argument vector (no shell, so no quoting problems);
// its messages are collected through a pipe and reported when it fails.
#include "renderings/video.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "renderings/frame_sequence.h"
#include "renderings/image.h"

extern char** environ;

namespace susano::render {
namespace {

constexpr double kMinFps = 1.0;
constexpr double kMaxFps = 120.0;
constexpr double kMaxGifFps = 50.0;  // GIF delays are in 1/100 s: faster is not representable
constexpr std::size_t kMaxMessageBytes = 2000;  // of ffmpeg's output kept for an error message
constexpr const char* kFramePattern = "frame_%06d.png";
constexpr const char* kInstallHint =
    "install Debian's ffmpeg package (apt-get install ffmpeg; scripts/install-deps does it)";

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string format_fps(double fps) {
  std::ostringstream s;
  s.precision(6);
  s << fps;
  return s.str();
}

// Runs argv[0] with argv, returning its exit status (or -1 when it could not be started) and
// what it printed on stdout and stderr.
int run(const std::vector<std::string>& args, std::string& output) {
  int fds[2];
  if (pipe(fds) != 0) {
    output = std::strerror(errno);
    return -1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (spawned != 0) {
    close(fds[0]);
    output = std::strerror(spawned);
    return -1;
  }
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      output.append(buffer, static_cast<std::size_t>(n));
      if (output.size() > 2 * kMaxMessageBytes) output.erase(0, output.size() - kMaxMessageBytes);
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (output.size() > kMaxMessageBytes) output.erase(0, output.size() - kMaxMessageBytes);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::optional<VideoFormat> video_format_for(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".mp4") return VideoFormat::kMp4;
  if (ext == ".gif") return VideoFormat::kGif;
  return std::nullopt;
}

std::optional<std::string> find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = (std::filesystem::path(dir) / "ffmpeg").string();
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

double frames_per_second(const std::vector<double>& times, double fallback) {
  if (times.size() < 2) return fallback;
  const double span = times.back() - times.front();
  if (!(span > 0.0) || !std::isfinite(span)) return fallback;
  return std::clamp(static_cast<double>(times.size() - 1) / span, kMinFps, kMaxFps);
}

void assemble_video(const std::string& frame_directory, std::size_t frame_count, double fps,
                    const std::string& out_path) {
  const auto format = video_format_for(out_path);
  if (!format) {
    throw RenderError("cannot make the video '" + out_path +
                      "': the file name must end in .mp4 or .gif");
  }
  if (frame_count == 0) throw RenderError("cannot make the video '" + out_path + "': no frames");
  const auto ffmpeg = find_ffmpeg();
  if (!ffmpeg) {
    throw RenderError("cannot make the video '" + out_path + "': ffmpeg is not installed (" +
                      kInstallHint + ")");
  }
  fps = std::isfinite(fps) ? std::clamp(fps, kMinFps, kMaxFps) : kMinFps;
  std::vector<std::string> args = {
      *ffmpeg,
      "-nostdin",
      "-hide_banner",
      "-loglevel",
      "error",
      "-y",
      "-framerate",
      format_fps(fps),
      "-start_number",
      "0",
      "-i",
      (std::filesystem::path(frame_directory) / kFramePattern).string(),
      "-frames:v",
      std::to_string(frame_count)};
  if (*format == VideoFormat::kMp4) {
    // yuv420p for players everywhere; it needs even dimensions.
    args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf",
                             "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart"});
  } else {
    // One palette for the whole clip, computed from its frames.
    const std::string rate = fps > kMaxGifFps ? "fps=" + format_fps(kMaxGifFps) + "," : "";
    args.insert(args.end(),
                {"-vf", rate + "split[a][b];[a]palettegen[p];[b][p]paletteuse", "-loop", "0"});
  }
  args.push_back(out_path);
  std::string output;
  const int status = run(args, output);
  if (status != 0) {
    while (!output.empty() && std::isspace(static_cast<unsigned char>(output.back())))
      output.pop_back();
    throw RenderError(
        "cannot make the video '" + out_path + "': ffmpeg " +
        (status < 0 ? "could not run" : "exited with status " + std::to_string(status)) +
        (output.empty() ? "" : ": " + output));
  }
}

}  // namespace susano::render
