// The benchmark's statistics and bookkeeping: Wilson intervals and significance tests against
// hand-computed values, the alternation of colours and kickoffs, shards, merging, the JSON
// round trip, and the bad input that merging must refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "scenarios/bench/bench_compare.h"
#include "scenarios/bench/bench_json.h"
#include "scenarios/bench/bench_match.h"
#include "scenarios/bench/bench_run.h"
#include "scenarios/bench/significance.h"
#include "scenarios/controller_registry.h"

namespace susano::scenarios {
namespace {

constexpr double kTight = 1e-9;

TEST(WilsonInterval, MatchesHandComputedValues) {
  // (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), z = 1.959964, by hand.
  const Interval none = wilson_interval(0, 10);
  EXPECT_NEAR(none.low, 0.0, kTight);
  EXPECT_NEAR(none.high, 0.2775327998628892, kTight);
  const Interval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.low, 0.236593090512564, kTight);
  EXPECT_NEAR(half.high, 0.7634069094874361, kTight);
  const Interval seven = wilson_interval(7, 10);
  EXPECT_NEAR(seven.low, 0.39677814746114537, kTight);
  EXPECT_NEAR(seven.high, 0.8922087325936989, kTight);
  const Interval all = wilson_interval(20, 20);
  EXPECT_NEAR(all.low, 0.8388748419471806, kTight);
  EXPECT_NEAR(all.high, 1.0, kTight);
}

TEST(WilsonInterval, NoTrialsSaysNothing) {
  const Interval i = wilson_interval(0, 0);
  EXPECT_EQ(i.low, 0.0);
  EXPECT_EQ(i.high, 1.0);
}

TEST(Significance, NormalAndStudentPValuesMatchClosedForms) {
  EXPECT_NEAR(normal_two_sided_p(kZ95), 0.05, 1e-12);
  EXPECT_NEAR(normal_two_sided_p(0.0), 1.0, 1e-15);
  // One degree of freedom (Cauchy): p = 1 - 2 atan(|t|) / pi.
  for (double t : {0.5, 1.0, 3.0, 12.7062}) {
    EXPECT_NEAR(student_t_two_sided_p(t, 1.0), 1.0 - 2.0 * std::atan(t) / std::numbers::pi, 1e-10)
        << t;
  }
  // Two degrees of freedom: p = 1 - |t| / sqrt(2 + t^2).
  for (double t : {0.3, 2.0, 4.302653}) {
    EXPECT_NEAR(student_t_two_sided_p(t, 2.0), 1.0 - t / std::sqrt(2.0 + t * t), 1e-10) << t;
  }
  // Table value: t(0.975, 10) = 2.228139.
  EXPECT_NEAR(student_t_two_sided_p(2.228139, 10.0), 0.05, 1e-6);
}

TEST(Significance, TwoProportionZTestMatchesHandComputedValues) {
  // 15/20 against 8/20: pooled 23/40, se = sqrt(0.575 0.425 (1/20 + 1/20)).
  const TestResult r = two_proportion_z_test(15, 20, 8, 20);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.statistic, -2.2389255735252043, 1e-12);
  EXPECT_NEAR(r.p_value, 0.0251607592004088, 1e-12);
  // Both all wins: nothing to test.
  EXPECT_FALSE(two_proportion_z_test(5, 5, 7, 7).valid);
  EXPECT_EQ(two_proportion_z_test(5, 5, 7, 7).p_value, 1.0);
}

TEST(Significance, PairedTTestMatchesHandComputedValues) {
  // Differences 1, 2, 3: mean 2, sd 1, t = 2 sqrt(3), 2 degrees of freedom.
  const std::vector<double> d{1.0, 2.0, 3.0};
  const TestResult r = paired_t_test(d);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.statistic, 2.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(r.p_value, 1.0 - 2.0 * std::sqrt(3.0) / std::sqrt(14.0), 1e-10);
  const std::vector<double> same{0.0, 0.0, 0.0};
  EXPECT_EQ(paired_t_test(same).p_value, 1.0);
  const std::vector<double> shifted{1.0, 1.0, 1.0};
  EXPECT_EQ(paired_t_test(shifted).p_value, 0.0);
  const std::vector<double> one{3.0};
  EXPECT_FALSE(paired_t_test(one).valid);
}

