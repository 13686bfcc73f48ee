#include "scenarios/bench/bench_json.h"

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

namespace susano::scenarios {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "susano-bench";

std::string hash_text(std::uint64_t hash) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(hash));
  return text;
}

Json team_json(const TeamTally& t) {
  Json j;
  j["goals"] = t.goals;
  j["passes_attempted"] = t.passes_attempted;
  j["passes_completed"] = t.passes_completed;
  j["interceptions"] = t.interceptions;
  j["shots"] = t.shots;
  j["shots_on_target"] = t.shots_on_target;
  j["yellow_cards"] = t.yellow_cards;
  j["red_cards"] = t.red_cards;
  j["possession_touch_seconds"] = t.possession_touch;
  j["possession_finder_ticks"] = t.possession_finder_ticks;
  j["fouls"] = Json::object();
  for (const auto& [type, count] : t.fouls) j["fouls"][type] = count;
  return j;
}

Json settings_json(const BenchSettings& s) {
  Json j;
  j["division"] = std::string(to_string(s.division));
  j["ai"] = s.ai;
  j["ai_settings"] = s.ai_settings;
  j["opponents"] = s.opponents;
  j["matches"] = s.matches;
  j["duration"] = s.duration;
  j["seed"] = s.seed;
  j["realism"] = s.realism;
  return j;
}

const char* result_word(int outcome) {
  return outcome > 0 ? "win" : (outcome < 0 ? "loss" : "draw");
}

/// Reads fields of one JSON value, naming the file and the field's path in every error.
class Reader {
 public:
  Reader(const Json& value, std::string source, std::string path)
      : value_(value), source_(std::move(source)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw BenchInputError(source_ + ": " + (path_.empty() ? "" : "field '" + path_ + "': ") + what);
  }
  Reader field(const std::string& name) const {
    if (!value_.is_object()) fail("expected an object");
    const auto it = value_.find(name);
    const std::string path = path_.empty() ? name : path_ + "." + name;
    if (it == value_.end()) Reader(value_, source_, path).fail("missing");
    return Reader(*it, source_, path);
  }
  bool has(const std::string& name) const { return value_.is_object() && value_.contains(name); }
  Reader at(std::size_t i) const {
    return Reader(value_.at(i), source_, path_ + "[" + std::to_string(i) + "]");
  }
  std::size_t size() const {
    if (!value_.is_array()) fail("expected an array");
    return value_.size();
  }
  std::int64_t integer(std::int64_t min = 0,
                       std::int64_t max = std::numeric_limits<std::int64_t>::max()) const {
    if (!value_.is_number_integer()) fail("expected a whole number");
    const std::int64_t v = value_.get<std::int64_t>();
    if (value_.is_number_unsigned() &&
        value_.get<std::uint64_t>() > static_cast<std::uint64_t>(max)) {
      fail("out of range");
    }
    if (v < min || v > max)
      fail("expected a number in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return v;
  }
  std::uint64_t unsigned_integer() const {
    if (!value_.is_number_unsigned() &&
        !(value_.is_number_integer() && value_.get<std::int64_t>() >= 0)) {
      fail("expected a whole number >= 0");
    }
    return value_.get<std::uint64_t>();
  }
  int integer32(int min = 0) const {
    return static_cast<int>(integer(min, std::numeric_limits<int>::max()));
  }
  double number() const {
    if (!value_.is_number()) fail("expected a number");
    return value_.get<double>();
  }
  bool boolean() const {
    if (!value_.is_boolean()) fail("expected true or false");
    return value_.get<bool>();
  }
  std::string text() const {
    if (!value_.is_string()) fail("expected a string");
    return value_.get<std::string>();
  }
  std::vector<std::string> texts() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < size(); ++i) out.push_back(at(i).text());
    return out;
  }
  const Json& value() const { return value_; }

 private:
  const Json& value_;
  std::string source_;
  std::string path_;
};

TeamTally read_team(const Reader& r) {
  TeamTally t;
  t.goals = r.field("goals").integer32();
  t.passes_attempted = r.field("passes_attempted").integer32();
  t.passes_completed = r.field("passes_completed").integer32();
  t.interceptions = r.field("interceptions").integer32();
  t.shots = r.field("shots").integer32();
  t.shots_on_target = r.field("shots_on_target").integer32();
  t.yellow_cards = r.field("yellow_cards").integer32();
  t.red_cards = r.field("red_cards").integer32();
  t.possession_touch = r.field("possession_touch_seconds").number();
  t.possession_finder_ticks = r.field("possession_finder_ticks").integer();
  const Reader fouls = r.field("fouls");
  if (!fouls.value().is_object()) fouls.fail("expected an object");
  for (const auto& [type, count] : fouls.value().items()) {
    t.fouls[type] = fouls.field(type).integer32();
  }
  return t;
}

