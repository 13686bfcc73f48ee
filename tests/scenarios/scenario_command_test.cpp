// `susano scenario run` and `check` as users meet them: one line per run, exit codes (0 all
// pass, 1 a failure, 2 a bad file or flag), JUnit and JSON reports, --jobs giving the same
// results, traces of failing runs; and `susano match --list-controllers`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/susano_process.h"

namespace susano::cli_test {
namespace {

const std::string kScenarios = std::string(SUSANO_SOURCE_DIR) + "/scenarios";

void write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

const char* kPassing = R"(name: "rolls"
time_limit: 2
referee { autoref: false }
ball { position { x: -2 y: 0 } velocity { x: 1 y: 0 } }
expect { eventually { ball_in { region { circle { center { x: -1.5 y: 0 } radius: 0.1 } } } } }
)";

const char* kFailing = R"(name: "never there"
time_limit: 1
referee { autoref: false }
ball { position { x: -2 y: 0 } }
expect { name: "far away" eventually { ball_in { region { circle { center { x: 3 y: 0 } radius: 0.1 } } } } }
)";

TEST(ScenarioCommand, APassingFileExitsZeroWithOneLinePerSeed) {
  TempDir dir;
  write(dir.path() / "ok.scenario", kPassing);
  const ProcessResult r =
      run_susano({"scenario", "run", (dir.path() / "ok.scenario").string(), "--seeds", "3"});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  int pass_lines = 0;
  for (const std::string& line : split_lines(r.out)) pass_lines += line.rfind("PASS", 0) == 0;
  EXPECT_EQ(pass_lines, 3) << r.out;
  EXPECT_NE(r.out.find("3/3   100.0%  rolls"), std::string::npos) << r.out;
}

TEST(ScenarioCommand, AFailingRunSaysWhichExpectationWhenAndWhy) {
  TempDir dir;
  write(dir.path() / "bad.scenario", kFailing);
  const ProcessResult r = run_susano({"scenario", "run", (dir.path() / "bad.scenario").string()});
  EXPECT_EQ(r.exit_code, 1) << r.describe();
  EXPECT_NE(r.out.find("FAIL  never there"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expectation 1 \"far away\" (line 5): never true between"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("ball at (-2.000, 0.000)"), std::string::npos) << r.out;
}

TEST(ScenarioCommand, BadFilesAndFlagsExitTwoNamingTheFile) {
  TempDir dir;
  write(dir.path() / "broken.scenario",
        "name: \"x\"\ntime_limit: 5\nblue { robot { id: 99 "
        "position { x: 0 y: 0 } } }\n");
  const std::string file = (dir.path() / "broken.scenario").string();
  for (const char* command : {"run", "check"}) {
    const ProcessResult r = run_susano({"scenario", command, file});
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.describe();
    EXPECT_NE(r.err.find(file + ":3:16: error: robot id 99 is out of range"), std::string::npos)
        << r.err;
  }
  EXPECT_EQ(run_susano({"scenario", "run", "/nonexistent.scenario"}).exit_code, 2);
  EXPECT_EQ(run_susano({"scenario", "run", file, "--seeds", "0"}).exit_code, 2);
  const ProcessResult realism =
      run_susano({"scenario", "run", kScenarios + "/physics", "--realism", "perfect"});
  EXPECT_EQ(realism.exit_code, 2);
  EXPECT_NE(realism.err.find("unknown preset 'perfect'"), std::string::npos) << realism.err;
}

TEST(ScenarioCommand, CheckValidatesEveryShippedFile) {
  const ProcessResult r = run_susano({"scenario", "check", kScenarios});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_GE(split_lines(r.out).size(), 20u);
}

TEST(ScenarioCommand, JunitAndJsonReportTheSameRunsAndJobsDoNotChangeThem) {
  TempDir dir;
  write(dir.path() / "ok.scenario", kPassing);
  write(dir.path() / "bad.scenario", kFailing);
  const std::string junit = (dir.path() / "report.xml").string();
  const ProcessResult one = run_susano({"scenario", "run", dir.path().string(), "--seeds", "2",
                                        "--json", "--junit", junit, "--jobs", "1"});
  const ProcessResult two =
      run_susano({"scenario", "run", dir.path().string(), "--seeds", "2", "--json", "--jobs", "2"});
  EXPECT_EQ(one.exit_code, 1);
  EXPECT_EQ(two.exit_code, 1);
  const auto a = nlohmann::json::parse(one.out);
  const auto b = nlohmann::json::parse(two.out);
  EXPECT_EQ(a["version"], 1);
  ASSERT_EQ(a["runs"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a["runs"][i]["verdict"], b["runs"][i]["verdict"]);
    EXPECT_EQ(a["runs"][i]["trace_hash"], b["runs"][i]["trace_hash"]);
    EXPECT_EQ(a["runs"][i]["failures"], b["runs"][i]["failures"]);
  }
  EXPECT_EQ(a["summary"]["failed"], 2);
  EXPECT_EQ(a["summary"]["passed"], 2);
  const std::string xml = read_text_file(junit);
  EXPECT_NE(xml.find("tests=\"4\" failures=\"2\""), std::string::npos) << xml;
}

TEST(ScenarioCommand, TraceKeepsFailingRunsOnlyUnlessKeepAll) {
  TempDir dir;
  write(dir.path() / "ok.scenario", kPassing);
  write(dir.path() / "bad.scenario", kFailing);
  const auto traces = dir.path() / "traces";
  run_susano({"scenario", "run", dir.path().string(), "--trace", traces.string()});
  std::vector<std::string> kept;
  for (const auto& f : std::filesystem::directory_iterator(traces)) {
    kept.push_back(f.path().filename().string());
  }
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NE(kept[0].find("bad_seed1.jsonl"), std::string::npos) << kept[0];
  const auto all = dir.path() / "all";
  run_susano({"scenario", "run", dir.path().string(), "--trace", all.string(), "--keep-all"});
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(all),
                          std::filesystem::directory_iterator()),
            2);
}

