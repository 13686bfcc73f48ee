// `susano render` as a user runs it: exit codes (0 done, 2 bad arguments, 1 unreadable input or
// missing ffmpeg) and messages that name the argument, the file and the line.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/trace.h"

namespace susano {
namespace {

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("susano_cli_render_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    write_trace(file("trace.jsonl"), 30);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  static void write_trace(const std::string& path, int lines) {
    TraceWriter writer(path, FieldGeometry::division_b());
    for (int i = 0; i < lines; ++i) {
      TraceFrame f;
      f.t = i * 0.015;
      f.ball = TraceBall{-1.0 + 0.05 * i, 0.5, 0.0, 3.0, 0.0, 0.0};
      f.robots.push_back({TeamColor::kBlue, 1, -2.0, 0.0, 0.0, 0, 0, 0, false});
      f.robots.push_back({TeamColor::kYellow, 2, 2.0, 0.0, 3.1, 0, 0, 0, false});
      f.referee.stage = "NORMAL_FIRST_HALF";
      f.referee.command = "FORCE_START";
      writer.write(f);
    }
  }

  // Runs `prefix susano args` through the shell, capturing its output.
  Result run(const std::string& args, const std::string& prefix = "") const {
    const std::string out = file("output.txt");
    const std::string command = prefix + " '" + SUSANO_EXE + "' " + args + " > '" + out + "' 2>&1";
    const int status = std::system(command.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(out);
    r.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return r;
  }

  std::filesystem::path dir_;
};

TEST_F(RenderCommand, DrawsFramesAndAContactSheet) {
  const Result r = run("render '" + file("trace.jsonl") + "' --out '" + file("frames") +
                       "' --every 10 --size 320x240 --sheet '" + file("sheet.png") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(file("frames/frame_000000.png")));
  EXPECT_TRUE(std::filesystem::exists(file("frames/frame_000002.png")));
  EXPECT_FALSE(std::filesystem::exists(file("frames/frame_000003.png")));
  EXPECT_TRUE(std::filesystem::exists(file("sheet.png")));
  EXPECT_NE(r.output.find("3 frames"), std::string::npos) << r.output;
}

TEST_F(RenderCommand, BadArgumentsExitWithTwoAndNameTheArgument) {
  const std::string input = "render '" + file("trace.jsonl") + "' --out '" + file("f") + "' ";
  for (const auto& [args, name] :
       {std::pair{input + "--size 12x960", "--size"}, std::pair{input + "--size big", "--size"},
        std::pair{input + "--every 0", "--every"}, std::pair{input + "--from 5 --to 2", "--from"},
        std::pair{input + "--video clip.avi", "--video"},
        std::pair{input + "--division C", "--division"},
        std::pair{input + "--supersample 9", "--supersample"},
        std::pair{std::string("render '") + file("trace.jsonl") + "'", "--out"}}) {
    const Result r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(name), std::string::npos) << args << "\n" << r.output;
  }
}

TEST_F(RenderCommand, UnreadableInputExitsWithOneNamingFileAndLine) {
  Result r = run("render '" + file("missing.jsonl") + "' --out '" + file("f") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("missing.jsonl"), std::string::npos) << r.output;

  std::ifstream in(file("trace.jsonl"));
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  second.replace(second.find("\"x\":-2.0"), 8, "\"x\":\"left\"");
  std::ofstream(file("bad.jsonl")) << first << "\n" << second << "\n";
  r = run("render '" + file("bad.jsonl") + "' --out '" + file("f") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("bad.jsonl:2: robots[0].x"), std::string::npos) << r.output;

  r = run("render '" + file("trace.jsonl") + "' --out '" + file("f") + "' --from 100");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no frames between --from and --to"), std::string::npos) << r.output;
}

TEST_F(RenderCommand, MissingFfmpegIsAClearFailure) {
  // A PATH without ffmpeg (the shell itself is started by absolute path).
  const Result r = run("render '" + file("trace.jsonl") + "' --out '" + file("f") + "' --video '" +
                           file("clip.mp4") + "'",
                       "PATH='" + dir_.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("ffmpeg is not installed"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(file("f/frame_000000.png")));
}

TEST_F(RenderCommand, MakesAVideoWhenFfmpegIsInstalled) {
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg";
  const Result r = run("render '" + file("trace.jsonl") + "' --out '" + file("f") +
                       "' --size 160x120 --video '" + file("clip.mp4") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(std::filesystem::file_size(file("clip.mp4")), 0u);
}

}  // namespace
}  // namespace susano
