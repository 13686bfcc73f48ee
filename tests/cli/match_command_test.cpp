// Tests of `susano match`: the JSON summary, determinism of the trace hash, the trace and SSL log
// files it writes, and its errors (usage errors exit 2, unwritable files exit 1).
#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/ssl_log.h"
#include "messages_robocup_ssl_wrapper.pb.h"
#include "ssl_gc_referee_message.pb.h"
#include "tests/cli/susano_process.h"

namespace susano::cli_test {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // cli/command.h: kExitFailure
constexpr int kExitUsage = 2;    // cli/command.h: kExitUsage

// Short matches keep the suite fast: 5 simulated seconds take a few tens of milliseconds.
constexpr double kDuration = 5.0;  // [s]
const std::string kDurationArg = "5";
// MatchConfig's default tick: 3 physics steps of 5 ms. The match ends at the first tick at or
// after its duration, so it may run up to one tick longer.
constexpr double kTickPeriod = 0.015;  // [s]
// The match's defaults as `susano match --help` documents them.
constexpr std::uint64_t kDefaultSeed = 1;
const std::string kDefaultDivision = "B";

/// Runs `susano match --duration 5 ARGS...`.
ProcessResult run_match(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"match", "--duration", kDurationArg};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_susano(argv);
}

/// The JSON summary of `susano match --duration 5 --json ARGS...`; reports a failure (and
/// returns nothing) when the run fails or stdout is not exactly one JSON object.
std::optional<json> run_match_json(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"--json"};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult r = run_match(argv);
  if (r.exit_code != kExitOk) {
    ADD_FAILURE() << "susano match failed: " << r.describe();
    return std::nullopt;
  }
  const std::vector<std::string> lines = split_lines(r.out);
  if (lines.size() != 1) {
    ADD_FAILURE() << "expected one line of JSON, got " << lines.size() << ": " << r.out;
    return std::nullopt;
  }
  json summary = json::parse(lines[0], nullptr, /*allow_exceptions=*/false);
  if (!summary.is_object()) {
    ADD_FAILURE() << "not a JSON object: " << lines[0];
    return std::nullopt;
  }
  return summary;
}

TEST(MatchCommand, JsonSummaryHasTheDocumentedKeys) {
  const auto summary = run_match_json({});
  ASSERT_TRUE(summary);
  const json& s = *summary;
  ASSERT_TRUE(s.contains("score") && s["score"].is_object()) << s.dump();
  EXPECT_TRUE(s["score"].contains("blue") && s["score"]["blue"].is_number_unsigned());
  EXPECT_TRUE(s["score"].contains("yellow") && s["score"]["yellow"].is_number_unsigned());
  ASSERT_TRUE(s.contains("events") && s["events"].is_object()) << s.dump();
  for (const auto& [type, count] : s["events"].items()) {
    EXPECT_TRUE(count.is_number_integer()) << type;
    EXPECT_GT(count.get<int>(), 0) << type;  // only events that happened are listed
  }
  for (const char* key : {"sim_seconds", "wall_seconds", "realtime_factor"}) {
    ASSERT_TRUE(s.contains(key) && s[key].is_number()) << key << " in " << s.dump();
  }
  const double sim_seconds = s["sim_seconds"];
  EXPECT_GE(sim_seconds, kDuration - 1e-9);
  EXPECT_LE(sim_seconds, kDuration + kTickPeriod + 1e-9);
  const double wall = s["wall_seconds"];
  EXPECT_GE(wall, 0.0);
  if (wall > 0.0) {
    EXPECT_NEAR(s["realtime_factor"].get<double>(), sim_seconds / wall, 1e-9 * sim_seconds / wall);
  }
  ASSERT_TRUE(s.contains("seed") && s["seed"].is_number_unsigned()) << s.dump();
  EXPECT_EQ(s["seed"].get<std::uint64_t>(), kDefaultSeed);
  EXPECT_EQ(s.value("division", ""), kDefaultDivision);
  ASSERT_TRUE(s.contains("trace_hash") && s["trace_hash"].is_string()) << s.dump();
  EXPECT_THAT(s["trace_hash"].get<std::string>(), ::testing::MatchesRegex("0x[0-9a-f]{16}"));
}

TEST(MatchCommand, SummaryEchoesSeedAndDivision) {
  const auto summary = run_match_json({"--seed", "42", "--division", "A"});
  ASSERT_TRUE(summary);
  EXPECT_EQ((*summary)["seed"].get<std::uint64_t>(), 42u);
  EXPECT_EQ(summary->value("division", ""), "A");
}

