// Checks of numbers that come from outside (configurations, files, packets, the command line), in
// one wording, with the numbers written so that they read back exactly.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace susano {

/// `x` in the shortest text that reads back to the same double ("50", "0.1", "1e-09", "-inf",
/// "nan"): never rounded, so a message never says "got 0.000000" for 1e-7.
std::string number_text(double x);

/// True when `x` is finite and greater than 0.
bool is_positive(double x);
/// True when `x` is finite and not negative.
bool is_non_negative(double x);

/// Nothing when is_positive(value), else "NAME must be positive and finite, got VALUE".
std::optional<std::string> positive_problem(std::string_view name, double value);
/// Nothing when is_non_negative(value), else "NAME must be non-negative and finite, got VALUE".
std::optional<std::string> non_negative_problem(std::string_view name, double value);

/// True when `value` is above `limit` by more than the rounding of a value computed from parts
/// (a speed from its components, a distance from coordinates): a relative 1e-12, far below any
/// physical meaning and far above a few units in the last place. NaN exceeds every limit.
bool exceeds_limit(double value, double limit);

}  // namespace susano
