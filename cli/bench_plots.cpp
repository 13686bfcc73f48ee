#include "cli/bench_plots.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "common/field_geometry.h"
#include "renderings/bench_plots.h"
#include "renderings/png_io.h"

namespace susano::cli {

void write_bench_plots(const scenarios::BenchResult& result, const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw std::runtime_error("cannot create " + directory + ": " + error.message());
  const std::filesystem::path dir(directory);
  const std::vector<scenarios::OpponentStatistics> stats = scenarios::opponent_statistics(result);
  const std::string who = result.settings.ai;

  render::PlotRenderer plots;
  std::vector<render::IntervalBar> rates;
  std::vector<render::PairedBar> goals;
  for (const scenarios::OpponentStatistics& s : stats) {
    rates.push_back({s.name, s.win_rate, s.win_rate_ci.low, s.win_rate_ci.high});
    goals.push_back({s.name, s.goals_for_mean, s.goals_against_mean});
  }
  render::write_png((dir / "win_rate.png").string(),
                    plots.interval_bars("Win rate of " + who +
                                            " per opponent, with 95% Wilson "
                                            "interval",
                                        rates),
                    render::PngCompression::kSmall);
  render::write_png((dir / "goals.png").string(),
                    plots.paired_bars("Goals per match of " + who, "for", "against", goals),
                    render::PngCompression::kSmall);
  const FieldGeometry field = result.settings.division == Division::kA
                                  ? FieldGeometry::division_a()
                                  : FieldGeometry::division_b();
  for (std::size_t o = 0; o < stats.size() && o < result.heat_maps.size(); ++o) {
    render::HeatGrid grid;
    grid.title = "Ball positions, " + who + " vs " + stats[o].name + " (" +
                 std::to_string(stats[o].matches) + " matches)";
    grid.columns = scenarios::HeatMap::kColumns;
    grid.rows = scenarios::HeatMap::kRows;
    for (std::int64_t c : result.heat_maps[o].counts) grid.values.push_back(static_cast<double>(c));
    grid.field_length = field.field_length;
    grid.field_width = field.field_width;
    render::write_png((dir / ("heat_map_" + stats[o].name + ".png")).string(), plots.heat_map(grid),
                      render::PngCompression::kSmall);
  }
}

}  // namespace susano::cli
