// `susano render`: placeholder until its issue lands.
#include <iostream>

#include "cli/command.h"

namespace susano::cli {

void add_render_command(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("render", "(not in this version yet)");
  sub->allow_extras();
  sub->callback([&exit_code] {
    std::cerr << "susano render: not available in this version of Susano yet\n";
    exit_code = kExitFailure;
  });
}

}  // namespace susano::cli