BenchSettings small_settings() {
  BenchSettings s;
  s.ai = "chaser";
  s.opponents = {"idle", "wall"};
  s.matches = 3;
  s.duration = 6.0;
  s.seed = 11;
  return s;
}

TEST(BenchSettings, ColoursSidesAndKickoffsAlternate) {
  BenchSettings s = small_settings();
  s.matches = 4;
  const BenchJob j0 = bench_job(s, 0), j1 = bench_job(s, 1), j2 = bench_job(s, 2),
                 j3 = bench_job(s, 3), j4 = bench_job(s, 4);
  EXPECT_EQ(j0.ai_color, TeamColor::kBlue);
  EXPECT_EQ(j1.ai_color, TeamColor::kYellow);
  EXPECT_NE(j0.ai_on_positive_half, j1.ai_on_positive_half);
  EXPECT_TRUE(j0.ai_kicks_off);
  EXPECT_TRUE(j1.ai_kicks_off);
  EXPECT_FALSE(j2.ai_kicks_off);
  EXPECT_FALSE(j3.ai_kicks_off);
  EXPECT_EQ(j0.seed, 11u);
  EXPECT_EQ(j3.seed, 14u);
  // The next opponent starts again at the first seed.
  EXPECT_EQ(j4.opponent, 1u);
  EXPECT_EQ(j4.seed, 11u);
  // The configuration says the same.
  const sim::MatchConfig c1 = bench_match_config(s, j1);
  EXPECT_EQ(c1.seed, 12u);
  EXPECT_EQ(c1.referee.first_kickoff_team, TeamColor::kYellow);
  EXPECT_FALSE(c1.referee.blue_on_positive_half);  // yellow (the AI) is on the positive half
  const sim::MatchConfig c2 = bench_match_config(s, j2);
  EXPECT_EQ(c2.referee.first_kickoff_team, TeamColor::kYellow);  // the opponent kicks off
  EXPECT_DOUBLE_EQ(c2.referee.half_duration, 3.0);
}

TEST(BenchSettings, ShardsParseAndSplitTheJobs) {
  std::string error;
  EXPECT_EQ(parse_shard("2/3", error), (Shard{2, 3}));
  EXPECT_FALSE(parse_shard("3/2", error));
  EXPECT_NE(error.find("shard 3/2"), std::string::npos) << error;
  EXPECT_FALSE(parse_shard("0/2", error));
  EXPECT_FALSE(parse_shard("1/", error));
  EXPECT_FALSE(parse_shard("x", error));
  const BenchSettings s = small_settings();
  EXPECT_EQ(shard_jobs(s, {1, 2}), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(shard_jobs(s, {2, 2}), (std::vector<std::size_t>{1, 3, 5}));
  EXPECT_EQ(shard_jobs(s, {1, 1}).size(), 6u);
}

TEST(BenchSettings, BadSettingsAreNamed) {
  const ControllerRegistry& registry = default_controllers();
  BenchSettings s = small_settings();
  EXPECT_FALSE(check_bench_settings(s, registry));
  s.opponents = {"idle", "nobody"};
  const auto problem = check_bench_settings(s, registry);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("unknown opponent 'nobody'"), std::string::npos) << *problem;
  EXPECT_NE(problem->find("chaser"), std::string::npos) << *problem;  // the known names
  s = small_settings();
  s.ai_settings = {"no_such_parameter=1"};
  ASSERT_TRUE(check_bench_settings(s, registry));
  s = small_settings();
  s.opponents = {"idle", "idle"};
  ASSERT_TRUE(check_bench_settings(s, registry));
}

/// The result without its timings, as JSON text.
std::string without_timings(BenchResult r) {
  r.timings = {};
  for (MatchRecord& m : r.matches) m.wall_seconds = 0.0;
  return bench_json(r);
}

TEST(BenchRun, AnyNumberOfWorkersAndMergedShardsGiveTheSameResult) {
  const BenchSettings s = small_settings();
  const ControllerRegistry& registry = default_controllers();
  BenchRunOptions one;
  one.jobs = 1;
  const BenchResult a = run_bench(s, registry, one);
  BenchRunOptions two;
  two.jobs = 2;
  const BenchResult b = run_bench(s, registry, two);
  ASSERT_EQ(a.matches.size(), 6u);
  EXPECT_EQ(without_timings(a), without_timings(b));

  std::vector<BenchResult> shards;
  for (int i = 1; i <= 3; ++i) {
    BenchRunOptions part;
    part.shard = Shard{i, 3};
    // Through the JSON, as shards from other machines arrive.
    shards.push_back(parse_bench_json(bench_json(run_bench(s, registry, part)), "shard"));
    EXPECT_EQ(shards.back().matches.size(), 2u);
  }
  const BenchResult merged =
      merge_bench_results({shards[2], shards[0], shards[1]}, {"c", "a", "b"});
  EXPECT_EQ(without_timings(a), without_timings(merged));
  // Every match was played: the heat maps saw the ball in play.
  std::int64_t cells = 0;
  for (std::int64_t c : merged.heat_maps[0].counts) cells += c;
  EXPECT_GT(cells, 0);
}

