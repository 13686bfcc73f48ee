// Reading scenario files (protobuf text format, schema common/proto/scenario.proto): the syntax,
// then every value against the field, the rules and the controller registry. A bad file gets one
// message naming the file, line and column and what was expected.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "scenario.pb.h"
#include "scenarios/controller_registry.h"
#include "scenarios/scripts/robot_script.h"
#include "sim/realism.h"

namespace susano::scenarios {

/// A place in a file (1-based line and column; 0 when not known).
struct FileLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:column" (or less when not known).
  std::string to_string() const;
};

/// A bad scenario file: what() is "FILE:LINE:COLUMN: error: MESSAGE".
class ScenarioFileError : public std::runtime_error {
 public:
  ScenarioFileError(FileLocation where, const std::string& message);
  const FileLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  FileLocation where_;
  std::string message_;
};

/// How one team is driven.
struct TeamPlan {
  /// The registry's controller, or nullptr for per-robot scripts (or an unknown controller in
  /// an expected-to-fail scenario: see missing_controller).
  const ControllerInfo* controller = nullptr;
  std::vector<ParamSetting> settings;  // checked against the controller's specs
  std::vector<RobotScript> scripts;    // without a controller: one per listed robot
  /// An expected-to-fail scenario may name a controller this build lacks (the AI before it
  /// lands): its name, and the run fails as expected.
  std::string missing_controller;
};

/// A checked scenario, with everything the runner needs resolved.
struct Scenario {
  std::string path;  // as given to load_scenario
  susano::scenario::Scenario file;
  FieldGeometry field;
  sim::Realism realism;
  BallModelParams ball_model;
  TeamPlan blue;
  TeamPlan yellow;
  std::vector<int> expectation_lines;  // 1-based line of each `expect`
  std::vector<std::string> warnings;   // "FILE:LINE:COLUMN: warning: ..."

  const TeamPlan& team(TeamColor color) const { return color == TeamColor::kBlue ? blue : yellow; }
  bool expected_to_fail() const { return !file.expected_to_fail().empty(); }
};

/// Reads and checks the file at `path`. Throws ScenarioFileError for the first problem
/// (including a file that cannot be read).
Scenario load_scenario(const std::string& path, const ControllerRegistry& registry);
/// The same for text already in memory; `path` only names it in messages.
Scenario parse_scenario(std::string_view text, const std::string& path,
                        const ControllerRegistry& registry);

/// The scenario files under each of `paths`: a file as it is, a directory searched recursively
/// for *.scenario files, sorted by path. Throws ScenarioFileError for a path that does not
/// exist or a directory without any.
std::vector<std::string> find_scenario_files(const std::vector<std::string>& paths);

/// One expectation written out on a line ("eventually pass_completed { from { team: BLUE } }").
std::string describe(const susano::scenario::Expectation& expectation);
/// One predicate written out on a line.
std::string describe(const susano::scenario::Predicate& predicate);

}  // namespace susano::scenarios