BenchSettings read_settings(const Reader& r) {
  BenchSettings s;
  const std::string division = r.field("division").text();
  const auto d = division_from_string(division);
  if (!d) r.field("division").fail("expected A or B, got '" + division + "'");
  s.division = *d;
  s.ai = r.field("ai").text();
  s.ai_settings = r.field("ai_settings").texts();
  s.opponents = r.field("opponents").texts();
  if (s.opponents.empty()) r.field("opponents").fail("no opponents");
  s.matches = r.field("matches").integer32(1);
  s.duration = r.field("duration").number();
  if (!(s.duration > 0.0)) r.field("duration").fail("must be positive");
  s.seed = r.field("seed").unsigned_integer();
  s.realism = r.field("realism").text();
  return s;
}

}  // namespace

std::string bench_json(const BenchResult& result, int indent) {
  const std::vector<OpponentStatistics> stats = opponent_statistics(result);
  Json j;
  j["format"] = kFormat;
  j["version"] = kBenchJsonVersion;
  j["settings"] = settings_json(result.settings);
  if (result.shard) j["shard"] = {{"index", result.shard->index}, {"count", result.shard->count}};
  j["opponents"] = Json::array();
  for (std::size_t o = 0; o < stats.size(); ++o) {
    const OpponentStatistics& s = stats[o];
    Json e;
    e["name"] = s.name;
    e["matches"] = s.matches;
    e["wins"] = s.wins;
    e["draws"] = s.draws;
    e["losses"] = s.losses;
    e["win_rate"] = s.win_rate;
    e["win_rate_ci95"] = {{"low", s.win_rate_ci.low}, {"high", s.win_rate_ci.high}};
    e["goals"] = {{"for", {{"total", s.ai.goals}, {"mean", s.goals_for_mean}}},
                  {"against", {{"total", s.opponent.goals}, {"mean", s.goals_against_mean}}},
                  {"difference_mean", s.goal_difference_mean}};
    e["possession"] = {
        {"last_touch",
         {{"ai", s.possession_touch_share}, {"opponent", 1.0 - s.possession_touch_share}}},
        {"finder",
         {{"ai", s.possession_finder_ai},
          {"opponent", s.possession_finder_opponent},
          {"ambiguous", s.possession_finder_ambiguous}}}};
    e["ball_in_play_ticks"] = s.ball_in_play_ticks;
    e["teams"] = {{"ai", team_json(s.ai)}, {"opponent", team_json(s.opponent)}};
    const HeatMap& heat = o < result.heat_maps.size() ? result.heat_maps[o] : HeatMap{};
    e["heat_map"] = {
        {"columns", HeatMap::kColumns}, {"rows", HeatMap::kRows}, {"counts", heat.counts}};
    j["opponents"].push_back(std::move(e));
  }
  j["matches"] = Json::array();
  for (const MatchRecord& r : result.matches) {
    Json m;
    m["opponent"] = r.opponent;
    m["index"] = r.job.index;
    m["seed"] = r.job.seed;
    m["ai_color"] = std::string(to_string(r.job.ai_color));
    m["ai_on_positive_half"] = r.job.ai_on_positive_half;
    m["ai_kicks_off"] = r.job.ai_kicks_off;
    m["result"] = result_word(match_outcome(r));
    m["goals_for"] = r.ai.goals;
    m["goals_against"] = r.opponent_team.goals;
    m["teams"] = {{"ai", team_json(r.ai)}, {"opponent", team_json(r.opponent_team)}};
    m["ball_in_play_ticks"] = r.ball_in_play_ticks;
    m["ambiguous_ticks"] = r.ambiguous_ticks;
    m["sim_seconds"] = r.sim_seconds;
    m["trace_hash"] = hash_text(r.trace_hash);
    j["matches"].push_back(std::move(m));
  }
  Json timings;
  timings["jobs"] = result.timings.jobs;
  timings["wall_seconds"] = result.timings.wall_seconds;
  timings["opponents"] = Json::array();
  for (const OpponentStatistics& s : stats) {
    timings["opponents"].push_back(
        {{"name", s.name}, {"mean_realtime_factor", s.mean_realtime_factor}});
  }
  timings["matches"] = Json::array();
  for (const MatchRecord& r : result.matches) {
    timings["matches"].push_back(
        {{"opponent", r.opponent},
         {"index", r.job.index},
         {"wall_seconds", r.wall_seconds},
         {"realtime_factor", r.wall_seconds > 0.0 ? r.sim_seconds / r.wall_seconds : 0.0}});
  }
  j["timings"] = std::move(timings);
  return j.dump(indent) + "\n";
}

