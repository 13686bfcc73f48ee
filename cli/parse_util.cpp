#include "cli/parse_util.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

namespace susano::cli {

namespace {

// The whole of `text` as a finite double, or false.
bool parse_double(std::string_view text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

bool parse_int(std::string_view text, int& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

const CLI::Validator& finite_number() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        if (CLI::detail::lexical_cast(text, value) && std::isfinite(value)) return {};
        return "expected a finite number, got '" + text + "'";
      },
      "", "FINITE");
  return validator;
}

const CLI::Validator& unsigned_integer() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (!text.empty() && ec == std::errc() && ptr == end) return {};
        return "expected an integer from 0 to 18446744073709551615, got '" + text + "'";
      },
      "", "UNSIGNED");
  return validator;
}

Vec2 parse_point(const std::string& text, const std::string& flag) {
  const auto comma = text.find(',');
  double x = 0.0, y = 0.0;
  if (comma == std::string::npos || !parse_double(std::string_view(text).substr(0, comma), x) ||
      !parse_double(std::string_view(text).substr(comma + 1), y)) {
    throw CLI::ValidationError(flag, "expected X,Y in metres (e.g. -1.5,0.25), got '" + text + "'");
  }
  return {x, y};
}

std::pair<int, int> parse_size(const std::string& text, const std::string& flag) {
  constexpr int kMaxPixels = 8192;
  const auto x = text.find('x');
  int w = 0, h = 0;
  if (x == std::string::npos || !parse_int(std::string_view(text).substr(0, x), w) ||
      !parse_int(std::string_view(text).substr(x + 1), h) || w < 16 || h < 16 || w > kMaxPixels ||
      h > kMaxPixels) {
    throw CLI::ValidationError(
        flag,
        "expected WIDTHxHEIGHT in pixels between 16 and 8192 (e.g. 1280x960), got '" + text + "'");
  }
  return {w, h};
}

}  // namespace susano::cli
