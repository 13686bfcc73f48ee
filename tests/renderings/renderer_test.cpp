// The renderer: pixels of known states, a golden image, determinism, and inputs left alone.
//
// The golden image is tests/renderings/golden/frame_320x240.png. After an intended change of the
// drawing, regenerate it with
//   SUSANO_UPDATE_GOLDEN=1 build/bin/renderings_tests --gtest_filter='Renderer.GoldenImage'
// look at it, and commit it.
#include <cstdlib>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "common/geometry.h"
#include "renderings/png_io.h"
#include "renderings/renderer.h"
#include "renderings/sample_scene.h"
#include "renderings/style.h"
#include "renderings/text.h"
#include "test_support.h"

namespace susano::render {
namespace {

using testing::describe;
using testing::is_blue;
using testing::is_orange;
using testing::is_white;
using testing::is_yellow;
using testing::near;
using testing::pixel;
using testing::pixel_at;

constexpr double kMinGoldenPsnr = 40.0;  // [dB]
constexpr ImageSize kGoldenSize{320, 240};

std::string golden_path() {
  return std::string(SUSANO_SOURCE_DIR) + "/tests/renderings/golden/frame_320x240.png";
}

// One renderer for the tests that use the default options: creating a context costs time.
Renderer& default_renderer() {
  static Renderer renderer;
  return renderer;
}

// A Division B scene with every kind of drawing: a chipped ball with its shadow, a trail,
// robots of both teams, a ball placement target and both teams' annotations.
TraceFrame golden_frame() {
  TraceFrame f = testing::pixel_probe_frame();
  f.ball = TraceBall{1.0, 0.5, 0.35, 2.0, -1.0, 1.5};
  f.robots.push_back({TeamColor::kYellow, 4, 3.6, 0.2, 3.0, 0, 0, 0, false});
  f.robots.push_back({TeamColor::kYellow, 11, 2.0, 2.0, -2.0, 0, 0, 0, false});
  f.referee.command = "BALL_PLACEMENT_YELLOW";
  f.referee.designated_position = Vec2(-2.0, -2.0);
  f.referee.stage_time_left = 187.0;
  f.blue_annotations.strategy = "PassShoot";
  f.blue_annotations.possession = "friend";
  f.blue_annotations.robots = {{0, "SendPass", "Pass_kick", Vec2(-1.0, 1.5)}};
  f.blue_annotations.pass_line = std::pair{Vec2(-1.4, 1.0), Vec2(-3.0, -1.4)};
  f.yellow_annotations.strategy = "Man2Man";
  f.yellow_annotations.intercept_point = Vec2(2.4, -0.4);
  return f;
}

std::vector<TrailPoint> golden_trail() {
  std::vector<TrailPoint> trail;
  for (int i = 0; i < 40; ++i)
    trail.push_back({12.5 - (39 - i) * 0.015, 0.4 + i * 0.015, 0.8 - i * 0.0075});
  return trail;
}

TEST(Renderer, PointOnTheCarpetHasTheCarpetColour) {
  const FieldGeometry field = FieldGeometry::division_b();
  const Image& image = default_renderer().render(testing::pixel_probe_frame(), field);
  const FrameLayout layout = make_layout(image.size(), field);
  EXPECT_EQ(pixel(image, layout, -2.5, 2.2), style::kCarpet)
      << describe(pixel(image, layout, -2.5, 2.2));
  // The boundary between touch line and wall is carpet too.
  EXPECT_EQ(pixel(image, layout, 2.0, field.half_width() + 0.15), style::kCarpet);
  // Outside the walls (the margin at the bottom of the image) is the surround.
  EXPECT_EQ(image.pixel(image.width / 2, image.height - 2), style::kBackground);
}

TEST(Renderer, PointOnAFieldLineIsWhite) {
  const FieldGeometry field = FieldGeometry::division_b();
  const Image& image = default_renderer().render(testing::pixel_probe_frame(), field);
  const FrameLayout layout = make_layout(image.size(), field);
  for (auto [x, y] : {std::pair{0.0, -2.0},                        // halfway line
                      std::pair{2.0, -field.half_width()},         // touch line
                      std::pair{-field.half_length(), 2.0},        // goal line
                      std::pair{0.0, field.center_circle_radius},  // centre circle
                      std::pair{field.half_length() - field.defense_area_depth, 0.5}}) {
    EXPECT_TRUE(is_white(pixel(image, layout, x, y)))
        << "(" << x << ", " << y << "): " << describe(pixel(image, layout, x, y));
  }
}

TEST(Renderer, RobotsHaveTheirTeamColour) {
  const FieldGeometry field = FieldGeometry::division_b();
  const Image& image = default_renderer().render(testing::pixel_probe_frame(), field);
  const FrameLayout layout = make_layout(image.size(), field);
  // The centre of robot 0 (the digit 0 is hollow there).
  EXPECT_TRUE(is_blue(pixel(image, layout, -1.5, 1.0)))
      << describe(pixel(image, layout, -1.5, 1.0));
  EXPECT_TRUE(is_yellow(pixel(image, layout, 1.5, -1.0)))
      << describe(pixel(image, layout, 1.5, -1.0));
  // Robot 3 faces +x: behind its centre and beside its digit the body is blue.
  EXPECT_TRUE(is_blue(pixel(image, layout, -3.06, -1.5)))
      << describe(pixel(image, layout, -3.06, -1.5));
  EXPECT_TRUE(is_blue(pixel(image, layout, -3.0, -1.44)))
      << describe(pixel(image, layout, -3.0, -1.44));
  // Its flat front: the dribbler bar (touching the ball: contact colour) is at 0.075 - half
  // its width; beyond the flat front (but inside the circle) is carpet.
  EXPECT_TRUE(near(pixel(image, layout, -3.0 + 0.069, -1.5), style::kDribblerContact, 40))
      << describe(pixel(image, layout, -3.0 + 0.069, -1.5));
  EXPECT_EQ(pixel(image, layout, -3.0 + 0.087, -1.5), style::kCarpet)
      << describe(pixel(image, layout, -3.0 + 0.087, -1.5));
}

TEST(Renderer, BallCentreIsOrange) {
  const FieldGeometry field = FieldGeometry::division_b();
  const Image& image = default_renderer().render(testing::pixel_probe_frame(), field);
  const FrameLayout layout = make_layout(image.size(), field);
  EXPECT_TRUE(is_orange(pixel(image, layout, 0.8, 1.2)))
      << describe(pixel(image, layout, 0.8, 1.2));
}

TEST(Renderer, ChippedBallCastsAShadowOffsetByItsHeight) {
  const FieldGeometry field = FieldGeometry::division_b();
  TraceFrame frame = testing::pixel_probe_frame();
  frame.ball->z = 0.5;
  const Image& image = default_renderer().render(frame, field);
  const FrameLayout layout = make_layout(image.size(), field);
  const double offset = 0.5 * style::kShadowOffsetPerHeight;
  const Color shadow = pixel(image, layout, 0.8 + offset, 1.2 - offset);
  EXPECT_LT(shadow.g, style::kCarpet.g - 20) << describe(shadow);
  EXPECT_TRUE(is_orange(pixel(image, layout, 0.8, 1.2)));
  frame.ball->z = 0.0;
  const Image& grounded = default_renderer().render(frame, field);
  EXPECT_EQ(pixel(grounded, layout, 0.8 + offset, 1.2 - offset), style::kCarpet);
}

TEST(Renderer, HeaderShowsText) {
  const FieldGeometry field = FieldGeometry::division_b();
  const Image& image = default_renderer().render(testing::pixel_probe_frame(), field);
  const FrameLayout layout = make_layout(image.size(), field);
  // Count pixels that are not the header's background in its left, middle and right thirds
  // (time; score; command).
  for (int third = 0; third < 3; ++third) {
    int ink = 0;
    for (int y = 0; y < static_cast<int>(layout.header_height); ++y) {
      for (int x = third * image.width / 3; x < (third + 1) * image.width / 3; ++x) {
        if (!near(image.pixel(x, y), style::kHeader, 30)) ++ink;
      }
    }
    EXPECT_GT(ink, 300) << "third " << third;
  }
  // The header's corner stays background.
  EXPECT_EQ(image.pixel(image.width / 2, 1), style::kHeader);
}

TEST(Renderer, AnnotationsAreDrawnOnlyWhenAsked) {
  const FieldGeometry field = FieldGeometry::division_b();
  TraceFrame frame = testing::pixel_probe_frame();
  frame.blue_annotations.pass_line = std::pair{Vec2(-2.0, 2.0), Vec2(2.0, 2.0)};
  frame.yellow_annotations.intercept_point = Vec2(2.0, -2.0);
  const Image with = default_renderer().render(frame, field);
  RenderOptions options;
  options.annotations = false;
  Renderer plain(options);
  const Image& without = plain.render(frame, field);
  const FrameLayout layout = make_layout(with.size(), field);
  const Color on_line = pixel(with, layout, 0.0 - 0.7, 2.0);
  EXPECT_TRUE(near(on_line, style::kBlueLight, 30)) << describe(on_line);
  EXPECT_EQ(pixel(without, layout, -0.7, 2.0), style::kCarpet);
  // The intercept ring passes through its radius.
  EXPECT_NE(pixel(with, layout, 2.0 + style::kInterceptRadius, -2.0), style::kCarpet);
  EXPECT_EQ(pixel(without, layout, 2.0 + style::kInterceptRadius, -2.0), style::kCarpet);
}

TEST(Renderer, TrailFollowsTheBall) {
  const FieldGeometry field = FieldGeometry::division_b();
  const TraceFrame frame = testing::pixel_probe_frame();
  std::vector<TrailPoint> trail;
  for (int i = 0; i < 60; ++i) trail.push_back({frame.t - (59 - i) * 0.015, 0.2 + i * 0.01, 1.2});
  const Image& image = default_renderer().render(frame, field, trail);
  const FrameLayout layout = make_layout(image.size(), field);
  const Color c = pixel(image, layout, 0.6, 1.2);  // recent part of the trail
  EXPECT_GT(c.r, style::kCarpet.r + 100) << describe(c);
  // Points older than a second are not drawn.
  trail.insert(trail.begin(), TrailPoint{frame.t - 5.0, -2.0, 1.2});
  EXPECT_EQ(pixel(default_renderer().render(frame, field, trail), layout, -1.0, 1.2),
            style::kCarpet);
}

TEST(Renderer, GoldenImage) {
  RenderOptions options;
  options.size = kGoldenSize;
  Renderer renderer(options);
  const Image& image = renderer.render(golden_frame(), FieldGeometry::division_b(), golden_trail());
  if (std::getenv("SUSANO_UPDATE_GOLDEN") != nullptr) {
    write_png(golden_path(), image, PngCompression::kSmall);
    GTEST_SKIP() << "wrote " << golden_path();
  }
  const Image golden = read_png(golden_path());
  const double db = psnr(image, golden);
  if (db < kMinGoldenPsnr) {
    const std::string actual =
        (std::filesystem::temp_directory_path() / "susano_golden_actual.png").string();
    write_png(actual, image);
    ADD_FAILURE() << "PSNR " << db << " dB against " << golden_path() << " (the image drawn is "
                  << actual << ")";
  }
}

TEST(Renderer, IsDeterministic) {
  const FieldGeometry field = FieldGeometry::division_a();
  const TraceFrame frame = sample_frame_11v11();
  const std::vector<TrailPoint> trail = sample_trail_11v11();
  const Image first = default_renderer().render(frame, field, trail);
  default_renderer().render(testing::pixel_probe_frame(), FieldGeometry::division_b());
  const Image again = default_renderer().render(frame, field, trail);
  EXPECT_EQ(first, again);
  Renderer other;  // a fresh context and atlas
  EXPECT_EQ(first, other.render(frame, field, trail));
}

TEST(Renderer, RenderersInOneThreadKeepTheirOwnGlyphs) {
  // Each renderer owns a context; destroying one while another is current must not delete the
  // other's glyph atlas (both contexts number their first texture 1).
  const FieldGeometry field = FieldGeometry::division_b();
  const TraceFrame frame = testing::pixel_probe_frame();
  RenderOptions options;
  options.size = {320, 240};
  Renderer a(options);
  const Image before = a.render(frame, field);
  {
    Renderer b(options);
    b.render(frame, field);
    a.render(frame, field);  // a's context is current when b goes
  }
  EXPECT_EQ(a.render(frame, field), before);
}

TEST(Renderer, LeavesItsInputsAlone) {
  const FieldGeometry field = FieldGeometry::division_a();
  const TraceFrame frame = sample_frame_11v11();
  const std::vector<TrailPoint> trail = sample_trail_11v11();
  const std::string before = to_json_line(frame, &field);
  const TraceFrame copy = frame;
  const FieldGeometry field_copy = field;
  const std::vector<TrailPoint> trail_copy = trail;
  default_renderer().render(copy, field_copy, trail_copy);
  EXPECT_EQ(to_json_line(copy, &field_copy), before);
  ASSERT_EQ(trail_copy.size(), trail.size());
  for (std::size_t i = 0; i < trail.size(); ++i) EXPECT_EQ(trail_copy[i].x, trail[i].x);
}

TEST(Renderer, SurvivesWildInputs) {
  const FieldGeometry field = FieldGeometry::division_b();
  TraceFrame frame = testing::pixel_probe_frame();
  frame.robots.push_back({TeamColor::kBlue, 5, 1e300, -1e300, 0.0, 0, 0, 0, false});
  frame.robots.push_back(
      {TeamColor::kBlue, 6, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, false});
  frame.ball->z = -3.0;  // below the carpet: drawn as if on it
  frame.referee.stage.clear();
  frame.referee.command.clear();
  frame.blue_annotations.strategy = std::string("\xff\xfe broken UTF-8 \xe2\x82", 18);
  frame.blue_annotations.robots = {{9, "Ghost", "", Vec2(1e9, 0.0)}};
  const Image& image = default_renderer().render(frame, field);
  const FrameLayout layout = make_layout(image.size(), field);
  EXPECT_EQ(pixel(image, layout, -2.5, 2.2), style::kCarpet);
  EXPECT_TRUE(is_orange(pixel(image, layout, 0.8, 1.2)));
}

TEST(Renderer, RendersEveryImageSizeAndSupersampling) {
  const FieldGeometry field = FieldGeometry::division_b();
  for (int s = 1; s <= 4; ++s) {
    RenderOptions options;
    options.size = {200, 150};
    options.supersample = s;
    Renderer renderer(options);
    EXPECT_EQ(renderer.supersample(), s);
    const Image& image = renderer.render(testing::pixel_probe_frame(), field);
    ASSERT_EQ(image.size(), options.size);
    EXPECT_EQ(pixel(image, make_layout(image.size(), field), -2.5, 2.2), style::kCarpet);
  }
}

TEST(Renderer, MissingFontIsAClearError) {
  RenderOptions options;
  options.font_directory = "/nonexistent/fonts";
  try {
    Renderer renderer(options);
    FAIL();
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent/fonts/DejaVuSans.ttf"), std::string::npos) << what;
    EXPECT_NE(what.find("fonts-dejavu-core"), std::string::npos) << what;
  }
}

TEST(TextRenderer, AtlasOverflowIsReportedAndReset) {
  constexpr int kSupersample = 4;
  TextRenderer text(find_fonts(), kSupersample);
  DrawList list(kSupersample);
  std::string many;
  for (char c = 'A'; c <= 'Z'; ++c) many += c;
  for (char c = 'a'; c <= 'z'; ++c) many += c;
  const float width = text.draw(list, many, {0, 0}, 500.0f, style::kLine);  // huge glyphs
  EXPECT_GT(width, 0.0f);
  EXPECT_TRUE(text.overflowed());
  text.reset();
  EXPECT_FALSE(text.overflowed());
  EXPECT_GT(text.measure("Susano", 12.0f), text.measure("Sus", 12.0f));
  EXPECT_GT(text.measure("Susano", 12.0f, FontFace::kBold), 0.0f);
}

}  // namespace
}  // namespace susano::render
