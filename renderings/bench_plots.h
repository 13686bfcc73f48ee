// The benchmark's charts, drawn off-screen like the frames: win rates with their confidence
// intervals, goals for and against, and a heat map of ball positions on the field. It takes
// plain numbers, so it knows nothing of matches or statistics.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "renderings/image.h"

namespace susano::render {

/// One bar with an interval, all in [0, 1] (a win rate and its Wilson interval).
struct IntervalBar {
  std::string label;
  double value = 0.0;
  double low = 0.0;
  double high = 0.0;
};

/// Two bars side by side (goals for and against per match) [any unit, >= 0].
struct PairedBar {
  std::string label;
  double first = 0.0;
  double second = 0.0;
};

/// Counts on a grid over the field, row-major from (-x, -y); the left half is the AI's own.
struct HeatGrid {
  std::string title;
  int columns = 0;
  int rows = 0;
  std::vector<double> values;  // columns x rows, >= 0
  double field_length = 9.0;   // [m] along the columns
  double field_width = 6.0;    // [m] along the rows
};

struct PlotOptions {
  ImageSize size{960, 600};    // [px]
  int supersample = 2;         // anti-aliasing samples per axis
  std::string font_directory;  // empty: Debian's fonts-dejavu-core path
};

/// Owns an OpenGL context and a glyph atlas; one per thread. Each image stays valid until the
/// next call.
class PlotRenderer {
 public:
  /// Throws RenderError when OSMesa or the font is not available.
  explicit PlotRenderer(PlotOptions options = {});
  ~PlotRenderer();
  PlotRenderer(const PlotRenderer&) = delete;
  PlotRenderer& operator=(const PlotRenderer&) = delete;

  /// Bars on a 0-100% axis, each with its interval as a whisker.
  const Image& interval_bars(const std::string& title, std::span<const IntervalBar> bars);
  /// Pairs of bars on an axis from 0 to a round number above the largest, with a legend.
  const Image& paired_bars(const std::string& title, const std::string& first_name,
                           const std::string& second_name, std::span<const PairedBar> bars);
  /// The grid on the field outline, from dark (none) to bright (the largest count).
  const Image& heat_map(const HeatGrid& grid);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace susano::render
