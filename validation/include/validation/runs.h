#pragma once
// One run of a scenario on each side of the comparison: SUMO (exported, netconvert, sumo) and
// sasim's own simulator, each reduced to the same records (trips, trajectories, signal state
// changes, loop crossings), plus the aggregate figures the distribution check compares.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/io/sumo_export.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "validation/sumo_outputs.h"

namespace sasim::validation {

/// What one SUMO run produced.
struct SumoRun {
  std::vector<SumoTrip> trips;  ///< finished and unfinished
  std::vector<FcdRow> fcd;      ///< when the export asked for it
  std::vector<TlsStateChange> tls_states;
  std::vector<TlsGreen> tls_greens;
  std::vector<LoopCrossing> loop_crossings;  ///< instant loops, times as SUMO prints them
  int collisions = 0;                        ///< "collision with vehicle" warnings
  int teleports = 0;                         ///< vehicles SUMO teleported (collisions and jams)
  double first_collision_s = -1.0;           ///< time of the first collision warning; < 0: none
  double wall_s = 0.0;                       ///< the sumo process, loading included
  double sim_s = -1.0;                       ///< SUMO's own "Duration" (simulation loop), when printed
  std::vector<std::string> export_warnings;
  std::string log;  ///< SUMO's messages
};

/// Exports `sc` into `dir` (kept afterwards), builds the network, runs SUMO and reads what the
/// options asked for. Throws std::runtime_error with SUMO's log when a tool fails.
SumoRun run_in_sumo(const sim::Scenario& sc, const sim::io::SumoExportOptions& options,
                    const std::filesystem::path& dir);

/// What one sasim run produced, named as SUMO names things.
struct NativeRun {
  std::vector<sim::TripRecord> trips;  ///< finished trips, in arrival order
  std::vector<FcdRow> fcd;             ///< when traced
  std::vector<TlsStateChange> tls_states;
  std::vector<LoopCrossing> loop_crossings;  ///< times as sasim measures them (k + fraction)
  /// Completed greens of every signal's phase 0 (the E-W green of the simple network).
  std::vector<std::vector<sim::GreenRecord>> greens;
  std::int64_t arrived = 0;
  double wall_s = 0.0;  ///< building and running the simulation
};

NativeRun run_in_sasim(const sim::Scenario& sc, const sim::RunOptions& options);

/// SUMO's instantInductionLoop output prints a crossing during the movement labelled k at
/// (k - 1) + fraction; sasim and SUMO's own controllers time it at k + fraction.
inline constexpr double kInstantLoopOffset_s = 1.0;

/// The figures of one run that the distribution check compares.
struct RunMetrics {
  double mean_travel_time_s = 0.0;  ///< finished trips: arrival - depart
  double mean_waiting_time_s = 0.0;
  double mean_green_s = 0.0;   ///< completed greens of the signal's phase 0
  double gap_out_share = 0.0;  ///< greens ending before phase 0's max_s
  double max_out_share = 0.0;  ///< greens lasting phase 0's max_s
  int greens = 0;
  double throughput = 0.0;     ///< finished trips
  double total_fuel_kg = 0.0;  ///< finished trips
  int collisions = 0;
};

/// Figures of a SUMO run of `sc` (signal `signal`, phase 0 greens from its first 'G' movement).
RunMetrics metrics_of(const SumoRun& r, const sim::Scenario& sc, const std::string& signal);
RunMetrics metrics_of(const NativeRun& r, const sim::Scenario& sc, const std::string& signal);

}  // namespace sasim::validation