BenchResult parse_bench_json(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw BenchInputError(source + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  const Reader root(j, source, "");
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat) {
    root.fail("not a susano bench result (no \"format\": \"" + std::string(kFormat) + "\")");
  }
  const std::int64_t version = root.field("version").integer();
  if (version != kBenchJsonVersion) {
    root.field("version").fail("version " + std::to_string(version) +
                               " is not supported (this susano reads version " +
                               std::to_string(kBenchJsonVersion) + ")");
  }
  BenchResult result;
  result.settings = read_settings(root.field("settings"));
  const BenchSettings& s = result.settings;
  if (root.has("shard")) {
    const Reader shard = root.field("shard");
    Shard sh{shard.field("index").integer32(1), shard.field("count").integer32(1)};
    if (sh.index > sh.count)
      shard.fail("index " + std::to_string(sh.index) + " beyond count " + std::to_string(sh.count));
    result.shard = sh;
  }
  const Reader opponents = root.field("opponents");
  if (opponents.size() != s.opponents.size())
    opponents.fail("one entry per settings.opponents expected");
  for (std::size_t o = 0; o < opponents.size(); ++o) {
    const Reader e = opponents.at(o);
    if (e.field("name").text() != s.opponents[o])
      e.field("name").fail("expected '" + s.opponents[o] + "'");
    const Reader heat = e.field("heat_map");
    if (heat.field("columns").integer() != HeatMap::kColumns ||
        heat.field("rows").integer() != HeatMap::kRows) {
      heat.fail("expected a " + std::to_string(HeatMap::kColumns) + " x " +
                std::to_string(HeatMap::kRows) + " grid");
    }
    const Reader counts = heat.field("counts");
    if (counts.size() != static_cast<std::size_t>(HeatMap::kColumns * HeatMap::kRows))
      counts.fail("wrong number of cells");
    HeatMap map;
    for (std::size_t i = 0; i < counts.size(); ++i) map.counts[i] = counts.at(i).integer();
    result.heat_maps.push_back(std::move(map));
  }
  const Reader matches = root.field("matches");
  const Reader timings = root.field("timings");
  const Reader match_timings = timings.field("matches");
  if (match_timings.size() != matches.size()) match_timings.fail("one entry per match expected");
  for (std::size_t i = 0; i < matches.size(); ++i) {
    const Reader m = matches.at(i);
    MatchRecord r;
    r.opponent = m.field("opponent").text();
    std::size_t o = 0;
    while (o < s.opponents.size() && s.opponents[o] != r.opponent) ++o;
    if (o == s.opponents.size())
      m.field("opponent").fail("'" + r.opponent + "' is not in settings.opponents");
    const int index = static_cast<int>(m.field("index").integer(0, s.matches - 1));
    r.job = bench_job(s, o * static_cast<std::size_t>(s.matches) + static_cast<std::size_t>(index));
    if (m.field("seed").unsigned_integer() != r.job.seed)
      m.field("seed").fail("does not follow from settings.seed and index");
    r.ai = read_team(m.field("teams").field("ai"));
    r.opponent_team = read_team(m.field("teams").field("opponent"));
    if (m.field("goals_for").integer() != r.ai.goals ||
        m.field("goals_against").integer() != r.opponent_team.goals) {
      m.fail("goals_for and goals_against disagree with teams.ai.goals and teams.opponent.goals");
    }
    r.ball_in_play_ticks = m.field("ball_in_play_ticks").integer();
    r.ambiguous_ticks = m.field("ambiguous_ticks").integer();
    r.sim_seconds = m.field("sim_seconds").number();
    const std::string hash = m.field("trace_hash").text();
    char* end = nullptr;
    r.trace_hash = std::strtoull(hash.c_str(), &end, 16);
    if (hash.rfind("0x", 0) != 0 || end == nullptr || *end != '\0')
      m.field("trace_hash").fail("expected 0x and hex digits");
    const Reader t = match_timings.at(i);
    if (t.field("opponent").text() != r.opponent || t.field("index").integer() != index)
      t.fail("does not match matches[" + std::to_string(i) + "]");
    r.wall_seconds = t.field("wall_seconds").number();
    result.matches.push_back(std::move(r));
  }
  result.timings.jobs = timings.field("jobs").integer32(1);
  result.timings.wall_seconds = timings.field("wall_seconds").number();
  // Duplicate matches: the merge's coverage check reports them with the shard.
  return result;
}

BenchResult read_bench_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BenchInputError(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_bench_json(text.str(), path);
}

}  // namespace susano::scenarios
