// `susano bench`, `bench merge` and `bench compare` as users meet them: the JSON validates
// against the documented schema, --jobs and shards give the same results apart from timings,
// bad input is named with exit 2, traces of every or only the lost matches are kept, and a run
// spread with GNU parallel merges to the one-run result.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/susano_process.h"
#include "tests/scenarios/json_schema_subset.h"

namespace susano::cli_test {
namespace {

using nlohmann::json;

const std::vector<std::string> kSmall = {"bench",     "--ai",      "chaser", "--opponents",
                                         "idle,wall", "--matches", "3",      "--duration",
                                         "8",         "--seed",    "5"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

json read_json(const std::filesystem::path& file) {
  return json::parse(read_text_file(file));
}

json without_timings(json j) {
  j.erase("timings");
  return j;
}

TEST(BenchCommand, TheJsonFollowsTheDocumentedSchema) {
  TempDir dir;
  const ProcessResult r =
      run_susano(with(kSmall, {"--jobs", "2", "--json", (dir.path() / "r.json").string()}));
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const json schema = json::parse(
      read_text_file(std::string(SUSANO_SOURCE_DIR) + "/scenarios/bench/bench_result.schema.json"));
  const json result = read_json(dir.path() / "r.json");
  const std::vector<std::string> errors = susano::test::validate_json_schema(schema, result);
  EXPECT_TRUE(errors.empty()) << errors.front();
  EXPECT_EQ(result["version"], 1);
  EXPECT_EQ(result["matches"].size(), 6u);
  // The validator is not blind: a wrong result fails.
  json broken = result;
  broken["matches"][0]["result"] = "won";
  broken["opponents"][0].erase("wins");
  EXPECT_EQ(susano::test::validate_json_schema(schema, broken).size(), 2u);
  // The table went to stdout, plain progress lines (not a terminal) to stderr.
  EXPECT_NE(r.out.find("95% Wilson"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("bench: 6/6 wall match 2 seed 7"), std::string::npos) << r.err;
}

TEST(BenchCommand, JobsAndMergedShardsGiveTheSameJsonApartFromTimings) {
  TempDir dir;
  const auto file = [&](const char* name) { return (dir.path() / name).string(); };
  ASSERT_EQ(run_susano(with(kSmall, {"--jobs", "1", "--json", file("j1.json")})).exit_code, 0);
  ASSERT_EQ(run_susano(with(kSmall, {"--jobs", "2", "--json", file("j2.json")})).exit_code, 0);
  ASSERT_EQ(run_susano(with(kSmall, {"--shard", "1/2", "--json", file("s1.json")})).exit_code, 0);
  ASSERT_EQ(run_susano(with(kSmall, {"--shard", "2/2", "--json", file("s2.json")})).exit_code, 0);
  const ProcessResult m =
      run_susano({"bench", "merge", file("s2.json"), file("s1.json"), "--json", file("m.json")});
  ASSERT_EQ(m.exit_code, 0) << m.describe();
  const json j1 = read_json(file("j1.json"));
  EXPECT_EQ(without_timings(j1), without_timings(read_json(file("j2.json"))));
  EXPECT_EQ(without_timings(j1), without_timings(read_json(file("m.json"))));
  EXPECT_EQ(read_json(file("s1.json"))["shard"], (json{{"index", 1}, {"count", 2}}));
  EXPECT_EQ(read_json(file("s1.json"))["matches"].size(), 3u);
}

TEST(BenchCommand, BadInputIsNamedWithExitTwo) {
  TempDir dir;
  const ProcessResult unknown =
      run_susano({"bench", "--ai", "chaser", "--opponents", "idle,nobody"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.describe();
  EXPECT_NE(unknown.err.find("unknown opponent 'nobody' (controllers: ai, chaser, idle"),
            std::string::npos)
      << unknown.err;
  const ProcessResult ai = run_susano({"bench", "--ai", "nobody", "--opponents", "idle"});
  EXPECT_EQ(ai.exit_code, 2) << ai.describe();
  EXPECT_NE(ai.err.find("unknown AI controller 'nobody'"), std::string::npos) << ai.err;
  const ProcessResult shard = run_susano(with(kSmall, {"--shard", "3/2"}));
  EXPECT_EQ(shard.exit_code, 2) << shard.describe();
  EXPECT_NE(shard.err.find("shard 3/2"), std::string::npos) << shard.err;

  const auto file = [&](const char* name) { return (dir.path() / name).string(); };
  ASSERT_EQ(run_susano(with(kSmall, {"--shard", "1/2", "--json", file("a.json")})).exit_code, 0);
  std::vector<std::string> other_seed = kSmall;
  other_seed.back() = "9";  // --seed 9
  ASSERT_EQ(run_susano(with(other_seed, {"--shard", "2/2", "--json", file("b.json")})).exit_code,
            0);
  const ProcessResult mixed = run_susano({"bench", "merge", file("a.json"), file("b.json")});
  EXPECT_EQ(mixed.exit_code, 2) << mixed.describe();
  EXPECT_NE(mixed.err.find(file("b.json") + ": not a shard of the same run"), std::string::npos)
      << mixed.err;
  EXPECT_NE(mixed.err.find("seed (5 and 9)"), std::string::npos) << mixed.err;
  const ProcessResult missing = run_susano({"bench", "merge", file("a.json")});
  EXPECT_EQ(missing.exit_code, 2) << missing.describe();
  EXPECT_NE(missing.err.find("missing from the merge: 2/2"), std::string::npos) << missing.err;

  std::ofstream(file("corrupt.json")) << "{\"format\": \"susano-bench\", \"version\": 1, ";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"bench", "merge", file("corrupt.json")},
        std::vector<std::string>{"bench", "compare", file("a.json"), file("corrupt.json")}}) {
    const ProcessResult corrupt = run_susano(args);
    EXPECT_EQ(corrupt.exit_code, 2) << corrupt.describe();
    EXPECT_NE(corrupt.err.find(file("corrupt.json") + ": not valid JSON"), std::string::npos)
        << corrupt.err;
  }
  const ProcessResult absent = run_susano({"bench", "merge", file("absent.json")});
  EXPECT_EQ(absent.exit_code, 2) << absent.describe();
  EXPECT_NE(absent.err.find("absent.json: cannot be read"), std::string::npos) << absent.err;
}

TEST(BenchCommand, CompareNamesItsTestsAndCanFailOnARegression) {
  TempDir dir;
  const auto file = [&](const char* name) { return (dir.path() / name).string(); };
  ASSERT_EQ(run_susano(with(kSmall, {"--json", file("a.json")})).exit_code, 0);
  const ProcessResult r =
      run_susano({"bench", "compare", file("a.json"), file("a.json"), "--fail-on-regression"});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NE(r.out.find("two-proportion z-test"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("paired t-test"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("REGRESSION"), std::string::npos) << r.out;
}

TEST(BenchCommand, TracesOfEveryMatchOrOfTheLostOnes) {
  // `idle` as the team under test loses now and then: both kinds of match are there.
  const std::vector<std::string> losing = {
      "bench", "--ai",   "idle", "--opponents", "chaser,shooter", "--matches", "2", "--duration",
      "30",    "--seed", "5"};
  TempDir dir;
  const auto path = [&](const char* name) { return (dir.path() / name).string(); };
  ASSERT_EQ(run_susano(with(losing, {"--traces", path("all"), "--json", path("r.json")})).exit_code,
            0);
  ASSERT_EQ(run_susano(with(losing, {"--traces", path("lost"), "--traces-of", "losses"})).exit_code,
            0);
  std::set<std::string> all, lost, expected_lost;
  for (const auto& e : std::filesystem::directory_iterator(path("all")))
    all.insert(e.path().filename());
  for (const auto& e : std::filesystem::directory_iterator(path("lost")))
    lost.insert(e.path().filename());
  const json result = read_json(path("r.json"));
  for (const json& m : result["matches"]) {
    if (m["result"] == "loss") {
      expected_lost.insert(m["opponent"].get<std::string>() + "_match" +
                           std::to_string(m["index"].get<int>()) + "_seed" +
                           std::to_string(m["seed"].get<int>()) + ".trace.jsonl.gz");
    }
  }
  EXPECT_EQ(all.size(), 4u);
  ASSERT_FALSE(expected_lost.empty()) << "no lost match to keep: choose other settings";
  EXPECT_LT(expected_lost.size(), all.size());
  EXPECT_EQ(lost, expected_lost);
  EXPECT_TRUE(all.count("shooter_match1_seed6.trace.jsonl.gz")) << *all.begin();
  // A kept trace is gzip-compressed (magic bytes 1f 8b).
  std::ifstream trace(path("all") + "/chaser_match0_seed5.trace.jsonl.gz", std::ios::binary);
  char magic[2] = {};
  trace.read(magic, 2);
  EXPECT_EQ(static_cast<unsigned char>(magic[0]), 0x1f);
  EXPECT_EQ(static_cast<unsigned char>(magic[1]), 0x8b);
}

TEST(BenchCommand, MarkdownAndPlotsAreWritten) {
  TempDir dir;
  const auto path = [&](const char* name) { return (dir.path() / name).string(); };
  const ProcessResult r =
      run_susano(with(kSmall, {"--markdown", path("r.md"), "--plots", path("plots")}));
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const std::string md = read_text_file(path("r.md"));
  EXPECT_NE(md.find("| idle | 3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Fouls and cards"), std::string::npos) << md;
  for (const char* png : {"win_rate.png", "goals.png", "heat_map_idle.png", "heat_map_wall.png"}) {
    EXPECT_GT(std::filesystem::file_size(dir.path() / "plots" / png), 1000u) << png;
  }
}

TEST(BenchCommand, ARunSpreadWithGnuParallelMergesToTheOneRunResult) {
  // The README's recipe with the local machine as the only "host" (":" in GNU parallel's
  // --sshlogin syntax), so that it runs without ssh.
  if (std::system("command -v parallel > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (scripts/install-deps installs it)";
  }
  TempDir dir;
  const std::string d = dir.path().string();
  std::string args;
  for (const std::string& a : kSmall) args += " " + a;
  const std::string command =
      "cd " + d + " && parallel --will-cite -S : -j 2 '" + SUSANO_EXECUTABLE + args +
      " --jobs 1 --no-progress --shard {}/3 --json " + d + "/shard{}.json > /dev/null' ::: 1 2 3";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const ProcessResult m = run_susano({"bench", "merge", d + "/shard1.json", d + "/shard2.json",
                                      d + "/shard3.json", "--json", d + "/merged.json"});
  ASSERT_EQ(m.exit_code, 0) << m.describe();
  ASSERT_EQ(run_susano(with(kSmall, {"--json", d + "/whole.json"})).exit_code, 0);
  EXPECT_EQ(without_timings(read_json(d + "/merged.json")),
            without_timings(read_json(d + "/whole.json")));
}

}  // namespace
}  // namespace susano::cli_test
