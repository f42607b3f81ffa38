// `sasim study STUDY.toml`: a Monte-Carlo grid of twin runs, tables and figures in one folder.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>
#include <unistd.h>

#include "commands.h"
#include "sim/io/results.h"
#include "sim/io/scenario_file.h"
#include "study/shard.h"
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
    std::string shard;
    std::vector<std::string> merge_dirs;
    std::string merge_study;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("study", "Run a study grid (demand x penetration x acceleration x predictor) as twin runs");
  // The study file is required unless the `merge` subcommand is given (checked when run).
  cmd->add_option("study", opt->study, "Study file (TOML)")->check(CLI::ExistingFile);
  cmd->add_option("--shard", opt->shard,
                  "Run only slice K of N (K/N, 0 <= K < N) and write it for `sasim study merge`");
  CLI::App* merge = cmd->add_subcommand("merge", "Combine the shard folders of one study into its outputs");
  merge->add_option("dirs", opt->merge_dirs, "Shard folders (every slice 0..N-1 once)")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", opt->out, "Output folder (default: results/<study name>)");
  merge->add_option("--study", opt->merge_study, "The study file, if not where the shards ran it")
      ->check(CLI::ExistingFile);
  merge->add_flag("--quiet,-q", opt->quiet, "Print nothing but errors");
  cmd->add_option("--out", opt->out, "Output folder (default: results/<study name>)");
  cmd->add_option("--jobs,-j", opt->jobs, "Worker threads (default: all cores); results do not depend on it");
  cmd->add_option("--replications,-r", opt->replications, "Override the study's number of replications")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet,-q", opt->quiet, "No progress display");
  cmd->add_option(
      "--detail-replication", opt->detail,
      "Replication whose PCD points, SPaT predictions and ATSPM logs are written (default: the study's, 0)");
  return [opt, merge]() -> int {
    const std::filesystem::path plot = std::filesystem::path(SASIM_SOURCE_DIR) / "tools/plot/plot_study.py";
    if (merge->parsed()) {
      study::StudyResult r;
      try {
        std::vector<std::filesystem::path> dirs(opt->merge_dirs.begin(), opt->merge_dirs.end());
        r = study::merge_shards(
            dirs, opt->merge_study.empty() ? std::nullopt : std::optional<std::filesystem::path>(opt->merge_study));
      } catch (const sim::io::ScenarioError& e) {
        std::cerr << e.what() << '\n';
        return 1;
      }
      const std::string out = opt->out.empty() ? "results/" + r.spec.name : opt->out;
      study::write_study(r, out, plot);
      if (!opt->quiet)
        std::cout << "study " << r.spec.name << ": " << opt->merge_dirs.size() << " shards merged, " << r.cells.size()
                  << " cells\n"
                  << "  report: " << (std::filesystem::path(out) / "report.md").string() << '\n';
      return 0;
    }
    if (opt->study.empty()) {
      std::cerr << "sasim study: a study file is required (or `sasim study merge DIR...`)\n";
      return 1;
    }
    study::ShardSlice shard;
    bool sharded = !opt->shard.empty();
    if (sharded) {
      try {
        shard = study::parse_shard(opt->shard);
      } catch (const std::invalid_argument& e) {
        std::cerr << "sasim study: " << e.what() << '\n';
        return 1;
      }
    }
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
    const std::string out = !opt->out.empty() ? opt->out
                            : sharded ? "results/" + spec.name + "-shard-" + std::to_string(shard.index) + "-of-" +
                                            std::to_string(shard.count)
                                      : "results/" + spec.name;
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
              << (jobs > 1 ? "s" : "");
    if (sharded) std::cout << ", slice " << shard.index << "/" << shard.count;
    std::cout << '\n';
    const study::StudyResult r = study::run_study(spec, jobs, progress, shard);
    if (sharded)
      study::write_shard(r, out);
    else
      study::write_study(r, out, plot);
    const double rate = r.wall_s > 0 ? static_cast<double>(r.vehicle_steps) / r.wall_s : 0.0;
    std::cout << "  " << r.cells.size() << " cells";
    if (sharded) std::cout << ", " << r.items.size() << " of " << study::work_items(spec).size() << " work items";
    std::cout << ", wall time " << sim::io::fixed(r.wall_s, 1) << " s, " << sim::io::fixed(rate / 1e6, 2)
              << " M vehicle-steps/s (" << r.vehicle_steps << " vehicle-steps)\n";
    if (sharded)
      std::cout << "  shard: " << (std::filesystem::path(out) / study::kShardManifest).string() << '\n';
    else
      std::cout << "  report: " << (std::filesystem::path(out) / "report.md").string() << '\n';
    return 0;
  };
}

}  // namespace sasim::cli