TEST(MatchCommand, AcceptsRealismOverridesAndTeamBallPlacement) {
  const auto summary =
      run_match_json({"--realism", "realistic", "--realism-set", "ball_noise=0.002",
                      "--realism-set", "missing_ball=0.1", "--ball-placement", "teams"});
  ASSERT_TRUE(summary);
  EXPECT_TRUE(summary->contains("trace_hash"));
}

TEST(MatchCommand, SetsErForceFieldsByProtocolNameAndFlagsByWord) {
  const auto base = run_match_json({"--realism", "rc2021"});
  const auto set = run_match_json({"--realism", "rc2021", "--realism-set", "stddev_ball_p=0.002",
                                   "--realism-set", "enable_invisible_ball=false", "--realism-set",
                                   "simulate_dribbling=true", "--realism-set", "command_delay=0.01",
                                   "--realism-set", "kick_direction_noise=0.05"});
  ASSERT_TRUE(base);
  ASSERT_TRUE(set);
  // The fields change the match.
  EXPECT_NE((*base)["trace_hash"], (*set)["trace_hash"]);
}

TEST(MatchCommand, TextSummaryWithoutJson) {
  const ProcessResult r = run_match({});
  EXPECT_EQ(r.exit_code, kExitOk) << r.describe();
  EXPECT_THAT(r.out, HasSubstr("score: blue"));
  EXPECT_THAT(r.out, HasSubstr("times real time"));
}

TEST(MatchCommand, SameSeedGivesTheSameTraceHashAndTrace) {
  // Vision noise makes the seed matter: the controllers see, and so do, what it draws.
  const TempDir dir;
  const std::filesystem::path first = dir.path() / "first.jsonl";
  const std::filesystem::path second = dir.path() / "second.jsonl";
  const std::vector<std::string> args = {"--seed", "7", "--realism", "realistic", "--trace"};
  auto first_args = args;
  first_args.push_back(first.string());
  auto second_args = args;
  second_args.push_back(second.string());
  const auto a = run_match_json(first_args);
  const auto b = run_match_json(second_args);
  ASSERT_TRUE(a && b);
  EXPECT_EQ((*a)["trace_hash"], (*b)["trace_hash"]);
  EXPECT_EQ((*a)["score"], (*b)["score"]);
  EXPECT_EQ((*a)["events"], (*b)["events"]);
  // Bit for bit (docs/architecture.md, "Determinism"): the traces themselves are identical.
  const std::string first_trace = read_text_file(first);
  EXPECT_FALSE(first_trace.empty());
  EXPECT_TRUE(first_trace == read_text_file(second)) << "the two traces differ";
}

TEST(MatchCommand, TraceHasOneLinePerTickAndStartsWithTheField) {
  const TempDir dir;
  const std::filesystem::path trace = dir.path() / "match.jsonl";
  const auto summary = run_match_json({"--trace", trace.string()});
  ASSERT_TRUE(summary);
  const std::vector<json> lines = parse_json_lines(read_text_file(trace));
  const double sim_seconds = (*summary)["sim_seconds"];
  EXPECT_EQ(lines.size(), static_cast<std::size_t>(std::lround(sim_seconds / kTickPeriod)));
  EXPECT_NEAR(static_cast<double>(lines.size()), kDuration / kTickPeriod, 1.0);
  ASSERT_FALSE(lines.empty());
  ASSERT_TRUE(lines.front().is_object());
  EXPECT_TRUE(lines.front().contains("field")) << "the first line describes the field";
  EXPECT_EQ(lines.front()["field"].value("division", ""), kDefaultDivision);
  double previous_t = 0.0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_TRUE(lines[i].is_object()) << "line " << i + 1 << " is not a JSON object";
    ASSERT_TRUE(lines[i].contains("t") && lines[i]["t"].is_number()) << "line " << i + 1;
    const double t = lines[i]["t"];
    EXPECT_NEAR(t - previous_t, kTickPeriod, 1e-9) << "line " << i + 1;
    previous_t = t;
    EXPECT_TRUE(lines[i].contains("ball")) << "line " << i + 1;
    EXPECT_TRUE(lines[i].contains("robots")) << "line " << i + 1;
  }
}

