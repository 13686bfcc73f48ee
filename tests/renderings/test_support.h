// Shared helpers of the renderings tests: known states and pixel checks.
#pragma once

#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "common/field_geometry.h"
#include "common/trace.h"
#include "renderings/image.h"
#include "renderings/layout.h"

namespace susano::render::testing {

/// The pixel under field point (x, y) [m].
inline std::pair<int, int> pixel_at(const FrameLayout& layout, double x, double y) {
  const GlVec2 p = layout.to_pixel(x, y);
  return {static_cast<int>(p.x), static_cast<int>(p.y)};
}

inline Color pixel(const Image& image, const FrameLayout& layout, double x, double y) {
  const auto [px, py] = pixel_at(layout, x, y);
  if (px < 0 || py < 0 || px >= image.width || py >= image.height) {
    ADD_FAILURE() << "(" << x << ", " << y << ") is outside the image";
    return {};
  }
  return image.pixel(px, py);
}

inline std::string describe(Color c) {
  return "rgba(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) +
         ", " + std::to_string(c.a) + ")";
}

inline bool near(Color a, Color b, int tolerance) {
  auto close = [&](int x, int y) { return std::abs(x - y) <= tolerance; };
  return close(a.r, b.r) && close(a.g, b.g) && close(a.b, b.b) && close(a.a, b.a);
}
inline bool is_white(Color c) {
  return c.r >= 245 && c.g >= 245 && c.b >= 245;
}
inline bool is_blue(Color c) {
  return c.b >= 180 && c.b >= c.r + 100 && c.b >= c.g + 60;
}
inline bool is_yellow(Color c) {
  return c.r >= 200 && c.g >= 170 && c.b <= 80;
}
inline bool is_orange(Color c) {
  return c.r >= 230 && c.g >= 90 && c.g <= 170 && c.b <= 60;
}

/// A scratch directory removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("susano_render_test_" + std::to_string(::getpid()) + "_" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string path() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// A Division B state with one robot of each team, id 0 (its digit leaves the centre free),
/// a blue robot 3, a ball on the ground and nothing else near the probe points.
inline TraceFrame pixel_probe_frame() {
  TraceFrame f;
  f.t = 12.5;
  f.ball = TraceBall{0.8, 1.2, 0.0, 1.0, 0.0, 0.0};
  f.robots.push_back({TeamColor::kBlue, 0, -1.5, 1.0, 0.3, 0, 0, 0, false});
  f.robots.push_back({TeamColor::kYellow, 0, 1.5, -1.0, 2.0, 0, 0, 0, false});
  f.robots.push_back({TeamColor::kBlue, 3, -3.0, -1.5, 0.0, 0, 0, 0, true});
  f.referee.stage = "NORMAL_FIRST_HALF";
  f.referee.command = "NORMAL_START";
  f.referee.blue_score = 1;
  f.referee.yellow_score = 0;
  return f;
}

}  // namespace susano::render::testing
