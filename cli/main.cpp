// The `susano` command: one executable, one subcommand per job.
#include <iostream>
#include <string>

#include "cli/command.h"
#include "common/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Susano: a RoboCup Small Size League simulator and team AI.", "susano"};
  app.set_version_flag("--version", std::string("susano ") + susano::kVersion);
  app.require_subcommand(0, 1);
  app.fallthrough(false);

  int exit_code = 0;
  susano::cli::add_ball_command(app, exit_code);
  susano::cli::add_match_command(app, exit_code);
  susano::cli::add_render_command(app, exit_code);
  susano::cli::add_scenario_command(app, exit_code);
  susano::cli::add_bench_command(app, exit_code);
  susano::cli::add_serve_command(app, exit_code);

  // CLI11 would only say "A subcommand is required" for a misspelt subcommand: name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->check_name(argv[1]);
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "susano: unknown subcommand '" << argv[1] << "' (subcommands: " << names
                << ")\n";
      return susano::cli::kExitUsage;
    }
  }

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
  if (app.get_subcommands().empty()) {
    std::cerr << app.help() << "\nsusano: a subcommand is required\n";
    return susano::cli::kExitUsage;
  }
  return exit_code;
}
