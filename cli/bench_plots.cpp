#include "cli/bench_plots.h"

#include <stdexcept>

namespace susano::cli {

void write_bench_plots(const scenarios::BenchResult&, const std::string&) {
  throw std::runtime_error("plots are not drawn yet");
}

}  // namespace susano::cli
