// Images, PNG files, sizes, PSNR, layout and the ball trail.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "renderings/ball_trail.h"
#include "renderings/image.h"
#include "renderings/layout.h"
#include "renderings/png_io.h"
#include "test_support.h"

namespace susano::render {
namespace {

using testing::TempDir;

TEST(ImageSize, ParsesWidthByHeight) {
  EXPECT_EQ(parse_image_size("1280x960"), (ImageSize{1280, 960}));
  EXPECT_EQ(parse_image_size("320X240"), (ImageSize{320, 240}));
  EXPECT_FALSE(parse_image_size("1280"));
  EXPECT_FALSE(parse_image_size("1280x"));
  EXPECT_FALSE(parse_image_size("x960"));
  EXPECT_FALSE(parse_image_size("-5x960"));
  EXPECT_FALSE(parse_image_size("12.5x960"));
  EXPECT_FALSE(parse_image_size("10x10"));       // too small to show a field
  EXPECT_FALSE(parse_image_size("100000x960"));  // too large
  EXPECT_FALSE(parse_image_size("99999999999999999999x960"));
}

TEST(Png, RoundTripIsExact) {
  TempDir dir("png");
  Image image(7, 5, {10, 20, 30, 255});
  image.set_pixel(3, 2, {255, 0, 128, 40});
  write_png(dir.file("a.png"), image);
  EXPECT_EQ(read_png(dir.file("a.png")), image);
  write_png(dir.file("b.png"), image, PngCompression::kSmall);
  EXPECT_EQ(read_png(dir.file("b.png")), image);
}

TEST(Png, ErrorsNameTheFile) {
  TempDir dir("png_errors");
  try {
    write_png(dir.file("missing/dir/a.png"), Image(4, 4));
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/dir/a.png"), std::string::npos) << e.what();
  }
  std::ofstream(dir.file("not.png")) << "this is not a PNG file";
  try {
    read_png(dir.file("not.png"));
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("not.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_png(dir.file("absent.png")), RenderError);
  EXPECT_THROW(write_png(dir.file("empty.png"), Image()), RenderError);
}

TEST(Image, PsnrOfIdenticalAndDifferentImages) {
  Image a(16, 16, {100, 100, 100, 255});
  EXPECT_TRUE(std::isinf(psnr(a, a)));
  Image b = a;
  b.set_pixel(0, 0, {110, 100, 100, 255});
  // One channel of one pixel off by 10: MSE = 100 / (16*16*3).
  EXPECT_NEAR(psnr(a, b), 10.0 * std::log10(255.0 * 255.0 * 768.0 / 100.0), 1e-9);
  EXPECT_THROW(psnr(a, Image(8, 8)), RenderError);
}

TEST(Image, ResizeAreaAveragesAndBlitClips) {
  Image a(4, 2, {0, 0, 0, 255});
  a.set_pixel(0, 0, {200, 200, 200, 255});
  a.set_pixel(1, 0, {100, 100, 100, 255});
  const Image small = resize_area(a, {2, 1});
  EXPECT_EQ(small.pixel(0, 0), (Color{75, 75, 75, 255}));
  EXPECT_EQ(small.pixel(1, 0), (Color{0, 0, 0, 255}));
  Image target(3, 3, {1, 2, 3, 255});
  blit(a, target, 2, -1);  // only a's column 0, row 1 lands inside
  EXPECT_EQ(target.pixel(2, 0), (Color{0, 0, 0, 255}));
  EXPECT_EQ(target.pixel(1, 0), (Color{1, 2, 3, 255}));
}

TEST(Layout, FieldIsLandscapeWithItsAspectRatioBelowTheHeader) {
  for (const FieldGeometry& field : {FieldGeometry::division_a(), FieldGeometry::division_b()}) {
    for (const ImageSize size :
         {ImageSize{1280, 960}, ImageSize{320, 240}, ImageSize{1920, 1080}, ImageSize{600, 900}}) {
      const FrameLayout l = make_layout(size, field);
      const GlVec2 top_left = l.to_pixel(-l.view_half_length, l.view_half_width);
      const GlVec2 bottom_right = l.to_pixel(l.view_half_length, -l.view_half_width);
      const float w = bottom_right.x - top_left.x;
      const float h = bottom_right.y - top_left.y;
      EXPECT_GT(w, h);  // x along the long side, left to right
      EXPECT_NEAR(w / h, l.view_half_length / l.view_half_width, 1e-4);
      EXPECT_GE(top_left.x, 0.0f);
      EXPECT_GE(top_left.y, l.header_height);
      EXPECT_LE(bottom_right.x, size.width);
      EXPECT_LE(bottom_right.y, size.height);
      // +y is up in the image.
      EXPECT_LT(l.to_pixel(0, 1).y, l.to_pixel(0, 0).y);
    }
  }
}

TEST(BallTrail, KeepsTheLastSecondAndRestartsWhenTimeGoesBack) {
  BallTrail trail(1.0);
  TraceFrame f;
  for (int i = 0; i <= 100; ++i) {
    f.t = i * 0.02;
    f.ball = TraceBall{i * 0.01, 0, 0, 0, 0, 0};
    trail.add(f);
  }
  ASSERT_FALSE(trail.points().empty());
  EXPECT_GE(trail.points().front().t, f.t - 1.0);
  EXPECT_EQ(trail.points().back().t, f.t);
  EXPECT_EQ(trail.points().size(), 51u);
  f.ball.reset();  // a frame without a ball adds nothing
  f.t += 0.02;
  trail.add(f);
  EXPECT_EQ(trail.points().back().t, 2.0);
  f.t = 0.5;  // a new trace
  f.ball = TraceBall{};
  trail.add(f);
  EXPECT_EQ(trail.points().size(), 1u);
}

}  // namespace
}  // namespace susano::render
