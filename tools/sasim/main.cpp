#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"sasim: corridor simulator for actuated signals, phase prediction and speed advisory"};
  app.require_subcommand(1);
  sasim::cli::Runner run = sasim::cli::add_run_command(app);
  CLI11_PARSE(app, argc, argv);
  try {
    if (app.got_subcommand("run")) return run();
  } catch (const std::exception& e) {
    std::cerr << "sasim: " << e.what() << '\n';
    return 1;
  }
  return 2;
}
