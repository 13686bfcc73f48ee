#include "cli/match_rendering.h"

#include <filesystem>
#include <stdexcept>

#include "cli/parse_util.h"
#include "renderings/frame_sequence.h"
#include "sim/trace_recorder.h"

namespace susano::cli {

namespace {

class MatchRenderer : public sim::MatchObserver {
 public:
  MatchRenderer(const std::string& directory, render::ImageSize size, const FieldGeometry& field,
                int every)
      : frames_(directory, size, field, every) {}

  void on_tick(const sim::MatchTick& tick) override {
    sim::make_trace_frame(tick, frame_);
    frames_.add(frame_);  // throws RenderError when a file cannot be written
  }

 private:
  render::FrameSequenceRenderer frames_;
  TraceFrame frame_;
};

}  // namespace

std::unique_ptr<sim::MatchObserver> make_match_renderer(const std::string& directory, int every,
                                                        const std::string& size,
                                                        const FieldGeometry& field) {
  const auto [width, height] = parse_size(size, "--render-size");
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw std::runtime_error("cannot create the directory " + directory + ": " + error.message());
  }
  return std::make_unique<MatchRenderer>(directory, render::ImageSize{width, height}, field, every);
}

}  // namespace susano::cli
