// `--plots DIR` of `susano bench`: the result's charts drawn with the renderer, as PNG files.
#pragma once

#include <string>

#include "scenarios/bench/bench_result.h"

namespace susano::cli {

/// Writes win_rate.png, goals.png and heat_map_<opponent>.png into `directory` (created when
/// missing). Throws std::runtime_error (or render::RenderError) naming what failed.
void write_bench_plots(const scenarios::BenchResult& result, const std::string& directory);

}  // namespace susano::cli
