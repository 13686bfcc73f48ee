// Frame sources: a trace or an SSL log file behind one interface, chosen by the file's bytes, and
// clear errors for directories and compressed files.
#include "renderings/frame_source.h"

#include <fstream>

#include <gtest/gtest.h>

#include "common/field_geometry_proto.h"
#include "common/ssl_log.h"
#include "messages_robocup_ssl_wrapper.pb.h"
#include "renderings/image.h"
#include "test_support.h"

namespace susano::render {
namespace {

using testing::TempDir;

TEST(FrameSource, ATraceIsReadAsATraceWithItsField) {
  TempDir dir("trace_source");
  {
    TraceWriter writer(dir.file("run.jsonl"), FieldGeometry::division_a());
    for (int i = 0; i < 3; ++i) {
      TraceFrame frame;
      frame.t = 0.015 * i;
      frame.ball = TraceBall{};
      writer.write(frame);
    }
  }
  const auto source = open_frame_source(dir.file("run.jsonl"));
  ASSERT_NE(dynamic_cast<TraceSource*>(source.get()), nullptr);
  TraceFrame frame;
  int frames = 0;
  while (source->next(frame)) ++frames;
  EXPECT_EQ(frames, 3);
  ASSERT_TRUE(source->field());
  EXPECT_EQ(source->field()->division, Division::kA);
  EXPECT_EQ(source->skipped_messages(), 0u);
}

TEST(FrameSource, AnSslLogIsReadAsALogAndCountsWhatItSkips) {
  TempDir dir("log_source");
  {
    SslLogWriter log(dir.file("game.log"));
    SSL_WrapperPacket geometry;
    *geometry.mutable_geometry() = to_geometry_data(FieldGeometry::division_b(), BallModelParams{});
    log.write(1, SslLogMessageType::kVision2014, geometry);
    log.write(2, SslLogMessageType::kVision2014, std::string_view("\xff\xff not a packet"));
    log.close();
  }
  const auto source = open_frame_source(dir.file("game.log"));
  ASSERT_NE(dynamic_cast<LogSource*>(source.get()), nullptr);
  TraceFrame frame;
  while (source->next(frame)) {
  }
  ASSERT_TRUE(source->field());
  EXPECT_EQ(source->field()->division, Division::kB);
  EXPECT_EQ(source->skipped_messages(), 1u);
}

TEST(FrameSource, DirectoriesAndCompressedFilesAreErrorsNamingThePath) {
  TempDir dir("bad_sources");
  try {
    open_frame_source(dir.path());
    FAIL() << "a directory was accepted";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  std::ofstream(dir.file("game.log.gz"), std::ios::binary) << "\x1f\x8b\x08 compressed";
  try {
    open_frame_source(dir.file("game.log.gz"));
    FAIL() << "a gzip file was accepted";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("gunzip"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("game.log.gz"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace susano::render