TEST(ScenarioCommand, ExpectedFailuresAreReportedApartAndDoNotFailTheRun) {
  TempDir dir;
  std::string xfail = kFailing;
  xfail += "expected_to_fail: \"known\"\n";
  write(dir.path() / "x.scenario", xfail);
  const ProcessResult r = run_susano({"scenario", "run", dir.path().string()});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NE(r.out.find("XFAIL"), std::string::npos);
  EXPECT_NE(r.out.find("expected to fail (not counted)"), std::string::npos);
  EXPECT_NE(r.out.find("1 expected failures"), std::string::npos) << r.out;
}

TEST(MatchCommand, ListControllersNamesThemAllOneLineEach) {
  const ProcessResult r = run_susano({"match", "--list-controllers"});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  const auto lines = split_lines(r.out);
  ASSERT_EQ(lines.size(), 8u) << r.out;
  for (const char* name :
       {"ai", "chaser", "idle", "marker", "passer", "runner", "shooter", "wall"}) {
    EXPECT_NE(r.out.find(std::string(name) + " "), std::string::npos) << name;
  }
  const ProcessResult j = run_susano({"match", "--list-controllers", "--json"});
  const auto parsed = nlohmann::json::parse(j.out);
  ASSERT_EQ(parsed.size(), 8u);
  // ai (first by name) takes its parameters from a file (--blue-config); chaser has some.
  EXPECT_FALSE(parsed[1]["params"].empty());
}

TEST(MatchCommand, ControllerParametersFromTheCommandLine) {
  const ProcessResult ok = run_susano(
      {"match", "--blue", "wall", "--blue-set", "distance=2", "--duration", "1", "--json"});
  EXPECT_EQ(ok.exit_code, 0) << ok.describe();
  const ProcessResult bad =
      run_susano({"match", "--blue", "wall", "--blue-set", "distance=99", "--duration", "1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("wall.distance must be a number in [0.5, 20], got 99"), std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace susano::cli_test
