#include "scenarios/bench/bench_settings.h"

#include <charconv>

namespace susano::scenarios {

namespace {

std::optional<int> parse_positive(std::string_view text) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || value < 1) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::optional<Shard> parse_shard(const std::string& text, std::string& error) {
  const auto slash = text.find('/');
  const std::optional<int> index =
      slash == std::string::npos ? std::nullopt : parse_positive(text.substr(0, slash));
  const std::optional<int> count =
      slash == std::string::npos ? std::nullopt : parse_positive(text.substr(slash + 1));
  if (!index || !count) {
    error = "shard '" + text + "': expected I/N with whole numbers 1 <= I <= N, e.g. 1/4";
    return std::nullopt;
  }
  if (*index > *count) {
    error = "shard " + text + ": the index must be between 1 and " + std::to_string(*count);
    return std::nullopt;
  }
  return Shard{*index, *count};
}

BenchJob bench_job(const BenchSettings& settings, std::size_t job) {
  const std::size_t per_opponent = static_cast<std::size_t>(settings.matches);
  BenchJob j;
  j.opponent = job / per_opponent;
  j.index = static_cast<int>(job % per_opponent);
  j.seed = settings.seed + static_cast<std::uint64_t>(j.index);
  const bool odd = j.index % 2 == 1;
  j.ai_color = odd ? TeamColor::kYellow : TeamColor::kBlue;
  j.ai_on_positive_half = odd;
  j.ai_kicks_off = (j.index / 2) % 2 == 0;
  return j;
}

std::size_t bench_job_count(const BenchSettings& settings) {
  return settings.opponents.size() * static_cast<std::size_t>(settings.matches);
}

std::vector<std::size_t> shard_jobs(const BenchSettings& settings, const Shard& shard) {
  std::vector<std::size_t> jobs;
  const std::size_t total = bench_job_count(settings);
  for (std::size_t j = static_cast<std::size_t>(shard.index - 1); j < total;
       j += static_cast<std::size_t>(shard.count)) {
    jobs.push_back(j);
  }
  return jobs;
}

}  // namespace susano::scenarios
