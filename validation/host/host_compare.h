#pragma once
// Side-by-side comparison of one study run on two hosts (sasim's own simulator and SUMO):
// reads each folder's cells.csv (and host.json when present) and judges every figure against a
// stated tolerance.
#include <filesystem>
#include <string>
#include <vector>

namespace sasim::validation {

/// A figure compared across hosts and how far apart the hosts may be.
struct Tolerance {
  std::string column;         ///< cells.csv column without its _mean / _ci suffix
  std::string label;          ///< as printed
  double max_abs_diff = 0.0;  ///< in the figure's own unit (percentage points, seconds); < 0: shown, not judged
  std::string unit;
  bool sas_only = true;      ///< a figure of the SAS twin (cells with equipped vehicles only)
  bool no_sas_twin = false;  ///< a figure of the no-SAS twin: one row per demand and acceleration
};

/// The default tolerances: accuracies within 3 points, fuel savings and POG within 5 points,
/// mean greens within 1 s; equipped crossings and mismatch counts shown without a verdict.
std::vector<Tolerance> default_tolerances();

/// One figure of one cell on both hosts.
struct Comparison {
  double demand_per_s = 0.0, penetration = 0.0;
  std::string acceleration, predictor, signal;
  Tolerance tolerance;
  double native = 0.0, native_ci = 0.0, sumo = 0.0, sumo_ci = 0.0;
  /// |sumo - native| within the tolerance (figures missing on both hosts count as within).
  bool within = false;
  /// |sumo - native| larger than the two 95 % half-widths combined: a difference the
  /// replications resolve, not noise.
  bool resolved = false;
};

/// Every tolerance-bearing figure of every cell present in both folders (cells with SAS only
/// for the SAS figures). Throws std::runtime_error when a folder has no cells.csv.
std::vector<Comparison> compare_hosts(const std::filesystem::path& native_dir, const std::filesystem::path& sumo_dir,
                                      const std::vector<Tolerance>& tolerances = default_tolerances());

/// Writes the markdown report: settings, wall times, SUMO diagnostics, one table per figure,
/// a verdict count, and `notes_md` (hand-written findings) verbatim at the end.
void write_host_report(const std::vector<Comparison>& rows, const std::filesystem::path& native_dir,
                       const std::filesystem::path& sumo_dir, const std::string& notes_md,
                       const std::filesystem::path& out);

}  // namespace sasim::validation
