// `sasim study STUDY.toml`: a Monte-Carlo grid of twin runs, tables and figures in one folder.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>
#include <unistd.h>

#include "commands.h"
#include "sim/io/results.h"
#include "sim/io/scenario_file.h"
#include "study/study.h"

namespace sasim::cli {

Runner add_study_command(CLI::App& app) {
  struct Options {
    std::string study;
    std::string out;
    unsigned jobs = 0;
    std::optional<std::size_t> replications;
    bool quiet = false;
    std::optional<std::size_t> detail;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("study", "Run a study grid (demand x penetration x acceleration x predictor) as twin runs");
  cmd->add_option("study", opt->study, "Study file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opt->out, "Output folder (default: results/<study name>)");
  cmd->add_option("--jobs,-j", opt->jobs, "Worker threads (default: all cores); results do not depend on it");
  cmd->add_option("--replications,-r", opt->replications, "Override the study's number of replications")->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet,-q", opt->quiet, "No progress display");
  cmd->add_option("--detail-replication", opt->detail,
                  "Replication whose PCD points, SPaT predictions and ATSPM logs are written (default: the study's, 0)");
  return [opt]() -> int {
    study::StudySpec spec;
    try {
      spec = study::load_study(opt->study);
      sim::io::load_scenario_file(spec.network);
    } catch (const sim::io::ScenarioError& e) {
      std::cerr << e.what() << '\n';
      return 1;
    }
    if (opt->replications) spec.replications = *opt->replications;
    if (opt->detail) spec.detail_replication = *opt->detail;
    if (spec.detail_replication >= spec.replications) {
      std::cerr << "--detail-replication: must be below the number of replications (" << spec.replications << ")\n";
      return 1;
    }
    const unsigned jobs = opt->jobs ? opt->jobs : std::max(1u, std::thread::hardware_concurrency());
    const std::string out = opt->out.empty() ? "results/" + spec.name : opt->out;
    const bool tty = !opt->quiet && ::isatty(2);
    const auto t0 = std::chrono::steady_clock::now();
    auto progress = [&](std::size_t done, std::size_t total) {
      if (!tty) return;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta = done ? el * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
      std::fprintf(stderr, "\r  %zu / %zu replications, %.0f s elapsed, ~%.0f s left   ", done, total, el, eta);
      if (done == total) std::fprintf(stderr, "\n");
    };
    std::cout << "study " << spec.name << ": " << spec.replications << " replications per cell on " << jobs << " thread"
              << (jobs > 1 ? "s" : "") << '\n';
    const study::StudyResult r = study::run_study(spec, jobs, progress);
    const std::filesystem::path plot = std::filesystem::path(SASIM_SOURCE_DIR) / "tools/plot/plot_study.py";
    study::write_study(r, out, plot);
    std::cout << "  " << r.cells.size() << " cells, wall time " << sim::io::fixed(r.wall_s, 1) << " s\n"
              << "  report: " << (std::filesystem::path(out) / "report.md").string() << '\n';
    return 0;
  };
}

}  // namespace sasim::cli
