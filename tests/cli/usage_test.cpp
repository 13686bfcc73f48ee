// Tests of the `susano` command line as a whole: version, help, and usage errors (exit code 2
// with a message that names what was wrong).
#include <ostream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/field_geometry.h"
#include "common/version.h"
#include "tests/cli/susano_process.h"

namespace susano::cli_test {
namespace {

using ::testing::HasSubstr;

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;  // cli/command.h: kExitUsage

// The subcommands issue 2 asks for; later issues fill them in.
const std::vector<std::string> kSubcommands = {"match", "scenario", "render",
                                               "bench", "ball",     "serve"};

TEST(SusanoUsage, VersionPrintsNameAndVersion) {
  const ProcessResult r = run_susano({"--version"});
  EXPECT_EQ(r.exit_code, kExitOk) << r.describe();
  EXPECT_EQ(r.out, std::string("susano ") + kVersion + "\n");
}

TEST(SusanoUsage, HelpListsEverySubcommand) {
  const ProcessResult r = run_susano({"--help"});
  EXPECT_EQ(r.exit_code, kExitOk) << r.describe();
  EXPECT_THAT(r.out, HasSubstr("Usage: susano"));
  for (const std::string& name : kSubcommands) {
    // Each subcommand starts a line of the help's "Subcommands:" list.
    EXPECT_THAT(r.out, HasSubstr("\n  " + name + " ")) << "missing from --help: " << name;
  }
}

class SubcommandHelp : public ::testing::TestWithParam<std::string> {};

TEST_P(SubcommandHelp, ExitsZeroAndShowsUsage) {
  const ProcessResult r = run_susano({GetParam(), "--help"});
  EXPECT_EQ(r.exit_code, kExitOk) << r.describe();
  EXPECT_THAT(r.out, HasSubstr("Usage: susano " + GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Susano, SubcommandHelp, ::testing::ValuesIn(kSubcommands),
                         [](const auto& info) { return info.param; });

/// A command line that is wrong, and what the error message must say about it.
struct UsageErrorCase {
  std::string name;  // gtest case name
  std::vector<std::string> args;
  std::vector<std::string> message_parts;  // each must appear in stderr
};

// gtest prints a failing case's parameter: show the command line, not its bytes.
void PrintTo(const UsageErrorCase& c, std::ostream* os) {
  *os << "susano";
  for (const std::string& arg : c.args) *os << " " << arg;
}

class UsageError : public ::testing::TestWithParam<UsageErrorCase> {};

TEST_P(UsageError, ExitsTwoNamingTheProblem) {
  const UsageErrorCase& c = GetParam();
  const ProcessResult r = run_susano(c.args);
  EXPECT_EQ(r.exit_code, kExitUsage) << r.describe();
  for (const std::string& part : c.message_parts) EXPECT_THAT(r.err, HasSubstr(part));
  // A usage error is reported, not printed as if it were output.
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("\"model\"")));
}

// How far outside the carpet [m] the rejected kick points lie.
constexpr double kOutsideMargin = 0.05;

std::string point_arg(double x, double y) {
  return std::to_string(x) + "," + std::to_string(y);
}

std::vector<UsageErrorCase> usage_errors() {
  const FieldGeometry a = FieldGeometry::division_a();
  const FieldGeometry b = FieldGeometry::division_b();
  return {
      {"NoSubcommand", {}, {"subcommand is required"}},
      {"UnknownSubcommand", {"nope"}, {"unknown subcommand 'nope'", "ball"}},
      {"UnknownTopLevelFlag", {"--nope"}, {"--nope"}},
      {"UnknownBallFlag", {"ball", "--speed", "2", "--bogus"}, {"--bogus"}},
      {"BallWithoutSpeed", {"ball"}, {"--speed", "required"}},
      {"SpeedNegative", {"ball", "--speed", "-1"}, {"--speed", "-1"}},
      {"SpeedNotANumber", {"ball", "--speed", "fast"}, {"--speed"}},
      {"AngleAbove89", {"ball", "--speed", "2", "--angle", "95"}, {"--angle", "95"}},
      {"FromNotANumber", {"ball", "--speed", "2", "--from", "1,x"}, {"--from", "1,x"}},
      {"FromWithoutComma", {"ball", "--speed", "2", "--from", "1"}, {"--from"}},
      {"DivisionC", {"ball", "--speed", "2", "--division", "C"}, {"--division", "C"}},
      {"ModelUnknown", {"ball", "--speed", "2", "--model", "foo"}, {"--model", "foo"}},
      {"DurationNegative", {"ball", "--speed", "2", "--duration", "-3"}, {"--duration"}},
      // NaN compares false with every bound, so a plain range check lets it through.
      {"SpeedNan", {"ball", "--speed", "nan"}, {"--speed", "nan"}},
      {"AngleNan", {"ball", "--speed", "2", "--angle", "nan"}, {"--angle", "nan"}},
      {"DirectionNan", {"ball", "--speed", "2", "--direction", "nan"}, {"--direction", "nan"}},
      {"DurationNan", {"ball", "--speed", "2", "--duration", "nan"}, {"--duration", "nan"}},
      {"FromBeyondGoalLineWall",
       {"ball", "--speed", "2", "--from", point_arg(a.carpet_half_length() + kOutsideMargin, 0)},
       {"--from", "field walls"}},
      {"FromBeyondTouchLineWall",
       {"ball", "--speed", "2", "--from", point_arg(0, -a.carpet_half_width() - kOutsideMargin)},
       {"--from", "field walls"}},
      // Division B is smaller: a point inside A's walls can be outside B's.
      {"FromOutsideDivisionBWalls",
       {"ball", "--speed", "2", "--division", "B", "--from",
        point_arg(b.carpet_half_length() + kOutsideMargin, 0)},
       {"--from", "Division B"}},
  };
}

INSTANTIATE_TEST_SUITE_P(Susano, UsageError, ::testing::ValuesIn(usage_errors()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace susano::cli_test
