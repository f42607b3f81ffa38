#pragma once
// Distribution check: many seeds of one scenario on each side (sasim with keyed random numbers,
// SUMO with its own), compared by the mean over seeds of each run's figures, against stated
// tolerances, with Welch's two-sample t-test on the per-run values.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/world.h"
#include "validation/runs.h"

namespace sasim::validation {

/// Mean, standard deviation and size of a sample.
struct Sample {
  double mean = 0.0;
  double sd = 0.0;
  std::size_t n = 0;
};
Sample sample_of(const std::vector<double>& x);

/// Two-sided p-value of Welch's t-test for equal means (1 when both samples are constant and
/// equal, 0 when they are constant and differ).
double welch_p_value(const std::vector<double>& a, const std::vector<double>& b);

/// Regularized incomplete beta function I_x(a, b).
double incomplete_beta(double x, double a, double b);

struct Demand {
  std::string name;
  double probability_per_s = 0.0;  ///< every flow's arrival probability per second
};

/// How a figure is compared.
enum class ToleranceKind : std::uint8_t {
  relative,  ///< |sasim - SUMO| / SUMO
  absolute,  ///< |sasim - SUMO| in the figure's unit
  points,    ///< shares, |sasim - SUMO| in percentage points
};

struct MetricSpec {
  std::string name;
  std::string unit;
  ToleranceKind kind = ToleranceKind::relative;
  double tolerance = 0.03;  ///< 0.03 = 3 % (relative), 0.5 s (absolute), 3 points as 3.0
  std::function<double(const RunMetrics&)> value;
};

/// The figures of the issue with their tolerances: travel and waiting time 3 %, phase-0 green
/// 0.5 s, gap-out / max-out shares 3 points, throughput and total fuel 3 %.
std::vector<MetricSpec> default_metrics();

struct MetricCheck {
  std::string metric, unit;
  ToleranceKind kind = ToleranceKind::relative;
  Sample sasim, sumo;
  double difference = 0.0;     ///< in the tolerance's terms (fraction, unit, or points)
  double tolerance = 0.0;      ///< the stated tolerance, or the noise allowance when that is larger
  bool noise_limited = false;  ///< the tolerance was widened to the seeds' standard error
  double p_value = 1.0;
  bool pass = false;
};

struct DistributionOptions {
  std::filesystem::path scenario;
  std::string signal = "C";
  std::vector<Demand> demands = {{"low", 1.0 / 40.0}, {"medium", 0.1}, {"high", 1.0 / 3.0}};
  int seeds = 40;  ///< per side
  /// > 0: a check also passes within this many standard errors of the difference (for runs with
  /// few seeds, where the stated tolerances are below the sampling noise); 0: stated tolerances.
  double noise_sigmas = 0.0;
  std::uint64_t first_seed = 1;
  double duration_s = 3600.0;
  /// sasim's merge model for the checks; the other one is run and reported alongside.
  sim::MergeModel merge = sim::MergeModel::none;
  bool compare_other_merge = true;
  unsigned jobs = 1;
  std::filesystem::path work_dir;  ///< SUMO runs go in sub-folders, removed after reading
  std::function<void(const std::string&)> progress;
};

struct DemandResult {
  Demand demand;
  std::vector<RunMetrics> sumo, sasim, sasim_other;
  std::vector<MetricCheck> checks;        ///< sasim (options.merge) vs SUMO
  std::vector<MetricCheck> other_checks;  ///< sasim (the other merge model) vs SUMO, reported only
  double sumo_collisions_per_run = 0.0;
  double sumo_teleports_per_run = 0.0;
};

/// The scenario with every flow's probability set to the demand's.
sim::Scenario at_demand(const sim::Scenario& sc, const Demand& d);

/// SUMO export settings of the distribution check (SUMO's defaults otherwise).
sim::io::SumoExportOptions distribution_export_options(std::uint64_t seed);

std::vector<DemandResult> run_distribution_check(const DistributionOptions& options);

/// Compares two sets of runs metric by metric; see DistributionOptions::noise_sigmas.
std::vector<MetricCheck> compare_runs(const std::vector<RunMetrics>& sasim, const std::vector<RunMetrics>& sumo,
                                      const std::vector<MetricSpec>& metrics, double noise_sigmas = 0.0);

/// Runs `tasks` on `jobs` threads (at least one); the first exception is rethrown.
void run_parallel(std::vector<std::function<void()>> tasks, unsigned jobs);

}  // namespace sasim::validation