TEST(BenchRun, TheJsonRoundTripKeepsEverything) {
  BenchRunOptions o;
  o.jobs = 2;
  const BenchResult r = run_bench(small_settings(), default_controllers(), o);
  const std::string text = bench_json(r);
  EXPECT_EQ(bench_json(parse_bench_json(text, "x")), text);
}

TEST(BenchMerge, RefusesShardsThatDoNotBelongTogether) {
  const BenchSettings s = small_settings();
  BenchRunOptions first;
  first.shard = Shard{1, 2};
  const BenchResult a = run_bench(s, default_controllers(), first);
  BenchSettings other = s;
  other.matches = 4;
  BenchRunOptions second;
  second.shard = Shard{2, 2};
  const BenchResult b = run_bench(other, default_controllers(), second);
  try {
    merge_bench_results({a, b}, {"a.json", "b.json"});
    FAIL() << "merged shards of different settings";
  } catch (const BenchInputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("matches (3 and 4)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(merge_bench_results({a}, {"a.json"}), BenchInputError);               // 2/2 missing
  EXPECT_THROW(merge_bench_results({a, a}, {"a.json", "c.json"}), BenchInputError);  // twice
}

TEST(BenchJson, CorruptInputIsNamed) {
  auto message = [](const std::string& text) {
    try {
      parse_bench_json(text, "r.json");
    } catch (const BenchInputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{\"format\": ").find("r.json: not valid JSON"), std::string::npos);
  EXPECT_NE(message("[1, 2]").find("not a susano bench result"), std::string::npos);
  EXPECT_NE(message("{\"format\": \"susano-bench\", \"version\": 7}").find("version 7"),
            std::string::npos);
  BenchRunOptions o;
  BenchSettings s = small_settings();
  s.matches = 1;
  std::string text = bench_json(run_bench(s, default_controllers(), o));
  const std::string key = "\"goals_for\": ";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at + key.size(), 1, "\"x\"");
  EXPECT_NE(message(text).find("field 'matches[0].goals_for': expected a whole number"),
            std::string::npos)
      << message(text);
}

TEST(BenchCompare, AClearlyBetterRunIsSignificant) {
  // Hand-made records: the base loses every match 0-1, the new run wins every one 2-0.
  BenchSettings s;
  s.ai = "x";
  s.opponents = {"wall"};
  s.matches = 12;
  std::vector<MatchRecord> lost, won;
  for (std::size_t j = 0; j < 12; ++j) {
    MatchRecord r;
    r.job = bench_job(s, j);
    r.opponent = "wall";
    r.opponent_team.goals = 1 + static_cast<int>(j % 2);
    lost.push_back(r);
    r.opponent_team.goals = 0;
    r.ai.goals = 2 + static_cast<int>(j % 3);
    won.push_back(r);
  }
  const BenchResult base = make_bench_result(s, std::nullopt, lost, {});
  const BenchResult better = make_bench_result(s, std::nullopt, won, {});
  const BenchComparison c = compare_bench_results(base, better);
  ASSERT_EQ(c.opponents.size(), 1u);
  const OpponentComparison& o = c.opponents[0];
  EXPECT_EQ(o.paired_matches, 12);
  EXPECT_TRUE(o.win_rate_significant);
  EXPECT_TRUE(o.goal_difference_significant);
  EXPECT_FALSE(o.regression());
  EXPECT_TRUE(compare_bench_results(better, base).opponents[0].regression());
  // Against itself nothing changed.
  const OpponentComparison same = compare_bench_results(base, base).opponents[0];
  EXPECT_FALSE(same.win_rate_significant);
  EXPECT_FALSE(same.goal_difference_significant);
}

}  // namespace
}  // namespace susano::scenarios
