// Frame sequences on disk, contact sheets and videos.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "renderings/contact_sheet.h"
#include "renderings/frame_sequence.h"
#include "renderings/png_io.h"
#include "renderings/video.h"
#include "test_support.h"

namespace susano::render {
namespace {

using testing::TempDir;

constexpr ImageSize kSmall{160, 120};

// `n` frames 15 ms apart with the ball rolling along x.
std::vector<TraceFrame> rolling_frames(int n) {
  std::vector<TraceFrame> frames;
  for (int i = 0; i < n; ++i) {
    TraceFrame f = testing::pixel_probe_frame();
    f.t = i * 0.015;
    f.ball->x = -1.0 + i * 0.05;
    frames.push_back(f);
  }
  return frames;
}

TEST(FrameSequence, WritesEveryNthFrameNumberedFromZero) {
  TempDir dir("sequence");
  const std::string out = dir.file("frames/nested");  // created on demand
  FrameSequenceRenderer sequence(out, kSmall, FieldGeometry::division_b(), 3);
  for (const TraceFrame& f : rolling_frames(7)) sequence.add(f);
  ASSERT_EQ(sequence.frames_written(), 3u);  // frames 0, 3, 6
  EXPECT_EQ(sequence.paths()[2], out + "/frame_000002.png");
  EXPECT_DOUBLE_EQ(sequence.times()[1], 3 * 0.015);
  for (const std::string& p : sequence.paths()) EXPECT_EQ(read_png(p).size(), kSmall);
  EXPECT_FALSE(std::filesystem::exists(out + "/frame_000003.png"));
  EXPECT_EQ(frame_path("d", 42), "d/frame_000042.png");
}

TEST(FrameSequence, TimeWindowKeepsTheTrailFromBefore) {
  TempDir dir("window");
  FrameSequenceOptions options;
  options.render.size = {640, 480};
  options.from = 0.2;
  options.to = 0.25;
  FrameSequenceRenderer sequence(dir.path(), options, FieldGeometry::division_b());
  const std::vector<TraceFrame> frames = rolling_frames(30);
  for (const TraceFrame& f : frames) sequence.add(f);
  ASSERT_EQ(sequence.frames_written(), 3u);  // t = 0.21, 0.225 and 0.24
  EXPECT_GE(sequence.times().front(), 0.2);
  EXPECT_LE(sequence.times().back(), 0.25);
  // The first frame drawn shows the trail of the ball before `from`.
  const Image first = read_png(sequence.paths()[0]);
  const FrameLayout layout = make_layout(first.size(), FieldGeometry::division_b());
  const Color trail = testing::pixel(first, layout, -0.6, 1.2);
  EXPECT_GT(trail.r, style::kCarpet.r + 60) << testing::describe(trail);
}

TEST(FrameSequence, RejectsBadArguments) {
  TempDir dir("bad");
  EXPECT_THROW(FrameSequenceRenderer(dir.path(), kSmall, FieldGeometry::division_b(), 0),
               RenderError);
  std::ofstream(dir.file("a_file")) << "x";
  EXPECT_THROW(FrameSequenceRenderer(dir.file("a_file"), kSmall, FieldGeometry::division_b()),
               RenderError);
}

TEST(ContactSheet, EvenlySpacedIncludesTheEnds) {
  EXPECT_EQ(evenly_spaced(10, 4), (std::vector<std::size_t>{0, 3, 6, 9}));
  EXPECT_EQ(evenly_spaced(3, 5), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(evenly_spaced(100, 1), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(evenly_spaced(0, 4).empty());
  const auto picks = evenly_spaced(1000, 16);
  EXPECT_EQ(picks.front(), 0u);
  EXPECT_EQ(picks.back(), 999u);
  for (std::size_t i = 1; i < picks.size(); ++i) EXPECT_GT(picks[i], picks[i - 1]);
}

TEST(ContactSheet, GridOfThumbnails) {
  TempDir dir("sheet");
  FrameSequenceRenderer sequence(dir.path(), kSmall, FieldGeometry::division_b());
  for (const TraceFrame& f : rolling_frames(10)) sequence.add(f);
  ContactSheetOptions options;
  options.columns = 3;
  options.count = 5;
  options.thumbnail_width = 80;
  options.gap = 2;
  const Image sheet = make_contact_sheet(sequence.paths(), options);
  EXPECT_EQ(sheet.width, 3 * (80 + 2) + 2);
  EXPECT_EQ(sheet.height, 2 * (60 + 2) + 2);
  EXPECT_EQ(sheet.pixel(0, 0), options.background);
  EXPECT_NE(sheet.pixel(2 + 40, 2 + 30), options.background);  // inside the first thumbnail
  EXPECT_EQ(sheet.pixel(sheet.width - 10, sheet.height - 10),
            options.background);  // 6th cell empty
  write_contact_sheet(sequence.paths(), dir.file("sheet.png"), options);
  EXPECT_EQ(read_png(dir.file("sheet.png")), sheet);
  EXPECT_THROW(make_contact_sheet({}, options), RenderError);
  const std::vector<std::string> missing = {dir.file("missing.png")};
  EXPECT_THROW(make_contact_sheet(missing, options), RenderError);
}

TEST(Video, FormatFromTheExtensionAndFramesPerSecond) {
  EXPECT_EQ(video_format_for("a/b.mp4"), VideoFormat::kMp4);
  EXPECT_EQ(video_format_for("B.GIF"), VideoFormat::kGif);
  EXPECT_FALSE(video_format_for("c.avi"));
  EXPECT_FALSE(video_format_for("mp4"));
  EXPECT_NEAR(frames_per_second({0.0, 0.015, 0.03, 0.045}), 1.0 / 0.015, 1e-9);
  EXPECT_EQ(frames_per_second({1.0}), 30.0);
  EXPECT_EQ(frames_per_second({1.0, 1.0}), 30.0);
  EXPECT_EQ(frames_per_second({0.0, 1e-6}), 120.0);
}

TEST(Video, AssemblesMp4AndGifWithFfmpeg) {
  if (!find_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  TempDir dir("video");
  FrameSequenceRenderer sequence(dir.path(), kSmall, FieldGeometry::division_b());
  for (const TraceFrame& f : rolling_frames(6)) sequence.add(f);
  const double fps = frames_per_second(sequence.times());
  assemble_video(dir.path(), sequence.frames_written(), fps, dir.file("run.mp4"));
  assemble_video(dir.path(), sequence.frames_written(), fps, dir.file("run.gif"));
  EXPECT_GT(std::filesystem::file_size(dir.file("run.mp4")), 0u);
  EXPECT_GT(std::filesystem::file_size(dir.file("run.gif")), 0u);
  EXPECT_THROW(assemble_video(dir.path(), 3, fps, dir.file("run.avi")), RenderError);
  try {
    assemble_video(dir.file("nowhere"), 3, fps, dir.file("fail.mp4"));
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg exited with status"), std::string::npos)
        << e.what();
  }
}

TEST(Video, SaysSoWhenFfmpegIsMissing) {
  TempDir dir("noffmpeg");
  const char* old = std::getenv("PATH");
  const std::string saved = old != nullptr ? old : "";
  setenv("PATH", dir.path().c_str(), 1);
  EXPECT_FALSE(find_ffmpeg());
  try {
    assemble_video(dir.path(), 1, 30.0, dir.file("x.mp4"));
    ADD_FAILURE();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg is not installed"), std::string::npos) << e.what();
  }
  setenv("PATH", saved.c_str(), 1);
}

}  // namespace
}  // namespace susano::render
