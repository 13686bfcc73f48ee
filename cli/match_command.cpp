// `susano match`: placeholder until its issue lands.
#include <iostream>

#include "cli/command.h"

namespace susano::cli {

void add_match_command(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("match", "(not in this version yet)");
  sub->allow_extras();
  sub->callback([&exit_code] {
    std::cerr << "susano match: not available in this version of Susano yet\n";
    exit_code = kExitFailure;
  });
}

}  // namespace susano::cli
