// How the `susano` subcommands plug into the one executable: each file registers its own.
#pragma once

#include <CLI/CLI.hpp>

namespace susano::cli {

/// Exit code for usage errors (unknown subcommand, bad flag or value).
inline constexpr int kExitUsage = 2;
/// Exit code for failures after the arguments were accepted (unreadable file, failed run).
inline constexpr int kExitFailure = 1;

/// Each subcommand adds itself to the app and sets its callback; the callback returns the
/// process exit code through `exit_code`.
void add_ball_command(CLI::App& app, int& exit_code);
void add_match_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_scenario_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_serve_command(CLI::App& app, int& exit_code);

}  // namespace susano::cli
