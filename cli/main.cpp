// The `susano` command: one executable, one subcommand per job.
#include <iostream>

#include "cli/command.h"
#include "common/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Susano: a RoboCup Small Size League simulator and team AI.", "susano"};
  app.set_version_flag("--version", std::string("susano ") + susano::kVersion);
  app.require_subcommand(1);
  app.fallthrough(false);

  int exit_code = 0;
  susano::cli::add_ball_command(app, exit_code);
  susano::cli::add_match_command(app, exit_code);
  susano::cli::add_render_command(app, exit_code);
  susano::cli::add_scenario_command(app, exit_code);
  susano::cli::add_bench_command(app, exit_code);
  susano::cli::add_serve_command(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "susano: " << e.what() << "\n";
    std::cerr << "Run 'susano --help' for the subcommands, or 'susano SUBCOMMAND --help'.\n";
    return susano::cli::kExitUsage;
  }
  return exit_code;
}
