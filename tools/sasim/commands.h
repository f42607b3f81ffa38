#pragma once
// Subcommands of the sasim tool. Each registers its options on the app and returns the
// function that runs it (exit code).
#include <CLI/CLI.hpp>
#include <functional>

namespace sasim::cli {

using Runner = std::function<int()>;

Runner add_run_command(CLI::App& app);
Runner add_study_command(CLI::App& app);
Runner add_export_command(CLI::App& app);
Runner add_validate_command(CLI::App& app);
Runner add_import_command(CLI::App& app);

}  // namespace sasim::cli