TEST(MatchCommand, LogIsAnSslLogFileWithVisionAndReferee) {
  const TempDir dir;
  const std::filesystem::path log = dir.path() / "match.log";
  const ProcessResult r = run_match({"--log", log.string()});
  ASSERT_EQ(r.exit_code, kExitOk) << r.describe();
  EXPECT_EQ(read_text_file(log).substr(0, kSslLogHeader.size()), kSslLogHeader);

  // The reader checks the header, the version and every message's framing.
  const std::vector<SslLogMessage> messages = read_ssl_log(log);
  int vision = 0;
  int referee = 0;
  std::int64_t previous_ns = 0;
  for (const SslLogMessage& m : messages) {
    EXPECT_GE(m.timestamp_ns, previous_ns) << "at byte " << m.offset;
    previous_ns = m.timestamp_ns;
    if (m.type == SslLogMessageType::kVision2014) {
      SSL_WrapperPacket packet;
      EXPECT_TRUE(packet.ParseFromString(m.data)) << "vision packet at byte " << m.offset;
      ++vision;
    } else if (m.type == SslLogMessageType::kReferee2013) {
      Referee message;
      EXPECT_TRUE(message.ParseFromString(m.data)) << "referee message at byte " << m.offset;
      ++referee;
    }
  }
  EXPECT_GT(vision, 0);
  EXPECT_GT(referee, 0);
}

/// A `susano match` command line that is wrong, and what the error message must name.
struct MatchErrorCase {
  std::string name;  // gtest case name
  std::vector<std::string> args;
  int exit_code = kExitUsage;
  std::vector<std::string> message_parts;  // each must appear in stderr
};

// gtest prints a failing case's parameter: show the command line, not its bytes.
void PrintTo(const MatchErrorCase& c, std::ostream* os) {
  *os << "susano match";
  for (const std::string& arg : c.args) *os << " " << arg;
}

class MatchError : public ::testing::TestWithParam<MatchErrorCase> {};

TEST_P(MatchError, ExitsWithAMessage) {
  const MatchErrorCase& c = GetParam();
  std::vector<std::string> argv = {"match"};
  argv.insert(argv.end(), c.args.begin(), c.args.end());
  const ProcessResult r = run_susano(argv);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.describe();
  for (const std::string& part : c.message_parts) EXPECT_THAT(r.err, HasSubstr(part));
}

// Directories that do not exist, so that the files cannot be created (even as root).
const std::string kUnwritableTrace = "/nonexistent/dir/x.jsonl";
const std::string kUnwritableLog = "/nonexistent/dir/x.log";
// A directory below a character device cannot be created by anyone.
const std::string kUncreatableRenderDir = "/dev/null/frames";

const MatchErrorCase kMatchErrors[] = {
    {"DivisionC", {"--division", "C"}, kExitUsage, {"--division", "C"}},
    {"UnknownBlueController", {"--blue", "nobody"}, kExitUsage, {"--blue", "nobody"}},
    {"UnknownYellowController", {"--yellow", "nobody"}, kExitUsage, {"--yellow", "nobody"}},
    {"UnknownRealism", {"--realism", "foo"}, kExitUsage, {"--realism", "foo"}},
    {"NegativeDuration", {"--duration", "-3"}, kExitUsage, {"--duration", "-3"}},
    {"NanDuration", {"--duration", "nan"}, kExitUsage, {"--duration", "nan"}},
    {"NanHalf", {"--half", "nan"}, kExitUsage, {"--half", "nan"}},
    {"NegativeSeed", {"--seed", "-1"}, kExitUsage, {"--seed", "-1"}},
    {"FractionalSeed", {"--seed", "1.5"}, kExitUsage, {"--seed"}},
    {"UnknownFlag", {"--bogus"}, kExitUsage, {"--bogus"}},
    {"UnknownBallPlacement", {"--ball-placement", "nobody"}, kExitUsage, {"--ball-placement"}},
    {"UnknownRealismField", {"--realism-set", "nope=1"}, kExitUsage, {"--realism-set", "nope"}},
    {"RealismFieldNan",
     {"--realism-set", "ball_noise=nan"},
     kExitUsage,
     {"--realism-set", "ball_noise", "nan"}},
    {"RealismFlagNotAWord",
     {"--realism-set", "enable_invisible_ball=maybe"},
     kExitUsage,
     {"--realism-set", "enable_invisible_ball", "maybe"}},
    {"RealismOverrideWithoutValue",
     {"--realism-set", "ball_noise"},
     kExitUsage,
     {"--realism-set", "name=value"}},
    {"UnwritableTrace",
     {"--duration", "1", "--trace", kUnwritableTrace},
     kExitFailure,
     {kUnwritableTrace}},
    {"UnwritableLog", {"--duration", "1", "--log", kUnwritableLog}, kExitFailure, {kUnwritableLog}},
    {"BadRenderSize",
     {"--duration", "1", "--render", kUncreatableRenderDir, "--render-size", "10x10"},
     kExitUsage,
     {"--render-size", "10x10"}},
    {"UncreatableRenderDirectory",
     {"--duration", "1", "--render", kUncreatableRenderDir},
     kExitFailure,
     {kUncreatableRenderDir}},
};

INSTANTIATE_TEST_SUITE_P(MatchCommand, MatchError, ::testing::ValuesIn(kMatchErrors),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace susano::cli_test
