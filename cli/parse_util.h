// Parsing helpers shared by the subcommands; errors are CLI11 validation errors naming the flag.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "common/geometry.h"

namespace susano::cli {

/// Rejects NaN and infinities. Put it before CLI::Range on floating-point options: every
/// comparison with NaN is false, so CLI::Range alone lets "nan" through.
const CLI::Validator& finite_number();

/// Accepts decimal integers from 0 to 2^64 - 1 only. CLI11 alone converts "-1" for an unsigned
/// option to 2^64 - 1 without a word.
const CLI::Validator& unsigned_integer();

/// Parses "X,Y" (metres) into a point; throws CLI::ValidationError naming `flag` otherwise.
Vec2 parse_point(const std::string& text, const std::string& flag);

/// Parses "WxH" into a width and height in pixels; throws CLI::ValidationError naming `flag`.
std::pair<int, int> parse_size(const std::string& text, const std::string& flag);

}  // namespace susano::cli
