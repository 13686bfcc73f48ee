// Parsing helpers shared by the subcommands; errors are CLI11 validation errors naming the flag.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

namespace susano::cli {

/// Parses "X,Y" (metres) into a point; throws CLI::ValidationError naming `flag` otherwise.
Eigen::Vector2d parse_point(const std::string& text, const std::string& flag);

/// Parses "WxH" into a width and height in pixels; throws CLI::ValidationError naming `flag`.
std::pair<int, int> parse_size(const std::string& text, const std::string& flag);

}  // namespace susano::cli
