// Frames per second of the renderer at 1280x960 for a realistic 11 v 11 Division A frame (both
// teams annotated, a ball trail), by anti-aliasing level, and with the PNG file written.
//
// llvmpipe renders on as many threads as LP_NUM_THREADS says (default: one per core). This
// program sets LP_NUM_THREADS=1 when it is not set, so that its figure is the one-core figure;
// run it with LP_NUM_THREADS=$(nproc) for the figure on every core.
//   render_benchmark [--example=FILE.png] [Google Benchmark flags]
// --example writes the frame it draws, at the default options, to FILE.png.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "renderings/png_io.h"
#include "renderings/renderer.h"
#include "renderings/sample_scene.h"

namespace susano::render {

constexpr const char* kThreadsVariable = "LP_NUM_THREADS";

namespace {

constexpr ImageSize kBenchmarkSize{1280, 960};

// Process CPU time [s]: llvmpipe's rasteriser threads count too.
double process_cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

void report(benchmark::State& state, double cpu_seconds, const Renderer& renderer) {
  const double frames = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["fps_cpu"] = cpu_seconds > 0.0 ? frames / cpu_seconds : 0.0;
  state.SetLabel("supersample " + std::to_string(renderer.supersample()) + ", llvmpipe threads " +
                 std::getenv(kThreadsVariable));
}

// One 11 v 11 frame drawn and read back into an image, at supersample state.range(0).
void BM_Render11v11(benchmark::State& state) {
  RenderOptions options;
  options.size = kBenchmarkSize;
  options.supersample = static_cast<int>(state.range(0));
  Renderer renderer(options);
  const TraceFrame frame = sample_frame_11v11();
  const std::vector<TrailPoint> trail = sample_trail_11v11();
  const FieldGeometry field = FieldGeometry::division_a();
  renderer.render(frame, field, trail);  // compiles llvmpipe's shaders, fills the glyph atlas
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    const Image& image = renderer.render(frame, field, trail);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  report(state, process_cpu_seconds() - cpu_start, renderer);
}
BENCHMARK(BM_Render11v11)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same at the default options with the PNG file written, as `susano render` does per frame.
void BM_Render11v11AndWritePng(benchmark::State& state) {
  Renderer renderer(RenderOptions{});
  const TraceFrame frame = sample_frame_11v11();
  const std::vector<TrailPoint> trail = sample_trail_11v11();
  const FieldGeometry field = FieldGeometry::division_a();
  const std::string path =
      (std::filesystem::temp_directory_path() / "susano_render_benchmark.png").string();
  renderer.render(frame, field, trail);
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) write_png(path, renderer.render(frame, field, trail));
  report(state, process_cpu_seconds() - cpu_start, renderer);
  std::filesystem::remove(path);
}
BENCHMARK(BM_Render11v11AndWritePng)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace susano::render

int main(int argc, char** argv) {
  // Before the first OpenGL context: llvmpipe reads the thread count once.
  setenv(susano::render::kThreadsVariable, "1", /*overwrite=*/0);
  std::vector<char*> args;
  std::string example;
  for (int i = 0; i < argc; ++i) {
    constexpr const char* kExampleFlag = "--example=";
    if (std::strncmp(argv[i], kExampleFlag, std::strlen(kExampleFlag)) == 0) {
      example = argv[i] + std::strlen(kExampleFlag);
    } else {
      args.push_back(argv[i]);
    }
  }
  if (!example.empty()) {
    try {
      susano::render::Renderer renderer;
      susano::render::write_png(
          example,
          renderer.render(susano::render::sample_frame_11v11(), susano::FieldGeometry::division_a(),
                          susano::render::sample_trail_11v11()),
          susano::render::PngCompression::kSmall);
      std::cout << "wrote " << example << "\n";
    } catch (const susano::render::RenderError& e) {
      std::cerr << "render_benchmark: " << e.what() << "\n";
      return 1;
    }
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
