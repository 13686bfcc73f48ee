#include "common/number_checks.h"

#include <charconv>
#include <cmath>

namespace susano {

namespace {

/// Relative slack of exceeds_limit: rounding of a few operations on doubles is about 1e-16 per
/// operation; no limit in Susano means anything at 1e-12.
constexpr double kRelativeRounding = 1e-12;
/// Room for the longest shortest form of a double ("-2.2250738585072014e-308").
constexpr int kNumberTextSize = 32;

}  // namespace

std::string number_text(double x) {
  char buffer[kNumberTextSize];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  if (ec != std::errc()) return "?";  // cannot happen with the buffer above
  return std::string(buffer, end);
}

bool is_positive(double x) {
  return std::isfinite(x) && x > 0.0;
}

bool is_non_negative(double x) {
  return std::isfinite(x) && x >= 0.0;
}

std::optional<std::string> positive_problem(std::string_view name, double value) {
  if (is_positive(value)) return std::nullopt;
  return std::string(name) + " must be positive and finite, got " + number_text(value);
}

std::optional<std::string> non_negative_problem(std::string_view name, double value) {
  if (is_non_negative(value)) return std::nullopt;
  return std::string(name) + " must be non-negative and finite, got " + number_text(value);
}

bool exceeds_limit(double value, double limit) {
  return !(value <= limit + std::abs(limit) * kRelativeRounding);
}

}  // namespace susano
