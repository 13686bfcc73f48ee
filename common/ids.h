// Team colours, robot identities and divisions: the names every module shares.
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <string_view>

namespace susano {

/// The two teams, named by the colour of their centre marker as in SSL-Vision.
enum class TeamColor : std::uint8_t { kBlue, kYellow };

/// Both colours in a fixed order, for deterministic iteration.
inline constexpr TeamColor kTeamColors[] = {TeamColor::kBlue, TeamColor::kYellow};

constexpr TeamColor opponent(TeamColor team) {
  return team == TeamColor::kBlue ? TeamColor::kYellow : TeamColor::kBlue;
}

/// "blue" or "yellow", as used in traces and on the command line.
constexpr std::string_view to_string(TeamColor team) {
  return team == TeamColor::kBlue ? "blue" : "yellow";
}

/// Parses "blue" or "yellow"; anything else is nullopt.
constexpr std::optional<TeamColor> team_color_from_string(std::string_view name) {
  if (name == "blue") return TeamColor::kBlue;
  if (name == "yellow") return TeamColor::kYellow;
  return std::nullopt;
}

/// A robot is known by its team and its pattern id (0..15).
struct RobotId {
  TeamColor team = TeamColor::kBlue;
  std::uint32_t id = 0;
  auto operator<=>(const RobotId&) const = default;
};

/// The largest robot pattern id SSL-Vision reports.
inline constexpr std::uint32_t kMaxRobotId = 15;
/// How many robot ids a team has (0..kMaxRobotId): the size of every per-id table.
inline constexpr std::uint32_t kRobotIdsPerTeam = kMaxRobotId + 1;
/// How many robots both teams can have: the size of a table over every robot of a match.
inline constexpr std::uint32_t kRobotSlots = 2 * kRobotIdsPerTeam;

/// A robot's index in a table of kRobotSlots (blue's ids first); `id.id` must be a valid id.
constexpr std::uint32_t robot_slot(RobotId id) {
  return static_cast<std::uint32_t>(id.team) * kRobotIdsPerTeam + id.id;
}

/// SSL divisions; geometry presets exist for both.
enum class Division : std::uint8_t { kA, kB };

constexpr std::string_view to_string(Division division) {
  return division == Division::kA ? "A" : "B";
}

constexpr std::optional<Division> division_from_string(std::string_view name) {
  if (name == "A" || name == "a") return Division::kA;
  if (name == "B" || name == "b") return Division::kB;
  return std::nullopt;
}

}  // namespace susano
