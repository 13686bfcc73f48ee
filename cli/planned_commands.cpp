// Subcommands whose issues are still open: they exist so that `susano --help` shows the whole
// tool, and say clearly that this version cannot run them yet.
#include <iostream>
#include <string>

#include "cli/command.h"

namespace susano::cli {
namespace {

void add_planned(CLI::App& app, int& exit_code, const std::string& name, const std::string& what) {
  CLI::App* sub = app.add_subcommand(name, what + " (not in this version yet)");
  sub->allow_extras();
  sub->callback([&exit_code, name] {
    std::cerr << "susano " << name << ": not available in this version of Susano yet\n";
    exit_code = kExitFailure;
  });
}

}  // namespace

void add_serve_command(CLI::App& app, int& exit_code) {
  add_planned(app, exit_code, "serve", "Serve the simulator over the SSL simulation protocol");
}

}  // namespace susano::cli
