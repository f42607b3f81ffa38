#pragma once
// `sasim validate`: the exact-mode cases, the distribution check on the simple network, the
// SUMO reference figures of the issue and a wall-time comparison, written as one Markdown report.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "validation/distribution.h"
#include "validation/exact.h"

namespace sasim::validation {

struct ValidationOptions {
  std::filesystem::path validation_dir;  ///< the repository's validation/ folder (scenarios/)
  std::filesystem::path work_dir;        ///< SUMO's files; empty: a temporary folder, removed at the end
  int seeds = 40;                        ///< distribution check, per side and demand
  double noise_sigmas = 0.0;             ///< see DistributionOptions::noise_sigmas
  bool reduced_exact = false;            ///< two seeds per exact case instead of three
  bool exact = true;
  bool distribution = true;
  bool reference = true;  ///< SUMO at seed 42 against the issue's figures
  bool timing = true;
  unsigned jobs = 1;
  std::function<void(const std::string&)> progress;
};

/// SUMO 1.15 figures quoted in the issue for networks/simple-intersection.toml's program.
struct ReferenceFigures {
  std::string demand;
  double mean_travel_time_s;
  double mean_green_s;
  int gap_outs;
  int max_outs;
};
std::vector<ReferenceFigures> issue_reference_figures();

struct ReferenceRow {
  ReferenceFigures issue;
  RunMetrics sumo;  ///< our export of the sibling scenario, seed 42
};

struct TimingResult {
  std::string scenario;
  double sasim_wall_s = 0.0;  ///< building and running the simulation (median of the repeats)
  double sumo_wall_s = 0.0;   ///< the sumo process: loading, simulation, tripinfo output
  double sumo_loop_s = -1.0;  ///< SUMO's own "Duration" of its simulation loop
  std::int64_t sasim_vehicle_steps = 0;
  int repeats = 0;
};

struct ValidationReport {
  std::string sumo_version;
  std::string machine;
  ValidationOptions options;
  ExactTolerance exact_tolerance;
  std::vector<ExactResult> exact;
  std::vector<ExactResult> merge_residual;  ///< turning traffic: where exact agreement ends
  DistributionOptions distribution_options;
  std::vector<DemandResult> distribution;
  std::vector<ReferenceRow> reference;
  TimingResult timing;
  double wall_s = 0.0;
  /// Judged checks (exact cases and distribution metrics) and how many of them failed.
  struct CheckCount {
    int checks = 0;
    int failed = 0;
  };
  CheckCount count() const;
  bool passed() const;
};

/// Runs everything the options ask for. Throws std::runtime_error when sumo or netconvert is
/// not on PATH.
ValidationReport run_validation(const ValidationOptions& options);

/// The report as Markdown: every check with its measured values, tolerance and result.
std::string report_markdown(const ValidationReport& r);

}  // namespace sasim::validation
