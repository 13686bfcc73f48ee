# susano_renderings: off-screen OSMesa renderer, PNG frames, contact sheets, videos and the
# benchmark's plots.
# Depends on susano_common, OSMesa (llvmpipe), libpng and FreeType only.
add_library(susano_renderings
  ball_trail.cpp
  bench_plots.cpp
  contact_sheet.cpp
  draw_list.cpp
  frame_sequence.cpp
  frame_source.cpp
  gl_batches.cpp
  image.cpp
  layout.cpp
  osmesa_context.cpp
  png_io.cpp
  renderer.cpp
  sample_scene.cpp
  ssl_log_frames.cpp
  text.cpp
  video.cpp
)
target_include_directories(susano_renderings PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(susano_renderings
  PUBLIC susano_common
  PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype susano_warnings)

if(SUSANO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(render_benchmark bench/render_benchmark.cpp)
  target_link_libraries(render_benchmark PRIVATE susano_renderings benchmark::benchmark susano_warnings)
endif()
