#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"sasim: corridor simulator for actuated signals, phase prediction and speed advisory"};
  app.require_subcommand(1);
  const sasim::cli::Runner run = sasim::cli::add_run_command(app);
  const sasim::cli::Runner study = sasim::cli::add_study_command(app);
  const sasim::cli::Runner export_sumo = sasim::cli::add_export_command(app);
  const sasim::cli::Runner validate = sasim::cli::add_validate_command(app);
  const sasim::cli::Runner import_sumo = sasim::cli::add_import_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and succeeds; every other command-line error (a missing file included) is
    // an error like any other: status 1.
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("study")) return study();
    if (app.got_subcommand("export-sumo")) return export_sumo();
    if (app.got_subcommand("validate")) return validate();
    if (app.got_subcommand("import-sumo")) return import_sumo();
  } catch (const std::exception& e) {
    std::cerr << "sasim: " << e.what() << '\n';
    return 1;
  }
  return 2;
}
