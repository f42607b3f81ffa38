#pragma once
// Monte-Carlo studies: a grid of demand x penetration x acceleration scenario x predictor, each
// cell run as twin pairs over R replications, in parallel, with results independent of the
// number of worker threads.
#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.h"
#include "study/twin.h"

namespace sasim::study {

/// Reference figures from the paper for the report, keyed like the grid.
struct PaperReference {
  std::vector<double> demand_per_s;               ///< rows
  std::vector<double> penetration;                ///< columns
  std::vector<std::vector<double>> cars;          ///< simulated equipped cars per cell
  std::vector<std::vector<double>> mismatches;    ///< Table II
  std::vector<std::vector<double>> accuracy_pct;  ///< Table III style, if given
  std::string note;
  /// Per-intersection layout (the paper's Table III, complex network): the paper's
  /// intersection k + 1 is served signal `intersections[k]`, of demand level `demand_level[k]`
  /// (low, medium or high: the row colour in the paper).
  std::vector<std::string> intersections;
  std::vector<std::string> demand_level;
  std::vector<double> table3_penetration;                    ///< columns of table3_pct
  std::vector<AccelScenario> table3_acceleration;            ///< rows of each intersection in table3_pct
  std::vector<std::vector<std::vector<double>>> table3_pct;  ///< [intersection][acceleration][penetration]
};

struct StudySpec {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path network;
  std::size_t replications = 20;
  std::uint64_t seed = 1;
  double duration_s = -1.0;
  std::vector<double> demand_per_s;  ///< empty: the network's own flows
  std::vector<double> penetration{0.0};
  std::vector<AccelScenario> acceleration{AccelScenario::fixed};
  std::vector<sas::PredictorChoice> predictors;
  std::vector<std::string> predictor_names;
  AccelSettings accel;
  sas::SasParams sas;
  sas::AdvisoryOptions advisory;  ///< `[sas] greens`
  /// Algorithm B's prior: greens of a no-SAS run at this demand (same network and seed).
  double prior_demand_per_s = 0.1;
  std::vector<double> prior_green_s;  ///< explicit prior; overrides the pre-run when not empty
  /// The replication whose details are written: Purdue Coordination Diagram points, SPaT
  /// predictions and ATSPM controller logs of every cell.
  std::size_t detail_replication = 0;
  PaperReference paper;
};

/// Reads a study file; throws sim::io::ScenarioError with file:line: field messages.
StudySpec load_study(const std::filesystem::path& file);

/// One grid cell.
struct Cell {
  std::size_t demand = 0, penetration = 0, accel = 0, predictor = 0;
};

/// The grid's cells, demand-major (demand, penetration, acceleration, predictor).
std::vector<Cell> grid_cells(const StudySpec& spec);

/// A unit of work: one (demand, acceleration, replication). Its no-SAS twin is shared by every
/// penetration and predictor cell of that demand and acceleration, so the unit is run whole.
struct WorkItem {
  std::size_t demand = 0, accel = 0, rep = 0;
};

/// The study's work items, demand-major then acceleration then replication.
std::vector<WorkItem> work_items(const StudySpec& spec);

/// The K-th of N slices of the work items: item i belongs to slice i mod N, so every slice
/// holds a share of each demand and acceleration (balanced when replications >= N).
struct ShardSlice {
  std::size_t index = 0, count = 1;
  bool holds(std::size_t item) const { return item % count == index; }
};

struct StudyResult {
  StudySpec spec;
  sim::Scenario network;
  std::vector<std::string> signals;
  std::vector<Cell> cells;
  /// measures[cell][replication]
  std::vector<std::vector<TwinMeasures>> measures;
  /// Fuel in g of the equipped vehicles that crossed each served signal and finished in both
  /// twins, whole trips: crossing_fuel_g[cell][replication][signal] = {SAS twin, no-SAS twin}.
  std::vector<std::vector<std::vector<std::array<double, 2>>>> crossing_fuel_g;
  /// Of the detail replication, per cell: the SAS twin's SPaT broadcasts and both twins' ATSPM
  /// logs ([0] SAS twin, [1] no-SAS twin).
  std::vector<std::vector<SpatRow>> detail_spat;
  std::vector<std::array<std::vector<sim::io::AtspmEvent>, 2>> detail_events;
  double wall_s = 0.0;
  unsigned jobs = 1;
  /// The slice run and the indices (into work_items) of the items run: all of them unsharded.
  ShardSlice shard;
  std::vector<std::size_t> items;
  /// Vehicle-steps simulated, counting each run once (a shared no-SAS twin once per item).
  std::int64_t vehicle_steps = 0;
};

/// Progress callback: items done, items total.
using Progress = std::function<void(std::size_t, std::size_t)>;

/// Runs one half of a twin pair on some host: (scenario, config, advise, packed oracle greens) -> record.
using RunOnce = std::function<RunRecord(const sim::Scenario&, const TwinConfig&, bool, const std::vector<double>&)>;

/// Runs every cell and replication (or the items of one slice) on `jobs` threads, on sasim's own
/// simulator. Items start largest first, so no thread is left with a long item at the end.
StudyResult run_study(const StudySpec& spec, unsigned jobs, const Progress& progress, const ShardSlice& shard = {});

/// The same grid with every run made by `run` (another host; `jobs` threads call it concurrently).
StudyResult run_study(const StudySpec& spec, unsigned jobs, const Progress& progress, const RunOnce& run,
                      const ShardSlice& shard = {});

/// Writes summary.json, CSV tables and report.md into `dir` (atomically, as one set), then
/// draws the figures with tools/plot when Python and matplotlib are available.
void write_study(const StudyResult& r, const std::filesystem::path& dir, const std::filesystem::path& plot_script);

/// Mean and half-width of the 95% confidence interval (Student t) of a sample.
struct MeanCi {
  double mean = 0.0;
  double half_width = 0.0;
  std::size_t n = 0;
};
MeanCi mean_ci(const std::vector<double>& xs);

}  // namespace sasim::study
