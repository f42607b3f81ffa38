#pragma once
// Result files of one run: CSV tables, a JSON summary and, on request, SUMO-style tripinfo XML.
// Everything is written under temporary names and renamed only when all files are complete,
// so an interrupted run leaves no half-written result behind.
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "sim/scenario.h"
#include "sim/vehicle.h"
#include "sim/world.h"

namespace sasim::sim::io {

/// A group of files that appear together or not at all.
class AtomicFileSet {
 public:
  explicit AtomicFileSet(std::filesystem::path dir);
  ~AtomicFileSet();  ///< removes the temporary files unless committed
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  /// Stream for file `name` inside the directory (created on first use).
  std::ofstream& open(const std::string& name);
  /// Flushes, closes and renames every file into place; throws on any I/O failure.
  void commit();
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::map<std::string, std::pair<std::filesystem::path, std::unique_ptr<std::ofstream>>> files_;
  bool committed_ = false;
};

struct OutputOptions {
  bool fcd = false;           ///< per-step trajectories (fcd.csv)
  bool tripinfo_xml = false;  ///< tripinfo.xml in SUMO's attribute names
};

/// Formats a number with `digits` decimals, locale-independent.
std::string fixed(double x, int digits);

/// Adds the run's files to `files` (trips, crossings, greens, detector events, summary, ...).
void add_run_outputs(AtomicFileSet& files, const Scenario& s, const Simulation& sim, const OutputOptions& opt);

/// Aggregates of a run, as written to summary.json and printed by the CLI.
struct RunSummary {
  std::int64_t generated = 0, inserted = 0, arrived = 0, running = 0, waiting_to_enter = 0;
  double mean_travel_time_s = 0, mean_waiting_time_s = 0, mean_time_loss_s = 0;
  double total_fuel_g = 0;  ///< finished trips
  std::int64_t vehicle_steps = 0;
  std::int64_t teleports_jam = 0, teleports_yield = 0, teleports_wrong_lane = 0;
  std::int64_t teleports() const { return teleports_jam + teleports_yield + teleports_wrong_lane; }
  struct SignalStats {
    std::string id;
    std::int64_t greens = 0;  ///< completed actuated greens (or phase-0 greens for fixed signals)
    double mean_green_s = 0;
    std::int64_t omit = 0, gap_out = 0, max_out = 0;
  };
  std::vector<SignalStats> signals;
};
RunSummary summarize(const Simulation& sim);

}  // namespace sasim::sim::io
